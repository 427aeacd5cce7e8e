#pragma once

#include <errt/mission/WorldIndex.h>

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
    class World;
    class SensorModel;
    class PlanningMap;
    class DiscoverableSpace;

    /**
     * @brief Simulated discovery (paper Section IV): a voxel becomes known, free or occupied per the ground truth,
     * when its centre is in view of the sensor (range r_s + 1 m in the mission) with line of sight through the
     * ground truth.
     *
     * The rule is DiscoverableSpace's: world voxel v is revealed by a scan from s when SensorModel::inView(s,
     * centre(v)) and PlanningMap::castRay(s, centre(v), unknownBlocks = true, endVoxelBlocks = false) on the ground
     * truth is not blocked (no occupied voxel other than v itself and the sensor's own voxel on the segment;
     * outside the world is solid). Known is monotone: a known voxel is never tested again.
     *
     * Bookkeeping is a dense mask over the world's voxels (WorldIndex linear indices); only newly revealed voxels are
     * written to the known octree, each at max likelihood (the tree's clamping thresholds), so knownMap() can be
     * passed to ExplorationProblem::solve at any time. Known voxels outside the discoverable set count as known but
     * not as discovered. Not thread-safe.
     */
    class DiscoverySimulator
    {
    public:
        /**
         * @brief Discovery in @p world with @p sensor; @p discoverable (may be null: then coverage() is 0 and
         * discoveredCount() counts nothing) must have been built for the same world.
         * @throws errt::Exception for a null sensor or a discoverable set of another size than the world.
         */
        DiscoverySimulator(const World &world, std::shared_ptr<const SensorModel> sensor,
                           std::shared_ptr<const DiscoverableSpace> discoverable);
        ~DiscoverySimulator();

        /**
         * @brief Reveal every world voxel whose centre lies within @p radius (Euclidean, closed) of @p centre, with
         * no line-of-sight test (the known area at the start). Returns the number of newly known voxels.
         * @throws errt::Exception for a non-finite centre or a negative or non-finite radius.
         */
        std::size_t revealAround(const Eigen::Vector3d &centre, double radius);

        /**
         * @brief One sensor scan from @p sensorPosition: reveal the visible voxels. Returns the number of newly known
         * voxels.
         * @throws errt::Exception for a non-finite position.
         */
        std::size_t observe(const Eigen::Vector3d &sensorPosition);

        /**
         * @brief The known map: an octree at the world's resolution holding only known voxels (max-likelihood free
         * or occupied); unknown voxels are absent. Updated in place by revealAround() and observe(), and read-only
         * to callers (a change through it would leave the simulator's counts and mask behind).
         */
        std::shared_ptr<const octomap::OcTree> knownMap() const { return known_; }
        /** @brief Number of world voxels known. */
        std::size_t knownCount() const { return knownCount_; }
        /** @brief Number of known voxels that are discoverable. */
        std::size_t discoveredCount() const { return discoveredCount_; }
        /** @brief discoveredCount() / discoverable size (0 without a discoverable set or when it is empty). */
        double coverage() const;
        /** @brief True when the world voxel of linear index @p linearIndex is known (false out of range). */
        bool isKnown(std::size_t linearIndex) const
        {
            return linearIndex < knownMask_.size() && knownMask_[linearIndex] != 0;
        }
        /** @brief The voxel indexing (linear index = `x + nx * (y + ny * z)`). */
        const WorldIndex &index() const { return index_; }
        /** @brief The sensor. */
        const std::shared_ptr<const SensorModel> &sensor() const { return sensor_; }
        /** @brief The discoverable set (may be null). */
        const std::shared_ptr<const DiscoverableSpace> &discoverable() const { return discoverable_; }

    private:
        /** Mark world voxel @p v (linear @p i) known and write it to the octree. */
        void reveal(const Eigen::Vector3i &v, std::size_t i);

        WorldIndex index_;
        std::shared_ptr<const SensorModel> sensor_;
        std::shared_ptr<const DiscoverableSpace> discoverable_;
        std::unique_ptr<PlanningMap> truth_;
        Eigen::Vector3i truthOffset_{Eigen::Vector3i::Zero()};  // world voxel v is truth voxel v + truthOffset_
        std::vector<std::uint8_t> knownMask_;
        std::shared_ptr<octomap::OcTree> known_;
        std::size_t knownCount_{0};
        std::size_t discoveredCount_{0};
    };
}  // namespace errt
