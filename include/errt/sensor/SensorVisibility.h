#pragma once

#include <errt/map/PlanningMap.h>
#include <errt/sensor/SensorModel.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace errt
{
    /**
     * @brief Which unknown voxels of a PlanningMap a sensor sees from a point: the visibility rule shared by goal
     * generation (paper, Algorithm 1) and information gain (Algorithm 2).
     *
     * A voxel U is @e seen from sensor position s iff
     *  - U is a voxel of the grid in state Unknown,
     *  - the centre of U is in view: SensorModel::inView(s, centerOf(U)), and
     *  - the line of sight is clear: PlanningMap::hasLineOfSight(s, U), i.e. no occupied or unknown voxel other
     *    than U itself and the voxel containing s touches the closed segment from s to the centre of U (exact 3D
     *    DDA; where the segment passes exactly through a voxel edge or corner, the voxels sharing it count).
     *    Voxels outside the grid are unknown and block.
     *
     * Only a few unknown voxels can pass the line-of-sight test: the segment reaches U through a face, edge or
     * corner, and the voxel(s) it crosses just before U all have to be non-blocking, which leaves a face
     * neighbour of U that is free or is the sensor's own voxel. So U is seen only if U is a @e frontier voxel
     * (unknown with at least one free face neighbour), or U is the sensor's own voxel or one of its six face
     * neighbours. The queries therefore enumerate only those voxels inside the sensor's view bounds (frontier
     * voxels are kept per vertical column, sorted by z) and cast one ray to each; the result is exactly that of
     * testing every unknown voxel of the map.
     *
     * Immutable after construction: all queries are const and thread-safe.
     */
    class SensorVisibility
    {
    public:
        /** @brief Work counters of a query (accumulated, never reset by the queries). */
        struct Stats
        {
            std::size_t candidates{0};  ///< voxels in view that were tested for line of sight
            std::size_t rays{0};        ///< rays cast (one per candidate)
            std::size_t cells{0};       ///< voxels traversed by those rays (RayHit::cellsVisited)
        };

        /**
         * @brief Index the frontier voxels of @p map for @p sensor. O(voxel count).
         * @throws errt::Exception if either pointer is null.
         */
        SensorVisibility(std::shared_ptr<const PlanningMap> map, std::shared_ptr<const SensorModel> sensor);

        /** @brief The map. */
        const PlanningMap &map() const { return *map_; }
        /** @brief The map, shared. */
        const std::shared_ptr<const PlanningMap> &mapPtr() const { return map_; }
        /** @brief The sensor model. */
        const SensorModel &sensor() const { return *sensor_; }
        /** @brief The sensor model, shared. */
        const std::shared_ptr<const SensorModel> &sensorPtr() const { return sensor_; }

        /** @brief Number of frontier voxels (unknown voxels with a free face neighbour) in the grid. */
        std::size_t frontierCount() const { return frontierZ_.size(); }
        /** @brief True when @p v is a frontier voxel. */
        bool isFrontier(const Eigen::Vector3i &v) const
        {
            return map_->isInside(v) && frontier_[map_->linearIndex(v)] != 0;
        }

        /** @brief The rule of the class description, for one voxel (any voxel; false unless it is unknown). */
        bool sees(const Eigen::Vector3d &sensor, const Eigen::Vector3i &voxel) const;

        /**
         * @brief Append to @p out the linear indices (PlanningMap::linearIndex) of every unknown voxel seen from
         * @p sensor, each once, in a fixed order. Returns the number appended. Non-finite positions see nothing.
         */
        std::size_t visibleFrom(const Eigen::Vector3d &sensor, std::vector<std::uint32_t> &out,
                                Stats *stats = nullptr) const;

        /** @brief True when at least one unknown voxel is seen from @p sensor (stops at the first). */
        bool seesAnyUnknown(const Eigen::Vector3d &sensor, Stats *stats = nullptr) const;

        /**
         * @brief Mask over the grid's linear indices: 1 for free voxels whose centre has some frontier voxel
         * centre inside its view bounds (SensorModel::viewExtent()), 0 otherwise. A free voxel centre outside the
         * mask sees no unknown voxel. O(voxel count).
         */
        std::vector<std::uint8_t> viewpointCandidateMask() const;

    private:
        template <typename F>
        bool forEachCandidate(const Eigen::Vector3d &sensor, F &&f) const;

        std::shared_ptr<const PlanningMap> map_;
        std::shared_ptr<const SensorModel> sensor_;
        Bounds extent_;
        std::vector<std::uint8_t> frontier_;        // per voxel: 1 when frontier
        std::vector<std::uint32_t> columnOffsets_;  // CSR over columns x + nx * y
        std::vector<std::int32_t> frontierZ_;       // z of each frontier voxel, sorted within a column
        std::vector<std::uint32_t> rowOffsets_;     // CSR over rows y into rowColumns_
        std::vector<std::int32_t> rowColumns_;      // x of the non-empty columns of each row, sorted
    };
}  // namespace errt
