#include "TextFile.h"

#include "CliError.h"

#include <array>
#include <filesystem>
#include <fstream>

void errt::cli::rejectFolder(const std::string &path)
{
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw CliError("'" + path + "' is a folder, not a file");
}

std::string errt::cli::readTextFile(const std::string &path, const std::string &what, const std::string &unreadableHint)
{
    rejectFolder(path);
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw CliError("cannot read '" + path + "'" + unreadableHint);
    std::string text;
    std::array<char, 65536> chunk{};
    while (in.read(chunk.data(), chunk.size()) || in.gcount() > 0)
    {
        text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
        if (text.size() > kMaxTextFileBytes)
            throw CliError("'" + path + "' is larger than " + std::to_string(kMaxTextFileBytes >> 20) +
                           " MiB; it cannot be " + what);
    }
    if (in.bad())
        throw CliError("cannot read '" + path + "': a read error");
    return text;
}
