#pragma once

#include <errt/planners/Candidate.h>
#include <errt/planners/ExplorationParameters.h>

#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace errt
{
    class MultiGoalRegion;

    OMPL_CLASS_FORWARD(ERRT);

    /**
     * @anchor gERRT
     * @par Short description
     * Exploration-RRT: one RRT* tree grown toward many candidate goals (an errt::MultiGoalRegion); after a fixed
     * number of iterations a tree path to every reached goal is extracted (to the lowest-cost vertex in its ball
     * with a valid straight motion to the goal, else the lowest-cost one), improved (goal joined
     * to the first collision-free vertex from the root, redundant vertices removed, interpolated at a fixed
     * spacing) and evaluated by a path-level candidate evaluator; the least-cost candidate is the solution (for
     * the default evaluation with an objective other than an ExplorationObjective: the one the objective prefers).
     * With any other goal it behaves exactly as RRT* (bounded by the `iter` parameter as well).
     *
     * Parameters: every member of errt::ExplorationParameters (the paper's Table I and the practical ones) is a
     * declared OMPL parameter under its paper name (`n_goal`, `r_s`, `theta_s` [rad], `l_s`, `K_d`, `K_nu`, `K_a`,
     * `Q_u`, `Q_du` ("a b c" or one number), `iter` (alias `iterations`), `g_res`, `n_p`, `robot_radius`,
     * `goal_radius`, `interpolation_spacing`, `seed`, `pruning`, `local_box`, `local_box_half_extent`,
     * `min_goal_distance`) with its validation interval as range suggestion. RRT*'s own parameters (`range`,
     * `goal_bias`, `rewire_factor`, `use_k_nearest`, ...) are read as strictly, with their accepted intervals as
     * range suggestions (`range`: 0, RRT*'s automatic range, or any finite number >= ExplorationParameters::kMinRange;
     * docs/planner.md). The tree uses `iter`, `range` and `interpolation_spacing`; the others configure the exploration
     * evaluation, which is built outside the planner (errt::ExplorationProblem fills them with
     * setExplorationParameters() and builds goals, sensor, NMPC and evaluator from the same struct), and are held here
     * so that one object carries the whole configuration of a call (Planner::params(), ompl::tools::Benchmark). Three
     * of them act on the planner itself as well: `seed` is the planner's own seed (setLocalSeed(); set through params()
     * or setExplorationParameters() it seeds the planner, and it reports the seed in use), `pruning` switches the
     * lower-bound pruning of the objective-driven evaluation, and when the problem's objective is an
     * errt::ExplorationObjective whose weights differ from `K_d`, `K_nu`, `K_a`, solve() warns (the objective's weights
     * rank the candidates). Setting a value outside its interval through params() fails (setParam() returns false, a
     * warning names the parameter and its bound, the value is unchanged); the C++ setters throw errt::Exception.
     *
     * Termination: the condition given to solve() bounds the tree (with `iter`) and is checked again between the
     * candidates of the later stages (improvement runs in order of tree cost): once it has fired, the reached
     * candidate of least tree cost is still improved and
     * evaluated, the others that could still win are marked Candidate::interrupted (pruned ones stay pruned), and
     * the best candidate evaluated so far is selected.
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
            None,            ///< solve() has not run since construction or clear()
            InvalidStart,    ///< no valid start state (PlannerStatus::INVALID_START)
            NoGoals,         ///< the MultiGoalRegion holds no goal (PlannerStatus::INVALID_GOAL): nothing to explore
            NoGoalReached,   ///< goals exist, none reached or all excluded by the evaluator
                             ///< (APPROXIMATE_SOLUTION/TIMEOUT)
            Interrupted,     ///< goals were reached, but the termination condition fired before any of them
                             ///< could be evaluated to a cost (TIMEOUT)
            Selected,        ///< a candidate was selected / an exact solution was found (EXACT_SOLUTION)
            InvalidSettings  ///< settings solve() refuses (PlannerStatus::ABORT, with an error naming them)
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

        /**
         * @brief A CandidateEvaluator that also receives solve()'s termination condition: it should check it
         * between candidates and, once it fires, leave the rest with cost NaN and Candidate::interrupted set.
         */
        using TerminableEvaluator =
            std::function<void(std::vector<Candidate> &, const ompl::base::PlannerTerminationCondition &)>;

        /**
         * @brief The planner on @p si, with ExplorationParameters' defaults except the range: as a drop-in RRT*, it
         * keeps RRT*'s automatic range (0.2 of the space's extent, at setup()) until setRange() or
         * setExplorationParameters() sets one (ExplorationProblem sets the struct's 1.5 m).
         */
        explicit ERRT(const ompl::base::SpaceInformationPtr &si);

        ~ERRT() override;

        /**
         * @brief Seed the planner's own random choices (goal bias, and the pivots of its nearest-neighbour structure,
         * SeededNearestNeighborsGNAT) with @p seed instead of seeds drawn from OMPL's process-wide sequence; give
         * the space a seeded state sampler too for a fully reproducible tree.
         */
        void setLocalSeed(std::uint_fast32_t seed);

        /**
         * @brief RRT*'s setup, with a SeededNearestNeighborsGNAT (seeded from the planner's seed) on a metric space
         * unless a structure was set with setNearestNeighbors() before.
         */
        void setup() override;

        using ompl::base::Planner::solve;

        /**
         * @brief Grow the tree for at most `iterations` iterations or until @p ptc, then extract and select. Unlike
         * RRT*, it stops at the iteration budget even with time left (the paper's `iter`; set it high for an anytime
         * planner). Returns ABORT, with an error naming it, for a range or goal bias that RRT*'s C++ setters took
         * but params() refuses, and, with a MultiGoalRegion, for RRT*'s `informed_sampling`, `sample_rejection`,
         * `new_state_rejection` and `tree_pruning` (each keeps the tree to what can improve the path to the nearest
         * goal, so the other goals would not be reached).
         */
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;

        /**
         * @brief Clear the tree and all per-goal results. The goal bias restarts from its seed (the last
         * setLocalSeed(), else the one drawn at construction) and a MultiGoalRegion goal samples from its first goal
         * again, so a re-solve replays the tree when the space's state sampler is seeded too (as
         * errt::ExplorationProblem's is).
         */
        void clear() override;

        /**
         * @brief The tree. After a multi-goal solve() each reached goal's vertex is a goal vertex with tag = goal
         * index + 1 (a vertex that is the best of several goals carries the first one's tag).
         */
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** @brief Iterations per solve() (the paper's `iter`). @throws errt::Exception outside [1, 1e8]. */
        void setIterations(unsigned int iterations);
        /** @brief Iterations per solve(). */
        unsigned int getIterations() const { return exploration_.iter; }

        /** @brief Spacing of the interpolated path points. @throws errt::Exception outside [0.01, 100]. */
        void setInterpolationSpacing(double spacing);
        /** @brief Spacing of the interpolated path points. */
        double getInterpolationSpacing() const { return exploration_.interpolationSpacing; }

        /**
         * @brief Set every parameter at once (also RRT*'s `range` from @p parameters.range, and the planner's own
         * seed from @p parameters.seed, as setLocalSeed()).
         * @throws errt::Exception naming the first bad parameter (ExplorationParameters::validate()).
         */
        void setExplorationParameters(const ExplorationParameters &parameters);
        /**
         * @brief Every parameter; `range` is RRT*'s current one (0 while it is automatic, before setup(); so that
         * setExplorationParameters(getExplorationParameters()) keeps an automatic range), `seed` the planner's own.
         */
        ExplorationParameters getExplorationParameters() const;

        /**
         * @brief Replace the candidate evaluator; an empty function restores the default: with an
         * errt::ExplorationObjective as the problem's objective its path-level totals (nu == 0 and non-converged
         * NMPC solves excluded, exact lower-bound pruning of NMPC solves unless the `pruning` parameter is 0, the
         * termination condition checked before each solve), else the improved path's cost under the problem's
         * objective, the objective's preferred one selected.
         */
        void setCandidateEvaluator(CandidateEvaluator evaluator);
        /** @brief As setCandidateEvaluator(), for an evaluator that takes the termination condition. */
        void setTerminableEvaluator(TerminableEvaluator evaluator);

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

        /** @brief Whether the last solve() left a reached candidate unimproved or unevaluated (termination). */
        bool wasInterrupted() const;

    protected:
        /**
         * @brief Calls the candidate evaluator (or the default, see setCandidateEvaluator()); override for a
         * different path-level evaluation. @p ptc is solve()'s termination condition.
         */
        virtual void evaluateCandidates(std::vector<Candidate> &candidates,
                                        const ompl::base::PlannerTerminationCondition &ptc);

    private:
        void resetResults();
        /** Sets the `seed` parameter's value to @p seed when it lies in that parameter's interval [1, 2^32 - 1]. */
        void reportSeedIfInInterval(std::uint_fast32_t seed);
        /** An OMPL warning when the problem's ExplorationObjective weighs differently from K_d, K_nu, K_a here. */
        void warnIfWeightsDiffer() const;
        void extractCandidates(const MultiGoalRegion &goals, const ompl::base::PlannerTerminationCondition &ptc);
        void evaluateWithObjective(std::vector<Candidate> &candidates,
                                   const ompl::base::PlannerTerminationCondition &ptc) const;
        void updateExploration(const std::function<void(ExplorationParameters &)> &change);
        /** Re-declares RRT*'s parameters with ERRT's strict reading and their accepted intervals. */
        void readInheritedParamsStrictly();
        template <typename T>
        void declareExplorationParam(const std::string &name, T ExplorationParameters::*member,
                                     const std::string &range, std::function<void(T)> afterSet = {});
        void declareVectorParam(const std::string &name, Eigen::Vector3d ExplorationParameters::*member,
                                const std::string &range);

        ExplorationParameters exploration_;
        std::uint_fast32_t localSeed_;  ///< the goal bias's seed, restored by clear()
        TerminableEvaluator evaluator_;
        std::vector<Candidate> candidates_;
        std::vector<const Motion *> candidateMotions_;
        int selected_{-1};
        Outcome outcome_{Outcome::None};
        StageTimes times_;
        std::atomic<unsigned int> progressIterations_{0};
        std::atomic<unsigned int> goalsReached_{0};
        std::atomic<double> bestCostProgress_;
        std::atomic<double> gainProgress_;
    };

    /** @brief "none", "invalid_start", "no_goals", "no_goal_reached", "interrupted", "selected" or
     * "invalid_settings". */
    const char *toString(ERRT::Outcome outcome);
}  // namespace errt
