#include "DataDirectories.h"

#include <system_error>

#ifndef ERRT_RELATIVE_DATA_DIR
#define ERRT_RELATIVE_DATA_DIR "share/errt"
#endif
#ifndef ERRT_INSTALLED_DATA_DIR
#define ERRT_INSTALLED_DATA_DIR ""
#endif

std::vector<std::filesystem::path> errt::cli::dataDirectories(const std::string &sourceDirectory,
                                                              const std::string &kind)
{
    namespace fs = std::filesystem;
    std::vector<fs::path> out;
    if (!sourceDirectory.empty())
        out.emplace_back(sourceDirectory);
    std::error_code error;
    const fs::path executable = fs::read_symlink("/proc/self/exe", error);
    if (!error && executable.has_parent_path())
        out.push_back(executable.parent_path().parent_path() / ERRT_RELATIVE_DATA_DIR / kind);
    const std::string installed = ERRT_INSTALLED_DATA_DIR;
    if (!installed.empty())
        out.push_back(fs::path(installed) / kind);
    return out;
}
