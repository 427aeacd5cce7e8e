#include "common/FileReplacement.h"

#include <errt/Exception.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace
{
    [[noreturn]] void fail(const std::string &what, const std::string &path, int error)
    {
        throw errt::Exception("cannot write " + what + " '" + path + "': " + std::strerror(error));
    }

    void writeInPlace(const std::string &path, const std::string &bytes, const std::string &what)
    {
        errno = 0;
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        if (!out)
            fail(what, path, errno != 0 ? errno : EIO);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        out.flush();
        if (!out)
            fail(what, path, errno != 0 ? errno : EIO);
        out.close();
        if (out.fail())
            fail(what, path, errno != 0 ? errno : EIO);
    }
}  // namespace

void errt::detail::replaceFile(const std::string &path, const std::string &bytes, const std::string &what)
{
    namespace fs = std::filesystem;
    std::string target = path;
    std::error_code ec;
    if (fs::is_symlink(path, ec))
    {
        const fs::path resolved = fs::weakly_canonical(path, ec);
        if (!ec)
            target = resolved.string();
    }
    struct stat earlier
    {
    };
    const bool exists = ::stat(target.c_str(), &earlier) == 0;
    if (exists && !S_ISREG(earlier.st_mode))
        return writeInPlace(path, bytes, what);

    // A name of our own next to the target: created exclusively, so no other file is ever written or removed.
    int fd = -1;
    std::string partial;
    for (int attempt = 0; attempt < 100 && fd < 0; ++attempt)
    {
        partial = target + ".partial-" + std::to_string(::getpid()) + "-" + std::to_string(attempt);
        fd = ::open(partial.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0 && errno != EEXIST)
            break;
    }
    if (fd < 0)
        return writeInPlace(path, bytes, what);
    const auto abandon = [&](int error) {
        ::close(fd);
        ::unlink(partial.c_str());
        fail(what, path, error);
    };
    if (exists && ::fchmod(fd, earlier.st_mode & 07777) != 0)
        abandon(errno);
    for (std::size_t done = 0; done < bytes.size();)
    {
        const ::ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            abandon(n < 0 ? errno : EIO);
        done += static_cast<std::size_t>(n);
    }
    if (::close(fd) != 0)
    {
        const int error = errno;
        ::unlink(partial.c_str());
        fail(what, path, error);
    }
    if (::rename(partial.c_str(), target.c_str()) != 0)
    {
        const int error = errno;
        ::unlink(partial.c_str());
        fail(what, path, error);
    }
}
