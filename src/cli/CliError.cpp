#include "CliError.h"

void errt::cli::require(bool condition, const std::string &message)
{
    if (!condition)
        throw CliError(message);
}
