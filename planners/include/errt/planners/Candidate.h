#pragma once

#include <ompl/geometric/PathGeometric.h>

#include <cstddef>
#include <limits>
#include <memory>

namespace errt
{
    /** @brief One goal's result after an ERRT solve: its tree path, its improved path and its evaluation. */
    struct Candidate
    {
        /** @brief Index of the goal in the MultiGoalRegion. */
        std::size_t goal{0};
        /** @brief Whether a tree vertex lies inside the goal's ball; when false the paths are null. */
        bool reached{false};
        /**
         * @brief Cost (planner objective) of the goal's tree vertex: the lowest-cost vertex inside the goal's ball
         * with a valid straight motion to the goal, else the lowest-cost vertex inside the ball.
         */
        double treeCost{std::numeric_limits<double>::infinity()};
        /** @brief The tree path, root ... the goal's tree vertex (see treeCost). */
        std::shared_ptr<ompl::geometric::PathGeometric> treePath;
        /** @brief Whether the improvement joined the goal centre itself (otherwise the path ends at the vertex). */
        bool goalConnected{false};
        /** @brief The improved and interpolated path: these states are the trajectory. */
        std::shared_ptr<ompl::geometric::PathGeometric> path;
        /** @brief Length of @c path (sum of state distances). */
        double length{std::numeric_limits<double>::infinity()};
        /**
         * @brief Path-level cost from the candidate evaluator, the least selected; the default evaluation without an
         * ExplorationObjective sets the path's cost under the problem's objective and selects the one the objective
         * prefers (ompl::base::OptimizationObjective::isCostBetterThan).
         */
        double cost{std::numeric_limits<double>::infinity()};
        /** @brief Information gain nu of @c path when the evaluation computed it, else NaN. */
        double informationGain{std::numeric_limits<double>::quiet_NaN()};
        /**
         * @brief Reached, but not improved (@c path null) or not evaluated (@c cost NaN) because the planner's
         * termination condition fired after the tree stage.
         */
        bool interrupted{false};

        /**
         * @brief Whether @p path leaves its first state (at least two states and a length > 0). The exploration
         * evaluations exclude a path that does not: the robot would have nothing to fly.
         */
        static bool moves(const ompl::geometric::PathGeometric &path)
        {
            return moves(path.getStateCount(), path.length());
        }
        /** @brief moves() of a path of @p stateCount states and length @p length. */
        static bool moves(std::size_t stateCount, double length) { return stateCount >= 2 && length > 0.0; }
    };
}  // namespace errt
