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

int errt::detail::createOwnFile(const std::string &prefix, std::string &name)
{
    int fd = -1;
    for (int attempt = 0; attempt < 100 && fd < 0; ++attempt)
    {
        name = prefix + "-" + std::to_string(::getpid()) + "-" + std::to_string(attempt);
        fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0 && errno != EEXIST)
            break;
    }
    return fd;
}

void errt::detail::replaceFile(const std::string &path, const std::string &bytes, const std::string &what)
{
    namespace fs = std::filesystem;
    // A symbolic link (or a chain of them, dangling or not) is followed to the file it names.
    fs::path target = path;
    std::error_code ec;
    for (int hops = 0; hops < 40 && fs::is_symlink(target, ec); ++hops)
    {
        const fs::path next = fs::read_symlink(target, ec);
        if (ec)
            break;
        target = next.is_absolute() ? next : target.parent_path() / next;
    }
    struct stat earlier
    {
    };
    const bool exists = ::stat(target.c_str(), &earlier) == 0;
    // A device or a folder, or a file with other hard links (a new file would leave them behind): in place.
    if (exists && (!S_ISREG(earlier.st_mode) || earlier.st_nlink > 1))
        return writeInPlace(path, bytes, what);
    // A file we may not write is not replaced behind its permissions.
    if (exists && ::access(target.c_str(), W_OK) != 0)
        fail(what, path, errno);

    // A name of our own next to the target.
    std::string partial;
    const int fd = createOwnFile(target.string() + ".partial", partial);
    if (fd < 0)
    {
        // No file can be made next to it (a folder we may not write, a name too long for the suffix): in place.
        // Any other reason (no space, no inodes) would make the in-place write fail too, after truncating.
        const int error = errno;
        if (error == EACCES || error == EPERM || error == ENAMETOOLONG || error == EROFS)
            return writeInPlace(path, bytes, what);
        fail(what, path, error);
    }
    const auto abandon = [&](int error) {
        ::close(fd);
        ::unlink(partial.c_str());
        fail(what, path, error);
    };
    if (exists)
    {
        if (::fchmod(fd, earlier.st_mode & 07777) != 0)
            abandon(errno);
        // The owner and group too where we may set them (root); otherwise the new file is ours.
        if (::fchown(fd, earlier.st_uid, earlier.st_gid) != 0 && errno != EPERM)
            abandon(errno);
    }
    for (std::size_t done = 0; done < bytes.size();)
    {
        const ::ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            abandon(n < 0 ? errno : EIO);
        done += static_cast<std::size_t>(n);
    }
    // On the disk before the rename: after a power loss the name holds the earlier file or the complete new one.
    // Where the file system cannot sync (some FUSE and network mounts), the rename still protects a failed write.
    if (::fsync(fd) != 0 && errno != EINVAL && errno != ENOTSUP && errno != ENOSYS)
        abandon(errno);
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
