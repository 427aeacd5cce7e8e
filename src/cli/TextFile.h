#pragma once

#include <cstddef>
#include <string>

namespace errt::cli
{
    /** @brief Throw CliError naming @p path when it is a folder (reading one fails with a C++ library message). */
    void rejectFolder(const std::string &path);

    /** @brief The largest input text file (a configuration, a path) that readTextFile() reads. */
    constexpr std::size_t kMaxTextFileBytes = std::size_t{16} << 20;

    /**
     * @brief The whole content of the file @p path, read once (a pipe cannot be read twice), at most
     * kMaxTextFileBytes of it (a device such as /dev/zero never ends). CliError when @p path is a folder, cannot be
     * opened ("cannot read 'PATH'" followed by @p unreadableHint), fails to read, or is larger; @p what names the
     * kind of file in the last message ("a configuration").
     */
    std::string readTextFile(const std::string &path, const std::string &what, const std::string &unreadableHint = "");
}  // namespace errt::cli
