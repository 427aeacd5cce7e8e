#pragma once
// Internal: validated reading and writing of OctoMap .bt / .ot files.

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace octomap
{
    class OcTree;
}

namespace errt::detail
{
    /** Contents of an OctoMap file. */
    struct OcTreeFileContents
    {
        bool binary{true};                      // .bt (true) or .ot (false)
        std::string treeType;                   // the header's id
        std::shared_ptr<octomap::OcTree> tree;  // never null, never empty
        std::optional<Eigen::Vector3d> start;   // "# errt-start: x y z"
        std::string description;                // "# errt-description: ..."
    };

    /** Read and validate @p path; throws errt::Exception with a message naming the file and the problem. */
    OcTreeFileContents readOcTreeFile(const std::string &path);

    /** Parse and validate an in-memory file; @p name is used in messages. */
    OcTreeFileContents parseOcTreeFile(const std::string &bytes, const std::string &name);

    /** Write @p tree to @p path (.bt or .ot by extension) with errt comment lines; throws errt::Exception. */
    void writeOcTreeFile(const std::string &path, const octomap::OcTree &tree,
                         const std::optional<Eigen::Vector3d> &start, const std::string &description);
}  // namespace errt::detail
