#pragma once

#include <ompl/base/goals/GoalSampleableRegion.h>

#include <atomic>
#include <cstddef>
#include <vector>

namespace errt
{
    OMPL_CLASS_FORWARD(MultiGoalRegion);

    /**
     * @brief A goal made of N balls (centre state, radius): a state satisfies the goal when it lies inside any
     * of them.
     *
     * Distances are the space information's state distance (for SE3 this includes the rotation term), so the
     * balls agree with the nearest-neighbour queries of OMPL planners. sampleGoal() returns the goal centres in
     * turn (0, 1, ..., N-1, 0, ...), deterministically; maxSampleCount() is 1000 * N so that RRT*'s goal bias,
     * which stops once it holds maxSampleCount() goal vertices, stays on while the tree reaches many goals. So it is
     * not OMPL's "samples before repeating" (N): RRT* (with no intermediate-solution callback) adds a goal centre
     * drawn again as a duplicate vertex with a zero-length edge (5-13 in ERRT's trees of 84-134 vertices on the 30 %
     * cave, seeds 1-5), and planners that take goal states through PlannerInputStates::nextGoal (RRTConnect,
     * PRM, ...) may receive each centre many times (docs/planner.md).
     *
     * Thread safety: the query methods are const and may run concurrently. sampleGoal() advances an atomic
     * cursor, so concurrent callers each get a goal, but the order in which they get them is then unspecified.
     * addGoal() and clearGoals() must not run concurrently with anything else.
     */
    class MultiGoalRegion : public ompl::base::GoalSampleableRegion
    {
    public:
        /** @brief An empty region (no goal) on @p si. */
        explicit MultiGoalRegion(const ompl::base::SpaceInformationPtr &si);

        ~MultiGoalRegion() override;

        MultiGoalRegion(const MultiGoalRegion &) = delete;
        MultiGoalRegion &operator=(const MultiGoalRegion &) = delete;

        /**
         * @brief Add a goal ball centred on a copy of @p state with radius @p radius; returns its index.
         * @throws errt::Exception for a null state, a state with a non-finite coordinate or outside the space
         * bounds, or a radius that is not finite and > 0.
         */
        std::size_t addGoal(const ompl::base::State *state, double radius);

        /** @brief Remove every goal and reset the sampling cursor. */
        void clearGoals();

        /** @brief Number of goals N. */
        std::size_t getGoalCount() const { return goals_.size(); }

        /** @brief Centre of goal @p i. @throws errt::Exception if @p i >= N. */
        const ompl::base::State *getGoal(std::size_t i) const;

        /** @brief Radius of goal @p i. @throws errt::Exception if @p i >= N. */
        double getGoalRadius(std::size_t i) const;

        /** @brief Whether @p state lies inside goal @p i's ball (distance <= radius); throws errt::Exception for an
         * index out of range, as getGoal() does. */
        bool isInGoal(const ompl::base::State *state, std::size_t i) const;

        /** @brief Indices (ascending) of the goals whose ball contains @p state. */
        std::vector<std::size_t> satisfiedGoals(const ompl::base::State *state) const;

        /** @brief True iff @p state lies inside at least one goal ball. */
        bool isSatisfied(const ompl::base::State *st) const override;

        /** @brief As isSatisfied(st); @p distance (if not null) receives distanceGoal(st). */
        bool isSatisfied(const ompl::base::State *st, double *distance) const override;

        /** @brief Least distance from @p st to any goal ball (0 inside a ball; +infinity with no goal). */
        double distanceGoal(const ompl::base::State *st) const override;

        /** @brief Copy the next goal centre (cycling through the goals) into @p st. Does nothing with no goal. */
        void sampleGoal(ompl::base::State *st) const override;

        /** @brief 1000 * N (saturated at the largest unsigned int). */
        unsigned int maxSampleCount() const override;

        /** @brief Restart sampleGoal() at goal 0. */
        void resetSampling() { cursor_.store(0); }

        /** @brief Print the goals. */
        void print(std::ostream &out) const override;

    private:
        void checkIndex(std::size_t i) const;

        std::vector<ompl::base::State *> goals_;
        std::vector<double> radii_;
        mutable std::atomic<std::size_t> cursor_{0};
    };
}  // namespace errt
