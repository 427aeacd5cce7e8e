#pragma once

#include <errt/mission/WorldIndex.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace errt
{
    class World;
    class SensorModel;

    /**
     * @brief The ground-truth voxels a mission can discover: those whose centre is in view of the sensor
     * (SensorModel::inView) with clear line of sight through the ground truth from some position the robot can
     * reach. Coverage's denominator.
     *
     * - **Reachable positions** are points of a lattice: the voxel centres when the resolution is at least the
     *   robot's diameter (then every passage the robot fits through has a free voxel centre on it; the paper cave,
     *   1 m and r = 0.4 m), else the half-voxel lattice of centres, face centres, edge midpoints and corners (so a
     *   passage of two voxels is reachable along its centre line; the large benchmark cave, 0.5 m). A lattice point
     *   is reachable when a sphere of robotRadius is free there in the ground truth (PlanningMap::isSphereFree) and
     *   it is 6-connected to the start by free swept segments between neighbouring lattice points
     *   (PlanningMap::isSegmentFree on the ground truth); the seeds are the corners of the lattice cell holding
     *   the start that a free straight segment from the start reaches. The start itself is also a sensing position.
     * - **Line of sight** (the same rule as DiscoverySimulator): the segment from the sensor position to the
     *   voxel centre crosses no occupied ground-truth voxel other than the target voxel itself, i.e.
     *   PlanningMap::castRay(sensor, centre, unknownBlocks = true, endVoxelBlocks = false) on the ground truth is
     *   not blocked. The sensor's own voxel never blocks; where the segment passes exactly through a voxel edge
     *   or corner, the voxels sharing it must be clear as well. Space outside the world is solid.
     *   So occupied wall voxels are discoverable, voxels behind them are not.
     * - Free and occupied voxels both count. Voxel linear indices are WorldIndex's: `x + nx * (y + ny * z)`,
     *   x, y, z the voxel coordinates inside the world box (index()).
     *
     * Each voxel is decided once: an occupied voxel with no free 26-neighbour is never visible (a ray reaches a
     * voxel through a neighbour) and is skipped, so is a voxel with no reachable position within the sensor's
     * view extent; any other voxel tries the reachable positions in order of increasing distance and stops at the
     * first that sees it. Measured (Release, one core; docs/mission-simulation.md), 7 m lidar, r = 0.4 m: 1.1 ms on the
     * paper cave (869 reachable centres, 1343 discoverable voxels), 1.7 s on the 100 x 100 x 20 m benchmark cave at
     * 0.5 m (2.07 M reachable lattice points, 385565 discoverable voxels).
     *
     * Immutable after construction.
     */
    class DiscoverableSpace
    {
    public:
        /**
         * @brief The discoverable voxels of @p world for a robot of radius @p robotRadius starting at @p start and
         * carrying @p sensor.
         * @throws errt::Exception (the message naming the input) when @p start is not finite, lies outside the
         * world's bounds or the robot sphere at @p start is not free, or @p robotRadius is not finite and > 0.
         */
        DiscoverableSpace(const World &world, const SensorModel &sensor, const Eigen::Vector3d &start,
                          double robotRadius);

        /** @brief Number of discoverable voxels (free and occupied). */
        std::size_t size() const { return size_; }
        /** @brief Number of reachable positions (lattice points, see the class description). */
        std::size_t reachableCount() const { return reachableCount_; }
        /** @brief Number of voxels of the world (product of its dims). */
        std::size_t voxelCount() const { return index_.size(); }
        /** @brief Number of discoverable voxels that are free in the ground truth. */
        std::size_t freeCount() const { return freeCount_; }
        /** @brief True when the world voxel of linear index @p linearIndex is discoverable (false out of range). */
        bool contains(std::size_t linearIndex) const
        {
            return linearIndex < discoverable_.size() && discoverable_[linearIndex] != 0;
        }
        /** @brief True when the centre of the world voxel of linear index @p linearIndex is a reachable position. */
        bool isReachable(std::size_t linearIndex) const;
        /** @brief Spacing of the lattice of positions [m]: the resolution, or half of it (see the class description).
         */
        double positionSpacing() const { return index_.resolution() / subdivision_; }
        /** @brief The reachable positions, in lattice order (z slowest). */
        std::vector<Eigen::Vector3d> reachablePositions() const;
        /** @brief The voxel indexing (linear index = `x + nx * (y + ny * z)`). */
        const WorldIndex &index() const { return index_; }
        /** @brief Linear index of world voxel @p v (must be inside the world). */
        std::size_t linearIndex(const Eigen::Vector3i &v) const { return index_.linearIndex(v); }
        /** @brief World voxel containing @p p (may lie outside the world). */
        Eigen::Vector3i voxelOf(const Eigen::Vector3d &p) const { return index_.voxelOf(p); }
        /** @brief The start position given at construction. */
        const Eigen::Vector3d &start() const { return start_; }
        /** @brief The robot radius given at construction. */
        double robotRadius() const { return robotRadius_; }

    private:
        WorldIndex index_;
        Eigen::Vector3d start_;
        double robotRadius_;
        /** Lattice point q -> world coordinates. */
        Eigen::Vector3d latticePoint(const Eigen::Vector3i &q) const;
        std::size_t latticeIndex(const Eigen::Vector3i &q) const
        {
            return static_cast<std::size_t>(q.x()) +
                   static_cast<std::size_t>(latticeDims_.x()) *
                       (static_cast<std::size_t>(q.y()) + static_cast<std::size_t>(latticeDims_.y()) * q.z());
        }

        int subdivision_{1};                                    // lattice points per voxel edge (1 or 2)
        Eigen::Vector3i latticeDims_{Eigen::Vector3i::Zero()};  // lattice points along each axis
        std::vector<std::uint8_t> reachable_;                   // per lattice point
        std::vector<std::uint8_t> discoverable_;
        std::size_t reachableCount_{0};
        std::size_t size_{0};
        std::size_t freeCount_{0};
    };
}  // namespace errt
