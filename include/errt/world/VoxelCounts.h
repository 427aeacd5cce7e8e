#pragma once

#include <errt/map/Bounds.h>

#include <cstdint>

namespace octomap
{
    class OcTree;
}

namespace errt
{
    /** @brief Numbers of free, occupied and unknown voxels in a region, at an octree's finest resolution. */
    struct VoxelCounts
    {
        std::uint64_t free{0};      ///< known free voxels
        std::uint64_t occupied{0};  ///< known occupied voxels
        std::uint64_t unknown{0};   ///< voxels absent from the octree

        /** @brief All voxels of the region. */
        std::uint64_t total() const { return free + occupied + unknown; }
        /** @brief Known (free or occupied) voxels of the region. */
        std::uint64_t known() const { return free + occupied; }
        /** @brief Component-wise equality. */
        bool operator==(const VoxelCounts &other) const
        {
            return free == other.free && occupied == other.occupied && unknown == other.unknown;
        }
        /** @brief Component-wise inequality. */
        bool operator!=(const VoxelCounts &other) const { return !(*this == other); }
    };

    /**
     * @brief Count the voxels of @p tree (at its own resolution) whose centres lie in the closed box @p bounds.
     *
     * Runs over the octree's leaves, not over the voxels: a leaf at a coarse depth counts for every finest
     * voxel of it inside the box. A voxel is occupied when the octree says so (OcTree::isNodeOccupied), free
     * when it is known and not occupied, unknown when it is absent.
     * @throws errt::Exception when @p bounds is not valid (Bounds::isValid()).
     */
    VoxelCounts countVoxels(const octomap::OcTree &tree, const Bounds &bounds);
}  // namespace errt
