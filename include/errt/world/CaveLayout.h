#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace errt
{
    /** @brief Inclusive box of voxel indices [min, max] of a VoxelGrid. */
    struct VoxelBox
    {
        Eigen::Vector3i min{Eigen::Vector3i::Zero()};  ///< first voxel
        Eigen::Vector3i max{Eigen::Vector3i::Zero()};  ///< last voxel (inclusive)

        /** @brief Voxels per axis. */
        Eigen::Vector3i extent() const { return (max - min).array() + 1; }
        /** @brief Number of voxels. */
        std::size_t volume() const
        {
            const Eigen::Vector3i e = extent();
            return static_cast<std::size_t>(e.x()) * static_cast<std::size_t>(e.y()) * static_cast<std::size_t>(e.z());
        }
        /** @brief True when voxel @p v lies in the box. */
        bool contains(const Eigen::Vector3i &v) const
        {
            return (v.array() >= min.array()).all() && (v.array() <= max.array()).all();
        }
    };

    /**
     * @brief What CaveGenerator carved, in voxel indices of the world's grid (see docs/worlds.md).
     *
     * Chambers (rooms and voids) are boxes of free space; passages are chains of boxes joining two chambers;
     * nooks are small pockets cut into a chamber's wall at its top; pillars are rock columns inside voids.
     */
    struct CaveLayout
    {
        /** @brief A room or a void. */
        struct Chamber
        {
            VoxelBox box;        ///< its free space
            bool isVoid{false};  ///< a large void rather than a room
        };
        /** @brief A passage between two chambers: axis-aligned segments, the last one possibly vertical. */
        struct Passage
        {
            int from{0};                     ///< index into chambers
            int to{0};                       ///< index into chambers
            std::vector<VoxelBox> segments;  ///< carved boxes, in order from @c from to @c to
        };
        /** @brief A small pocket at the top of a chamber's wall, entered through one face. */
        struct Nook
        {
            int chamber{0};                ///< chamber it opens onto
            bool corner{false};            ///< L-shaped: its second block lies behind the chamber's side wall
            std::vector<VoxelBox> blocks;  ///< entry block first
        };

        std::vector<Chamber> chambers;  ///< rooms first (room 0 holds the start), then voids
        std::vector<Passage> passages;  ///< spanning tree of the chambers, then the extra passages
        std::vector<Nook> nooks;        ///< nooks
        std::vector<VoxelBox> pillars;  ///< rock pillars inside voids
        Eigen::Vector3i startVoxel{Eigen::Vector3i::Zero()};  ///< voxel of the start
        Eigen::Vector3d start{Eigen::Vector3d::Zero()};       ///< start position (that voxel's centre)
        std::size_t removedVoxels{0};  ///< free voxels made rock because the flood fill from the start missed them
    };
}  // namespace errt
