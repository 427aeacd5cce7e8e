#pragma once

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <vector>

namespace errt
{
    /**
     * @brief The paper's trajectory improvement (Section III, "Multi-goal RRT*") on a tree path to a goal.
     *
     * Three steps, each available alone:
     * 1. connectGoal(): walk the vertex chain from the root; the first vertex v_i with a collision-free straight
     *    motion to the goal (si->checkMotion(v_i, goal), the goal state itself valid) is joined to the goal and
     *    the vertices after it are dropped. If no vertex connects, the chain is kept unchanged.
     * 2. removeRedundant(): greedy from the start; a vertex is redundant when the last kept vertex before it
     *    connects collision-free to the vertex after it, and is then dropped. The endpoints are always kept.
     * 3. interpolate(): every segment a -> b is cut into points at exactly `spacing` from a along the segment,
     *    then b; consecutive points are at most `spacing` apart (the last gap of a segment of length L at most
     *    spacing + 1e-9 max(1, L): no point is put a rounding error before b) and every kept vertex (corners and
     *    both endpoints) is a point of the result, bit-identical; repeated states add no point.
     *
     * Motions are checked with the space information's motion validator, which assumes the first state of a
     * motion valid; the tree vertices are valid by construction.
     */
    class TrajectoryImprover
    {
    public:
        /** @brief Improve paths on @p si with points @p spacing apart. @throws errt::Exception unless spacing > 0. */
        TrajectoryImprover(ompl::base::SpaceInformationPtr si, double spacing);

        /** @brief Set the interpolation spacing. @throws errt::Exception unless finite and > 0. */
        void setSpacing(double spacing);
        /** @brief The interpolation spacing. */
        double getSpacing() const { return spacing_; }

        /**
         * @brief Step 1 on @p chain (root first). Returns the kept vertices followed by @p goal if it connects;
         * @p connected (if not null) tells which case happened.
         */
        std::vector<const ompl::base::State *> connectGoal(const std::vector<const ompl::base::State *> &chain,
                                                           const ompl::base::State *goal,
                                                           bool *connected = nullptr) const;

        /** @brief Step 2 on @p path. */
        std::vector<const ompl::base::State *> removeRedundant(
            const std::vector<const ompl::base::State *> &path) const;

        /** @brief Step 3 on @p path: the interpolated states as a path (copies). */
        ompl::geometric::PathGeometric interpolate(const std::vector<const ompl::base::State *> &path) const;

        /** @brief Steps 1-3 in turn. */
        ompl::geometric::PathGeometric improve(const std::vector<const ompl::base::State *> &chain,
                                               const ompl::base::State *goal, bool *connected = nullptr) const;

    private:
        ompl::base::SpaceInformationPtr si_;
        double spacing_;
    };
}  // namespace errt
