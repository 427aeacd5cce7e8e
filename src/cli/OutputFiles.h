#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace errt::cli
{
    /**
     * @brief Create @p dir (and its parents) if needed and check that files can be written into it (a probe file
     * is created and removed), so that a long command fails before its work, not after it.
     * @throws CliError naming the folder and the system's reason.
     */
    void createOutputFolder(const std::string &dir);

    /** @brief @p path opened for writing (9 significant digits). @throws CliError with the system's reason. */
    std::ofstream openOutputFile(const std::filesystem::path &path);

    /** @brief Close @p out, written to @p path. @throws CliError (with the system's reason) when a write failed. */
    void closeOutputFile(std::ofstream &out, const std::filesystem::path &path);

    /**
     * @brief Write @p text to @p path; a failed write leaves an earlier file as it was (detail::replaceFile).
     * @throws CliError when it cannot be written.
     */
    void writeTextFile(const std::filesystem::path &path, const std::string &text);
}  // namespace errt::cli
