#pragma once

#include <errt/sensor/SensorVisibility.h>

#include <ompl/base/PlannerStatus.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace errt
{
    /**
     * @brief The "frontier + RRT*" baseline policy: choose one of the candidate goals (viewpoints, e.g. from
     * errt::GoalGenerator) and plan to it with OMPL's stock ompl::geometric::RRTstar.
     *
     * Rule (rank()): every goal gets its gain g, the number of unknown voxels seen from the goal point alone
     * (SensorVisibility::visibleFrom, the same lidar model and map as ERRT's information gain), and its
     * straight-line distance d from the robot; goals with g = 0 are dropped and the rest are ordered by the score
     * @code
     *   s = g / (d + d0)        (d0 = Options::distanceOffset)
     * @endcode
     * best first (ties: smaller d, then smaller goal index). d0 > 0 keeps the score finite at the robot and
     * tempers the preference for goals right next to it; d0 -> infinity picks the largest gain, d0 -> 0 the best
     * gain per metre.
     *
     * plan() runs the whole policy: rank, then for the best goals in turn (at most Options::maxTries): skip a goal
     * whose state is invalid, else grow a fresh RRTstar (range Options::range, Options::iterations iterations or
     * until the termination condition) from the robot to an ompl::base::GoalState at the goal with threshold
     * Options::goalRadius. The first goal reached (EXACT_SOLUTION) gives the result: the RRT* path, joined to the
     * goal point itself when it ended inside the ball short of it and the motion is valid, interpolated at
     * Options::interpolationSpacing. A goal not reached counts as a try and the next one is attempted.
     *
     * Requirements: @p si a set-up RealVectorStateSpace(3) SpaceInformation with the validity checker and motion
     * validator of the same map as the visibility (as errt::ExplorationProblem builds them); plan() calls
     * si->setup() when it is not set up yet. Determinism: RRT*'s own random choices come from Options::seed (try k
     * uses seed + k), its samples from the space's state sampler, which SeededRealVectorSampler::seedSpace() seeds
     * (ExplorationProblem does both); rank() is deterministic.
     *
     * rank() and plan() are const and share no mutable state: one selector may serve several threads, on space
     * informations that are set up (setup() of one shared by threads would race).
     */
    class FrontierSelector
    {
    public:
        /** @brief Parameters. */
        struct Options
        {
            /** d0: distance offset of the score [m] (finite, > 0). */
            double distanceOffset{1.0};
            /** K: goals to try in plan() before giving up (>= 1). */
            std::size_t maxTries{10};
            /** RRT* iterations per try (>= 1). */
            unsigned int iterations{1500};
            /** RRT*'s extension range [m]: as ExplorationParameters::range (0 for RRT*'s automatic range). */
            double range{1.5};
            /** Radius of the goal ball [m] (finite, > 0). */
            double goalRadius{0.5};
            /** Spacing of the returned path points [m] (finite, > 0). */
            double interpolationSpacing{0.75};
            /** Seed of RRT*'s own random choices (0: a seed from OMPL's process-wide sequence). Its samples come from
             *  the space's state sampler: seed that too for reproducible paths (ExplorationProblem does). */
            std::uint64_t seed{0};

            /** @brief Empty when valid, else a message naming the first bad option and its bound. */
            std::string validate() const;
        };

        /** @brief One ranked goal. */
        struct Scored
        {
            std::size_t index{0};  ///< index into the goals given to rank()
            Eigen::Vector3d goal;  ///< the goal point
            std::size_t gain{0};   ///< g: unknown voxels seen from the goal
            double distance{0.0};  ///< d: straight-line distance from the robot [m]
            double score{0.0};     ///< g / (d + d0)
        };

        /** @brief How plan() ended. */
        enum class Status
        {
            Reached,       ///< a goal was reached; Result::path leads to it
            NoGoal,        ///< no goal sees unknown space (none given, or every gain is 0)
            Unreachable,   ///< maxTries goals (or all) were tried, none reached
            InvalidStart,  ///< the robot position is out of bounds or invalid
            Interrupted    ///< the termination condition fired before a goal was reached
        };

        /** @brief The result of plan(). */
        struct Result
        {
            Status status{Status::NoGoal};  ///< see Status
            /// EXACT_SOLUTION when Reached; TIMEOUT when no goal was reached (Unreachable, Interrupted: the status
            /// of a failed search, never RRT*'s APPROXIMATE_SOLUTION, which tests true); INVALID_START; INVALID_GOAL
            /// (NoGoal)
            ompl::base::PlannerStatus plannerStatus;
            std::vector<Scored> ranking;        ///< rank()'s order
            std::size_t tries{0};               ///< goals attempted (invalid goals included)
            int chosen{-1};                     ///< index into ranking of the goal reached, or -1
            std::vector<Eigen::Vector3d> path;  ///< robot -> goal, interpolated (empty unless Reached)
            double length{0.0};                 ///< length of path [m]
            std::string message;                ///< one line on the outcome
        };

        /**
         * @brief A selector scoring goals on @p visibility.
         * @throws errt::Exception for a null pointer or invalid options (Options::validate()).
         */
        FrontierSelector(std::shared_ptr<const SensorVisibility> visibility, const Options &options);
        /** @brief A selector with default options. */
        explicit FrontierSelector(std::shared_ptr<const SensorVisibility> visibility);

        /** @brief The options. */
        const Options &options() const { return options_; }
        /** @brief Replace the options. @throws errt::Exception if they are invalid. */
        void setOptions(const Options &options);

        /**
         * @brief The goals with gain > 0, best score first (see the class description).
         * @throws errt::Exception if @p robot or a goal is not finite.
         */
        std::vector<Scored> rank(const std::vector<Eigen::Vector3d> &goals, const Eigen::Vector3d &robot) const;

        /** @brief Index into @p goals of the best goal by rank(), or -1 when no goal has gain. */
        int select(const std::vector<Eigen::Vector3d> &goals, const Eigen::Vector3d &robot) const;

        /**
         * @brief The whole policy on @p si: rank @p goals, plan to the best with RRT*, fall back to the next best
         * (see the class description).
         * @throws errt::Exception for a null @p si, a space that is not a RealVectorStateSpace(3), or non-finite
         * input.
         */
        Result plan(
            const ompl::base::SpaceInformationPtr &si, const Eigen::Vector3d &robot,
            const std::vector<Eigen::Vector3d> &goals,
            const ompl::base::PlannerTerminationCondition &ptc = ompl::base::plannerNonTerminatingCondition()) const;

    private:
        std::shared_ptr<const SensorVisibility> visibility_;
        Options options_;
    };

    /** @brief "reached", "no_goal", "unreachable", "invalid_start" or "interrupted". */
    const char *toString(FrontierSelector::Status status);
}  // namespace errt
