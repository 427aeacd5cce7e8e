#pragma once

#include <errt/exploration/InformationGain.h>
#include <errt/nmpc/NmpcSolver.h>
#include <errt/objectives/ActuationObjective.h>
#include <errt/objectives/InformationGainObjective.h>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>

#include <Eigen/Core>

#include <cstddef>
#include <limits>
#include <memory>

namespace errt
{
    /** @cond IGNORE */
    OMPL_CLASS_FORWARD(ExplorationObjective);
    /** @endcond */

    /**
     * @brief ERRT's combined objective (paper, Section III "Cost Calculation") as an
     * ompl::base::MultiOptimizationObjective of three weighted components, in this order:
     *  0. path length (ompl::base::PathLengthOptimizationObjective), weight K_d;
     *  1. information gain (errt::InformationGainObjective on the path's states as they are), weight K_nu;
     *  2. actuation (errt::ActuationObjective, one NMPC solve along the path's states), weight K_a.
     *
     * Tree level: MultiOptimizationObjective's weighted sums of the components' state and motion costs. The gain
     * and actuation components give 0 there (they are path-level quantities), so the tree runs on K_d times the
     * path length: non-negative and additive, as RRT* needs (with K_d = 0 every tree cost is 0 and RRT* no longer
     * shortens its tree paths). The cost threshold is -infinity: no tree cost satisfies the objective, so the tree
     * always grows its full iteration budget.
     *
     * Path level: evaluatePath() gives the paper's terms and the total, computed exactly as
     * errt::ExplorationEvaluator computes them for an interpolated candidate path:
     * @code
     *   J_d = K_d * length,   J_e = -K_nu * nu,   J_a = NMPC actuation (eq. 10),   total = (J_d + J_e) + K_a * J_a
     * @endcode
     * (nu = InformationGain of the path's state positions; J_a from a solve that starts from the solver's default
     * guess, its warm start cleared first). ERRT with this objective in its problem definition and no candidate
     * evaluator uses these totals to select (see ERRT), and the reported solution carries the total
     * (PlannerSolution::setOptimized). The weights are the components' weights (getObjectiveWeight()), fixed at
     * construction.
     *
     * Not thread-safe: one NMPC solver.
     */
    class ExplorationObjective : public ompl::base::MultiOptimizationObjective
    {
    public:
        /**
         * @brief The largest weight K_d, K_nu or K_a (also of ExplorationEvaluator and ExplorationParameters): it keeps
         * every term and total finite (a weight near the largest double made K_d * length - K_nu * nu inf - inf).
         */
        static constexpr double kMaxWeight = 1e6;

        /** @brief Whether @p w is a valid weight: finite and within [0, kMaxWeight] (false for NaN). */
        static bool isValidWeight(double w) { return w >= 0.0 && w <= kMaxWeight; }

        /** @brief The path-level terms of one path. */
        struct Terms
        {
            double length{std::numeric_limits<double>::quiet_NaN()};           ///< path length [m]
            double distanceCost{std::numeric_limits<double>::quiet_NaN()};     ///< J_d = K_d * length
            std::size_t gain{0};                                               ///< nu
            double explorationCost{std::numeric_limits<double>::quiet_NaN()};  ///< J_e = -K_nu * nu
            double actuation{std::numeric_limits<double>::quiet_NaN()};        ///< J_a (NaN unless solved, converged)
            NmpcSummary::Status nmpcStatus{NmpcSummary::Status::NotSolved};    ///< status of the NMPC solve
            double total{std::numeric_limits<double>::quiet_NaN()};            ///< (J_d + J_e) + K_a * J_a, or NaN

            /** @brief J_d + J_e: a lower bound on total (J_a >= 0, K_a >= 0). */
            double lowerBound() const { return distanceCost + explorationCost; }
        };

        /**
         * @brief The objective on @p si (RealVectorStateSpace(3) or SE3StateSpace) with @p gain (its map snapshot
         * and sensor), @p solver and the vehicle's measured state @p state (the solver model's state), weights
         * K_d = @p kD, K_nu = @p kNu, K_a = @p kA.
         * @throws errt::Exception for null pointers, a bad state, or a weight outside [0, kMaxWeight].
         */
        ExplorationObjective(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const InformationGain> gain,
                             NmpcSolverPtr solver, const Eigen::VectorXd &state, double kD = 1.0, double kNu = 1.0,
                             double kA = 1.0);

        /**
         * @brief Not available: the weights are fixed at construction (validated there, and the gain component holds
         * its own K_nu). Build another objective for other weights. (Through a MultiOptimizationObjective pointer
         * the base's setter is still reachable: the weight getters and boundTerms() then use the new weight, while
         * gainObjective() keeps the K_nu of construction.)
         */
        void setObjectiveWeight(unsigned int index, double weight) = delete;

        /** @brief K_d (weight of component 0). */
        double getDistanceWeight() const { return getObjectiveWeight(0); }
        /** @brief K_nu (weight of component 1). */
        double getGainWeight() const { return getObjectiveWeight(1); }
        /** @brief K_a (weight of component 2). */
        double getActuationWeight() const { return getObjectiveWeight(2); }

        /** @brief The information-gain component. */
        const InformationGainObjective &gainObjective() const { return *gain_; }
        /** @brief The actuation component. */
        const ActuationObjective &actuationObjective() const { return *actuation_; }

        /** @brief nu of @p path (its states' positions). */
        std::size_t pathGain(const ompl::geometric::PathGeometric &path) const;

        /** @brief J_d, nu and J_e of @p path; no NMPC solve (actuation and total stay NaN). */
        Terms boundTerms(const ompl::geometric::PathGeometric &path) const;

        /** @brief Complete @p terms (from boundTerms() of @p path) with J_a and the total: one NMPC solve. A solve that
         * does not converge (status not a success) leaves both NaN, with its status in Terms::nmpcStatus. */
        void solveActuation(const ompl::geometric::PathGeometric &path, Terms &terms) const;

        /** @brief Every term of @p path (one NMPC solve). @throws errt::Exception for an empty path. */
        Terms evaluatePath(const ompl::geometric::PathGeometric &path) const;

        /** @brief The path-level total of @p path (evaluatePath().total). */
        ompl::base::Cost pathTotal(const ompl::geometric::PathGeometric &path) const;

    private:
        std::shared_ptr<InformationGainObjective> gain_;
        std::shared_ptr<ActuationObjective> actuation_;
    };
}  // namespace errt
