#include "OutputFiles.h"

#include "CliError.h"
#include "common/FileReplacement.h"

#include <errt/Exception.h>

#include <cerrno>
#include <cstring>
#include <iomanip>
#include <system_error>

#include <unistd.h>

namespace
{
    /** ": <the system's reason>" for the last failed call, or "" when errno holds none. */
    std::string reason()
    {
        const int error = errno;
        return error == 0 ? std::string() : std::string(": ") + std::strerror(error);
    }
}  // namespace

void errt::cli::createOutputFolder(const std::string &dir)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec)
        throw CliError("cannot create the output folder " + dir + ": " + ec.message());
    if (!fs::is_directory(dir, ec))
        throw CliError("the output folder " + dir + " is not a folder");
    // A probe file of our own, removed at once.
    std::string probe;
    const int fd = errt::detail::createOwnFile((fs::path(dir) / ".errt-write-test").string(), probe);
    if (fd < 0)
        throw CliError("cannot write into the output folder " + dir + reason());
    const bool written = ::write(fd, "errt\n", 5) == 5;
    const std::string why = written ? std::string() : reason();
    ::close(fd);
    ::unlink(probe.c_str());
    if (!written)
        throw CliError("cannot write into the output folder " + dir + why);
}

std::ofstream errt::cli::openOutputFile(const std::filesystem::path &path)
{
    errno = 0;
    std::ofstream out(path);
    if (!out)
        throw CliError("cannot write " + path.string() + reason());
    out << std::setprecision(9);
    return out;
}

void errt::cli::closeOutputFile(std::ofstream &out, const std::filesystem::path &path)
{
    errno = 0;
    out.close();
    if (!out)
        throw CliError("error while writing " + path.string() + reason());
}

void errt::cli::writeTextFile(const std::filesystem::path &path, const std::string &text)
{
    try
    {
        errt::detail::replaceFile(path.string(), text, "the file");
    }
    catch (const errt::Exception &e)
    {
        throw CliError(e.what());
    }
}
