#pragma once

#include <stdexcept>
#include <string>

namespace errt::cli
{
    /** @brief A user error on the command line: printed as one line on stderr, exit code 2. */
    class CliError : public std::runtime_error
    {
    public:
        explicit CliError(const std::string &what) : std::runtime_error(what) {}
    };

    /** @brief Throw CliError(@p message) unless @p condition holds. */
    void require(bool condition, const std::string &message);
}  // namespace errt::cli
