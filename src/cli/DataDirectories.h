#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace errt::cli
{
    /**
     * @brief The folders that may hold the tool's data files of one kind, in the order they are tried:
     * @p sourceDirectory (the source tree, for a tool run from its build tree), then `share/errt/<kind>` next to
     * the running executable (an installed tool, wherever its prefix was installed or moved to), then the same
     * under the prefix configured at build time. Empty entries are left out.
     * @param kind "scripts" or "snapshots".
     */
    std::vector<std::filesystem::path> dataDirectories(const std::string &sourceDirectory, const std::string &kind);
}  // namespace errt::cli
