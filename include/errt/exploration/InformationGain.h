#pragma once

#include <errt/map/PlanningMap.h>
#include <errt/sensor/SensorModel.h>
#include <errt/sensor/SensorVisibility.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace errt
{
    /**
     * @brief Information gain of a path (paper, Algorithm 2): the number nu of @e distinct unknown voxels seen
     * (SensorVisibility: in view and with clear line of sight) from at least one point of the path.
     *
     * The path is given as its points, already interpolated (InformationGainObjective interpolates an OMPL
     * path). De-duplication is exact: a per-thread stamp array over the map's linear indices, so a path of n
     * points with H sightings costs O(H), never O(H^2).
     *
     * Candidate paths of a tree share prefixes, so the set of voxels seen from each point is cached, keyed by
     * the exact coordinates of the point (bit-for-bit; -0.0 and 0.0 are the same key): a point evaluated once is
     * never ray-cast again by this object. Evaluating many candidates is then one ray-casting pass over the
     * distinct points plus one cheap union per path.
     *
     * Thread safety: every const member function may be called concurrently from several threads (the cache
     * is guarded by a shared mutex, scratch buffers come from a guarded pool, counters are atomic). The object
     * is bound to one map snapshot: build a new one when the map changes.
     */
    class InformationGain
    {
    public:
        /** @brief Tuning. */
        struct Options
        {
            /** Maximum number of points whose visible sets are kept (0 disables the cache). When full, further
             * points are computed but not stored. */
            std::size_t cacheCapacity{1u << 20};
        };

        /** @brief Gain of one path. */
        struct Result
        {
            /** nu: number of distinct unknown voxels seen from the path. */
            std::size_t gain{0};
            /** For each path point, the number of voxels it sees that no earlier point saw (sums to gain). */
            std::vector<std::size_t> newPerPoint;
            /** The seen voxels as linear indices (PlanningMap::linearIndex / voxelAt), in order of first sight. */
            std::vector<std::uint32_t> voxels;
        };

        /** @brief Work counters accumulated since construction (or resetStats()). */
        struct Stats
        {
            std::size_t pointsEvaluated{0};  ///< path points processed
            std::size_t cacheHits{0};        ///< points whose visible set came from the cache
            std::size_t pointsComputed{0};   ///< points ray-cast
            std::size_t rays{0};             ///< rays cast
            std::size_t cells{0};            ///< voxels traversed by those rays
        };

        /** @brief Gain on the map and sensor of @p visibility. @throws errt::Exception if it is null. */
        InformationGain(std::shared_ptr<const SensorVisibility> visibility, const Options &options);
        /** @brief Gain with default options. */
        explicit InformationGain(std::shared_ptr<const SensorVisibility> visibility);
        /** @brief Gain of @p sensor on @p map (builds its own SensorVisibility). */
        InformationGain(std::shared_ptr<const PlanningMap> map, std::shared_ptr<const SensorModel> sensor,
                        const Options &options);
        /** @brief Gain of @p sensor on @p map with default options. */
        InformationGain(std::shared_ptr<const PlanningMap> map, std::shared_ptr<const SensorModel> sensor);
        ~InformationGain();
        InformationGain(const InformationGain &) = delete;
        InformationGain &operator=(const InformationGain &) = delete;

        /** @brief The visibility rule in use. */
        const SensorVisibility &visibility() const { return *visibility_; }
        /** @brief The map. */
        const PlanningMap &map() const { return visibility_->map(); }
        /** @brief The options. */
        const Options &options() const { return options_; }

        /**
         * @brief nu, the per-point counts and the voxel set of @p path.
         * @throws errt::Exception if a point is not finite (the message gives its index).
         */
        Result evaluate(const std::vector<Eigen::Vector3d> &path) const;

        /** @brief nu of @p path only (skips collecting the voxel set). */
        std::size_t gain(const std::vector<Eigen::Vector3d> &path) const;

        /** @brief evaluate() for each of @p paths, sharing the per-point cache. */
        std::vector<Result> evaluateAll(const std::vector<std::vector<Eigen::Vector3d>> &paths) const;

        /** @brief gain() for each of @p paths, sharing the per-point cache. */
        std::vector<std::size_t> gains(const std::vector<std::vector<Eigen::Vector3d>> &paths) const;

        /** @brief Linear indices of the unknown voxels seen from @p point (through the cache). */
        std::vector<std::uint32_t> visibleFrom(const Eigen::Vector3d &point) const;

        /** @brief Number of points in the cache. */
        std::size_t cacheSize() const;
        /** @brief Drop the cache (safe while other threads evaluate: their results stay exact). */
        void clearCache();

        /** @brief The work counters. */
        Stats stats() const;
        /** @brief Zero the work counters. */
        void resetStats();

    private:
        struct Impl;
        struct Workspace;
        std::size_t accumulate(const std::vector<Eigen::Vector3d> &path, Workspace &ws,
                               std::vector<std::size_t> *perPoint, std::vector<std::uint32_t> *voxels) const;

        std::shared_ptr<const SensorVisibility> visibility_;
        Options options_;
        std::unique_ptr<Impl> impl_;
    };
}  // namespace errt
