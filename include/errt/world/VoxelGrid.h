#pragma once

#include <errt/map/Bounds.h>
#include <errt/map/VoxelState.h>
#include <errt/world/VoxelCounts.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace octomap
{
    class OcTree;
}

namespace errt
{
    /**
     * @brief A dense, mutable box of voxel states (free, occupied, unknown) on a regular grid.
     *
     * The grid has @c dims() voxels of edge resolution(); voxel (0, 0, 0) has its lower corner at origin().
     * It is the working format of the world generators and the bridge between octrees and dense data:
     * toOcTree() turns it into a pruned octree, fromOcTree() samples an octree into it. The grid is aligned
     * with the octree's voxels when origin() is an integer multiple of resolution() (toOcTree() requires it).
     */
    class VoxelGrid
    {
    public:
        /** @brief An empty grid (no voxels). */
        VoxelGrid() = default;

        /**
         * @brief A grid of @p dims voxels of edge @p resolution, lower corner @p origin, every voxel @p fill.
         * @throws errt::Exception for a non-positive or non-finite resolution, a non-finite origin or a
         * negative dimension.
         */
        VoxelGrid(const Eigen::Vector3d &origin, double resolution, const Eigen::Vector3i &dims,
                  VoxelState fill = VoxelState::Unknown);

        /** @brief Lower corner of voxel (0, 0, 0). */
        const Eigen::Vector3d &origin() const { return origin_; }
        /** @brief Voxel edge length in metres. */
        double resolution() const { return resolution_; }
        /** @brief Number of voxels along each axis. */
        const Eigen::Vector3i &dims() const { return dims_; }
        /** @brief Total number of voxels. */
        std::size_t size() const { return states_.size(); }
        /** @brief The box covered by the grid. */
        Bounds bounds() const;

        /** @brief True when @p v is a voxel of the grid. */
        bool isInside(const Eigen::Vector3i &v) const
        {
            return v.x() >= 0 && v.y() >= 0 && v.z() >= 0 && v.x() < dims_.x() && v.y() < dims_.y() &&
                   v.z() < dims_.z();
        }
        /** @brief Position of voxel @p v in data() (x fastest). @p v must be inside. */
        std::size_t linearIndex(const Eigen::Vector3i &v) const
        {
            return static_cast<std::size_t>(v.x()) +
                   static_cast<std::size_t>(dims_.x()) *
                       (static_cast<std::size_t>(v.y()) +
                        static_cast<std::size_t>(dims_.y()) * static_cast<std::size_t>(v.z()));
        }
        /** @brief Voxel at position @p i of data(). */
        Eigen::Vector3i voxelAt(std::size_t i) const;
        /** @brief World coordinates of the centre of voxel @p v. */
        Eigen::Vector3d centerOf(const Eigen::Vector3i &v) const
        {
            return origin_ + (v.cast<double>().array() + 0.5).matrix() * resolution_;
        }
        /** @brief Voxel containing point @p p (half-open voxels); may lie outside the grid. */
        Eigen::Vector3i indexOf(const Eigen::Vector3d &p) const;

        /** @brief State of voxel @p v; Unknown outside the grid. */
        VoxelState state(const Eigen::Vector3i &v) const
        {
            return isInside(v) ? static_cast<VoxelState>(states_[linearIndex(v)]) : VoxelState::Unknown;
        }
        /** @brief Set voxel @p v to @p s; ignored outside the grid. */
        void setState(const Eigen::Vector3i &v, VoxelState s)
        {
            if (isInside(v))
                states_[linearIndex(v)] = static_cast<std::uint8_t>(s);
        }
        /** @brief Set every voxel of the inclusive box [@p lo, @p hi] (clipped to the grid) to @p s. */
        void fillBox(const Eigen::Vector3i &lo, const Eigen::Vector3i &hi, VoxelState s);
        /** @brief Set every voxel to @p s. */
        void fillAll(VoxelState s);

        /** @brief Numbers of free, occupied and unknown voxels. */
        VoxelCounts counts() const;

        /** @brief Raw states (VoxelState values, x fastest). */
        const std::vector<std::uint8_t> &data() const { return states_; }
        /** @brief Raw states, writable (VoxelState values, x fastest). */
        std::vector<std::uint8_t> &data() { return states_; }

        /** @brief Same origin, resolution, dimensions and states. */
        bool operator==(const VoxelGrid &other) const;
        /** @brief Not operator==. */
        bool operator!=(const VoxelGrid &other) const { return !(*this == other); }

        /**
         * @brief A pruned octree of resolution() holding this grid: free and occupied voxels become leaves
         * with the log-odds of the octree's clamping thresholds (as in a max-likelihood `.bt` file), unknown
         * voxels are absent, and uniform aligned blocks are single coarse leaves. Runs in time linear in size().
         * @throws errt::Exception when origin() is not a multiple of resolution() or the grid does not fit
         * OctoMap's 16-level key range.
         */
        std::shared_ptr<octomap::OcTree> toOcTree() const;

        /**
         * @brief Sample @p tree at its own resolution over the voxels whose centres lie in @p bounds.
         *
         * Runs over the octree's leaves. The grid's origin is the lower corner of the first such voxel.
         * @throws errt::Exception for invalid bounds, bounds without any voxel centre, or more than
         * 2^32 voxels.
         */
        static VoxelGrid fromOcTree(const octomap::OcTree &tree, const Bounds &bounds);

    private:
        Eigen::Vector3d origin_{Eigen::Vector3d::Zero()};
        double resolution_{1.0};
        Eigen::Vector3i dims_{Eigen::Vector3i::Zero()};
        std::vector<std::uint8_t> states_;
    };
}  // namespace errt
