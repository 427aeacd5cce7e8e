#pragma once

#include <string>

namespace errt::detail
{
    /**
     * @brief Write @p bytes to @p path so that a failed write leaves an earlier file as it was: into a new file next
     * to it (created exclusively, with the earlier file's permissions), renamed over it once complete. A symbolic
     * link is followed (its target is replaced, the link stays). Where no file can be made next to it (a folder that
     * cannot be written, a name too long for a suffix) or @p path is not a regular file (e.g. a device), the file is
     * written in place, as an ofstream would.
     * @throws errt::Exception "cannot write <what> '<path>': <the system's reason>".
     */
    void replaceFile(const std::string &path, const std::string &bytes, const std::string &what);
}  // namespace errt::detail
