#pragma once

#include <errt/planners/Candidate.h>

#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <atomic>
#include <functional>
#include <vector>

namespace errt
{
    class MultiGoalRegion;

    OMPL_CLASS_FORWARD(ERRT);

    /**
     * @anchor gERRT
     * @par Short description
     * Exploration-RRT: one RRT* tree grown toward many candidate goals (an errt::MultiGoalRegion); after a fixed
     * number of iterations the lowest-cost tree path to every reached goal is extracted, improved (goal joined
     * to the first collision-free vertex from the root, redundant vertices removed, interpolated at a fixed
     * spacing) and evaluated by a path-level candidate evaluator; the least-cost candidate is the solution.
     * With any other goal it behaves exactly as RRT* (bounded by the `iterations` parameter as well).
     * @par External documentation
     * B. Lindqvist, A. Agha-mohammadi and G. Nikolakopoulos, Exploration-RRT: A multi-objective Path Planning
     * and Exploration Framework for Unknown and Unstructured Environments, IEEE/RSJ International Conference on
     * Intelligent Robots and Systems (IROS), 2021 (Section III: Algorithm 3, "Multi-goal RRT*", "Cost Calculation").
     */
    class ERRT : public ompl::geometric::RRTstar
    {
    public:
        /** @brief What the last solve() ended with. */
        enum class Outcome
        {
            None,           ///< solve() has not run since construction or clear()
            InvalidStart,   ///< no valid start state (PlannerStatus::INVALID_START)
            NoGoals,        ///< the MultiGoalRegion holds no goal (PlannerStatus::INVALID_GOAL): nothing to explore
            NoGoalReached,  ///< goals exist, none reached or all excluded by the evaluator
                            ///< (APPROXIMATE_SOLUTION/TIMEOUT)
            Selected        ///< a candidate was selected / an exact solution was found (EXACT_SOLUTION)
        };

        /** @brief Wall-clock seconds spent in each stage of the last solve(). */
        struct StageTimes
        {
            double tree{0.0};         ///< RRT* tree growth
            double improvement{0.0};  ///< candidate extraction and trajectory improvement
            double evaluation{0.0};   ///< candidate evaluation and selection
            double total{0.0};        ///< the whole solve()
        };

        /**
         * @brief Path-level evaluation: must set @c cost of every reached candidate (the least cost is
         * selected; NaN excludes a candidate). It is called once per solve() with all candidates.
         */
        using CandidateEvaluator = std::function<void(std::vector<Candidate> &)>;

        /** @brief The planner on @p si. */
        explicit ERRT(const ompl::base::SpaceInformationPtr &si);

        ~ERRT() override;

        using ompl::base::Planner::solve;

        /** @brief Grow the tree for at most `iterations` iterations or until @p ptc, then extract and select. */
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;

        /** @brief Clear the tree and all per-goal results. */
        void clear() override;

        /**
         * @brief The tree. After a multi-goal solve() each reached goal's vertex is a goal vertex with tag = goal
         * index + 1 (a vertex that is the best of several goals carries the first one's tag).
         */
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** @brief Iterations per solve() (the paper's `iter`). @throws errt::Exception for 0. */
        void setIterations(unsigned int iterations);
        /** @brief Iterations per solve(). */
        unsigned int getIterations() const { return iterationLimit_; }

        /** @brief Spacing of the interpolated path points. @throws errt::Exception unless finite and > 0. */
        void setInterpolationSpacing(double spacing);
        /** @brief Spacing of the interpolated path points. */
        double getInterpolationSpacing() const { return interpolationSpacing_; }

        /** @brief Replace the candidate evaluator; an empty function restores the default (cost = length). */
        void setCandidateEvaluator(CandidateEvaluator evaluator);

        /** @brief The candidates of the last multi-goal solve(), one per goal in goal order. */
        const std::vector<Candidate> &getCandidates() const { return candidates_; }

        /** @brief Index into getCandidates() of the selected candidate, or -1. */
        int getSelected() const { return selected_; }

        /** @brief Outcome of the last solve(). */
        Outcome getOutcome() const { return outcome_; }

        /** @brief Stage timings of the last solve(). */
        const StageTimes &getStageTimes() const { return times_; }

        /** @brief Number of goals reached by the last multi-goal solve(). */
        unsigned int getGoalsReached() const { return goalsReached_.load(); }

    protected:
        /** @brief Calls the candidate evaluator; override for a different path-level evaluation. */
        virtual void evaluateCandidates(std::vector<Candidate> &candidates);

    private:
        void resetResults();
        void extractCandidates(const MultiGoalRegion &goals);

        unsigned int iterationLimit_{1500};
        double interpolationSpacing_{0.75};
        CandidateEvaluator evaluator_;
        std::vector<Candidate> candidates_;
        std::vector<const Motion *> candidateMotions_;
        int selected_{-1};
        Outcome outcome_{Outcome::None};
        StageTimes times_;
        std::atomic<unsigned int> progressIterations_{0};
        std::atomic<unsigned int> goalsReached_{0};
        std::atomic<double> bestCostProgress_;
    };
}  // namespace errt
