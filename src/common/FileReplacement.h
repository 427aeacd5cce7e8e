#pragma once

#include <string>

namespace errt::detail
{
    /**
     * @brief Write @p bytes to @p path so that a failed write leaves an earlier file as it was: into a new file next
     * to it (created exclusively, with the earlier file's mode, and its owner where that may be set), renamed over
     * it once complete and on the disk (fsync; where the file system cannot sync, the rename comes without it). A
     * symbolic link is followed (its target is replaced, the link stays). A file we may not
     * write is an error, as for an ofstream. In place, as an ofstream would: a path that is not a regular file (a
     * device), a file with other hard links, or where no file can be made next to it (a folder that cannot be
     * written, a name too long for the suffix). ACLs and extended attributes of the earlier file are not copied; a
     * crash (not a failed write) may leave a `<name>.partial-<pid>-<n>` file next to it.
     * @throws errt::Exception "cannot write <what> '<path>': <the system's reason>".
     */
    void replaceFile(const std::string &path, const std::string &bytes, const std::string &what);

    /**
     * @brief A new file `<prefix>-<pid>-<n>` created exclusively for writing (so no other file is ever written or
     * removed through it); its name in @p name. Returns its descriptor, or -1 with errno set.
     */
    int createOwnFile(const std::string &prefix, std::string &name);
}  // namespace errt::detail
