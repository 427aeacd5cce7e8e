#pragma once

#include <errt/exploration/InformationGain.h>
#include <errt/nmpc/NmpcSolver.h>
#include <errt/planners/Candidate.h>

#include <ompl/base/PlannerTerminationCondition.h>

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

namespace errt
{
    /**
     * @brief The paper's candidate evaluation (Section III, "Cost Calculation"; Algorithm 3) for ERRT:
     * @code
     *   J_d = K_d * length,   J_e = -K_nu * nu,   J_a = NMPC actuation (eq. 10),   total = K_a * J_a + J_d + J_e
     * @endcode
     * nu is the information gain (InformationGain, Algorithm 2) of the candidate's interpolated path points; J_a
     * comes from one NMPC solve along those points (the first n_p of them) from the measured state. K_a (default 1)
     * is not in the paper, whose cost is the plain sum (K_a = 1); it lets a caller weigh actuation or switch it off.
     *
     * Candidates with nu == 0 are excluded (cost NaN), whatever the weights: a path that sees nothing new does not
     * explore (the paper requires J_e != 0 at its K_nu > 0). So are paths that do not leave the start (one state, or
     * length 0): they have nothing to fly.
     *
     * Exact lower-bound pruning (Options::pruning, on by default): J_a >= 0 and K_a >= 0, so
     * lowerBound = J_d + J_e is a lower bound on total, and total is computed as lowerBound + K_a * J_a (so the
     * bound also holds in floating point). The gains of all candidates are computed first, the candidates are
     * sorted by (lowerBound, index), and the NMPC is solved in that order until the next lower bound is strictly
     * greater than the best total found. A skipped candidate's total is strictly greater than the best, so it can
     * neither win nor tie; a candidate whose bound equals the best total is still solved, so ties are broken by
     * index exactly as full evaluation (least total, then least index) breaks them. Every solve starts from the
     * solver's default initial guess (NmpcSolver::solveAll), so a solve's result does not depend on the order of
     * solves, nor on the thread that ran it: pruned and full evaluation select the same candidate with the same J_a.
     * The solves run in rounds of p = NmpcSolver::getParallelism() candidates (2 by default with the frontal linear
     * solver): the next p candidates in bound order whose bounds do not exceed the best total of the earlier rounds
     * are solved concurrently. A round may solve a candidate that a one-at-a-time evaluation would have pruned (never
     * the reverse); which candidates are solved depends only on p, so the evaluation is deterministic.
     *
     * A pruned candidate's Candidate::cost is +infinity (its Evaluation says it was not solved and gives its
     * lower bound). A candidate whose NMPC solve did not converge is Failed (cost NaN): J_a is the actuation of the
     * optimal inputs, which a failed solve does not give (its status is recorded, see NmpcSummary).
     *
     * Not thread-safe (one NMPC solver); evaluate() may be called repeatedly, each call replaces the results.
     */
    class ExplorationEvaluator
    {
    public:
        /** @brief Weights and switches. */
        struct Options
        {
            /** K_d: weight of the path length, in [0, ExplorationObjective::kMaxWeight]. */
            double distanceWeight{1.0};
            /** K_nu: weight of the information gain, in [0, ExplorationObjective::kMaxWeight]. */
            double gainWeight{1.0};
            /** K_a: weight of the NMPC actuation cost J_a, in [0, ExplorationObjective::kMaxWeight] (the paper's has
             * 1). */
            double actuationWeight{1.0};
            /** Skip NMPC solves of candidates whose lower bound cannot win (exact; see the class description). */
            bool pruning{true};
        };

        /** @brief Why a candidate has or has no total. */
        enum class State
        {
            NotReached,   ///< the goal was not reached: no path
            NoGain,       ///< nu == 0: excluded (cost NaN)
            Pruned,       ///< NMPC not solved: the lower bound already exceeds the best total (cost +infinity)
            Solved,       ///< NMPC solved: total is defined
            Failed,       ///< NMPC did not converge (status not Success / AcceptableLevel) or gave a non-finite or
                          ///< negative J_a: excluded (cost NaN)
            Interrupted,  ///< not evaluated: the termination condition fired first, during the improvement (no path)
                          ///< or before its NMPC solve (cost NaN, Candidate::interrupted)
            NoMotion      ///< the path does not leave the start (one state, or length 0): nothing to fly, excluded
                          ///< (cost NaN); e.g. the start lies in the goal's ball and no vertex there sees the goal
        };

        /** @brief One candidate's evaluation. */
        struct Evaluation
        {
            std::size_t goal{0};                                            ///< goal index (= candidate index)
            State state{State::NotReached};                                 ///< see State
            double length{std::numeric_limits<double>::quiet_NaN()};        ///< path length [m]
            double distanceCost{std::numeric_limits<double>::quiet_NaN()};  ///< J_d = K_d * length
            std::size_t gain{0};                                            ///< nu (when gainComputed)
            bool gainComputed{false};  ///< nu was computed: the candidate has a path that leaves the start
            double explorationCost{std::numeric_limits<double>::quiet_NaN()};  ///< J_e = -K_nu * nu
            double lowerBound{std::numeric_limits<double>::quiet_NaN()};       ///< J_d + J_e
            double actuation{std::numeric_limits<double>::quiet_NaN()};        ///< J_a; NaN unless solved
            NmpcSummary::Status nmpcStatus{NmpcSummary::Status::NotSolved};    ///< status of the NMPC solve
            double total{std::numeric_limits<double>::quiet_NaN()};  ///< lowerBound + K_a * J_a; NaN unless solved

            /** @brief True when the NMPC was solved for this candidate. */
            bool solved() const { return state == State::Solved; }
        };

        /** @brief Wall-clock seconds of the stages of the last evaluate(). */
        struct StageTimes
        {
            double gain{0.0};       ///< information gain of every reached candidate
            double nmpc{0.0};       ///< NMPC solves
            double selection{0.0};  ///< bounds, ordering, totals and the choice
        };

        /**
         * @brief An evaluator using @p gain (its map snapshot and sensor) and @p solver, for a vehicle in the
         * measured state @p state (the solver model's state, e.g. the UAV's [p, v, phi, theta]).
         * @throws errt::Exception for null pointers, a state of the wrong size or not finite, or invalid options.
         */
        ExplorationEvaluator(std::shared_ptr<const InformationGain> gain, NmpcSolverPtr solver,
                             const Eigen::VectorXd &state, const Options &options);
        /** @brief An evaluator with default options. */
        ExplorationEvaluator(std::shared_ptr<const InformationGain> gain, NmpcSolverPtr solver,
                             const Eigen::VectorXd &state);

        /** @brief Set @p candidates' costs (see the class description); keeps every evaluation. */
        void evaluate(std::vector<Candidate> &candidates);

        /**
         * @brief evaluate() that stops solving NMPC problems once @p ptc fires: ptc is checked before every round of
         * solves after the first, so at least one round runs when a candidate needs one; the candidates not solved
         * then are State::Interrupted (cost NaN, Candidate::interrupted set) and the selection is among those solved
         * (no longer guaranteed to equal full evaluation; wasInterrupted() says so). Usable as an
         * ERRT::TerminableEvaluator.
         */
        void evaluate(std::vector<Candidate> &candidates, const ompl::base::PlannerTerminationCondition &ptc);

        /**
         * @brief True when the last evaluate() stopped early at its termination condition, or was given reached
         * candidates that the planner had not improved because its condition fired (State::Interrupted).
         */
        bool wasInterrupted() const { return interrupted_; }

        /** @brief A function for ERRT::setCandidateEvaluator that calls evaluate() on this object (which must outlive
         * it). */
        std::function<void(std::vector<Candidate> &)> candidateEvaluator();

        /** @brief Replace the options. @throws errt::Exception if they are invalid. */
        void setOptions(const Options &options);
        /** @brief The options. */
        const Options &getOptions() const { return options_; }

        /** @brief Replace the measured state. @throws errt::Exception if it is of the wrong size or not finite. */
        void setState(const Eigen::VectorXd &state);
        /** @brief The measured state. */
        const Eigen::VectorXd &getState() const { return state_; }

        /** @brief The evaluations of the last evaluate(), one per candidate in candidate order. */
        const std::vector<Evaluation> &getEvaluations() const { return evaluations_; }
        /** @brief Index of the least-total candidate of the last evaluate() (ties: least index), or -1. */
        int getSelected() const { return selected_; }
        /** @brief Stage timings of the last evaluate(). */
        const StageTimes &getStageTimes() const { return times_; }
        /** @brief NMPC solves in the last evaluate(). */
        std::size_t getSolveCount() const { return solves_; }

        /** @brief Empty when @p options are valid, else a message naming the first bad one and its bound. */
        static std::string validate(const Options &options);

    private:
        std::shared_ptr<const InformationGain> gain_;
        NmpcSolverPtr solver_;
        Eigen::VectorXd state_;
        Options options_;
        std::vector<Evaluation> evaluations_;
        int selected_{-1};
        StageTimes times_;
        std::size_t solves_{0};
        bool interrupted_{false};
    };

    /** @brief "not_reached", "no_gain", "pruned", "solved", "failed", "interrupted" or "no_motion". */
    const char *toString(ExplorationEvaluator::State state);
}  // namespace errt
