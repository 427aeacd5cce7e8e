#pragma once

#include <errt/map/PlanningMap.h>
#include <errt/sensor/SensorModel.h>
#include <errt/sensor/SensorVisibility.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace errt
{
    /**
     * @brief Candidate exploration goals (paper, Algorithm 1): points of known free space from which the
     * sensor sees at least one unknown voxel with clear line of sight.
     *
     * A point g is a @e viewpoint when g lies in bounds(), the voxel containing g is Free, the robot sphere at g
     * is clear (PlanningMap::isSphereFree) and SensorVisibility::seesAnyUnknown(g). A goal is a viewpoint at
     * least minRobotDistance from the robot and at least minGoalSpacing from every other goal.
     *
     * Candidates are continuous positions: a free voxel of the sampling region is drawn uniformly, then a point
     * uniformly inside the part of that voxel that lies in the region. Only when this random search finds no goal
     * at all within its attempt budget are voxel centres scanned exhaustively (in a seeded random order, only
     * those with a frontier voxel within view bounds), which either yields goals at voxel centres or proves that
     * none exists:
     *  - Status::NoGoalExists (the exploration-complete signal) is returned when the map has no frontier voxel
     *    (then no free point whatsoever sees an unknown voxel), or when neither the random search nor the scan of
     *    every free voxel centre in bounds found a viewpoint (the robot distance and spacing play no part in this
     *    decision).
     *  - Status::Partial: fewer than goalCount goals (possibly none, when every viewpoint is closer than
     *    minRobotDistance to the robot).
     *
     * With a local box, sampling first uses the box around the robot (clipped to bounds()); when the box yields
     * no goal (random search and scan of its voxel centres), the whole map is used (Result::usedFallback).
     *
     * Deterministic: the same map, options, robot position and seed give the same goals. generate() is const and
     * thread-safe.
     */
    class GoalGenerator
    {
    public:
        /** @brief Parameters. */
        struct Options
        {
            /** n_goal: number of goals wanted (>= 1). */
            std::size_t goalCount{40};
            /** Minimum distance of a goal from the robot position, metres (>= 0). */
            double minRobotDistance{0.0};
            /** Minimum distance between two goals, metres (>= 0). */
            double minGoalSpacing{0.0};
            /** Sample first in a box around the robot, falling back to the whole map when it yields no goal. */
            bool useLocalBox{false};
            /** Half edge lengths of the local box, metres (each > 0 when useLocalBox). */
            Eigen::Vector3d localBoxHalfExtent{15.0, 15.0, 15.0};
            /** Maximum number of random samples per sampling region (>= 1). */
            std::size_t maxAttempts{20000};

            /** @brief Empty when valid, else a message naming the first bad parameter and its bound. */
            std::string validate() const;
        };

        /** @brief Outcome of generate(). */
        enum class Status
        {
            Ok,           ///< goalCount goals
            Partial,      ///< fewer goals (see the class description)
            NoGoalExists  ///< no free position sees unknown space: exploration complete
        };

        /** @brief Goals and how they were found. */
        struct Result
        {
            Status status{Status::NoGoalExists};  ///< see Status
            std::vector<Eigen::Vector3d> goals;   ///< in the order found
            std::size_t attempts{0};              ///< random samples drawn, all regions together
            std::size_t centresScanned{0};        ///< voxel centres tested by the exhaustive scan
            bool usedFallback{false};             ///< the local box yielded nothing; the whole map was used
            bool exhaustive{false};               ///< an exhaustive scan of voxel centres ran
        };

        /**
         * @brief A generator on @p visibility's map and sensor.
         * @throws errt::Exception for a null pointer or invalid options (Options::validate()).
         */
        GoalGenerator(std::shared_ptr<const SensorVisibility> visibility, const Options &options);
        /** @brief A generator with default options. */
        explicit GoalGenerator(std::shared_ptr<const SensorVisibility> visibility);
        /** @brief A generator for @p sensor on @p map (builds its own SensorVisibility). */
        GoalGenerator(std::shared_ptr<const PlanningMap> map, std::shared_ptr<const SensorModel> sensor,
                      const Options &options);
        /** @brief A generator for @p sensor on @p map with default options. */
        GoalGenerator(std::shared_ptr<const PlanningMap> map, std::shared_ptr<const SensorModel> sensor);

        /** @brief The options. */
        const Options &options() const { return options_; }
        /** @brief The visibility rule in use. */
        const SensorVisibility &visibility() const { return *visibility_; }

        /**
         * @brief Generate goals for a robot at @p robot with random seed @p seed.
         * @throws errt::Exception if @p robot is not finite.
         */
        Result generate(const Eigen::Vector3d &robot, std::uint64_t seed) const;

        /** @brief True when @p p is a viewpoint (see the class description). */
        bool isViewpoint(const Eigen::Vector3d &p) const;

    private:
        std::shared_ptr<const SensorVisibility> visibility_;
        Options options_;
        std::vector<std::uint32_t> freeVoxels_;  // linear indices of the free voxels whose box meets bounds()
    };

    /** @brief "ok", "partial" or "no_goal_exists" (underscores, as every toString() of errt). */
    const char *toString(GoalGenerator::Status status);
}  // namespace errt
