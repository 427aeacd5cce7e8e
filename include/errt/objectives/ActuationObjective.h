#pragma once

#include <errt/map/StatePosition.h>
#include <errt/nmpc/NmpcSolver.h>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace errt
{
    /** @cond IGNORE */
    OMPL_CLASS_FORWARD(ActuationObjective);
    /** @endcond */

    /**
     * @brief The paper's actuation cost J_a (eq. 10) of a path, as an OMPL optimization objective.
     *
     * J_a is a path-level quantity: it comes from one NMPC solve along the first n_p points of the whole path
     * (an optimisation over the whole horizon), so it is not a sum of per-motion costs and
     * ompl::geometric::PathGeometric::cost() cannot express it. This objective therefore gives
     * - the path-level value through pathActuation() and solvePath();
     * - per-state and per-motion costs that are the identity (zero), so that adding it to a tree-growing
     *   objective (e.g. in an ompl::base::MultiOptimizationObjective) never makes a cost negative or changes the
     *   tree: RRT* rewiring needs non-negative, additive costs.
     *
     * Positions are read from RealVectorStateSpace(3) or SE3StateSpace states. The path's states are used as
     * the NMPC references as they are (interpolate the path at the sampling-time spacing first, 0.75 m in the
     * paper), or resampled at setReferenceSpacing() when that is positive.
     *
     * The solver is shared, stateful and not thread-safe: use one objective (or solver) per thread.
     */
    class ActuationObjective : public ompl::base::OptimizationObjective
    {
    public:
        /**
         * @brief An objective using @p solver, for vehicles starting in @p startState (size of the solver's model
         *        state, e.g. the UAV's [p, v, phi, theta]).
         * @throws errt::Exception for a null @p si or @p solver, or a start state of the wrong size or not finite.
         */
        ActuationObjective(const ompl::base::SpaceInformationPtr &si, NmpcSolverPtr solver,
                           const Eigen::VectorXd &startState);

        /** @brief An objective with its own solver for the UAV model and @p options.
         *  @throws errt::Exception as the constructor above, and for invalid @p options. */
        ActuationObjective(const ompl::base::SpaceInformationPtr &si, const Eigen::VectorXd &startState,
                           const NmpcOptions &options = NmpcOptions());

        /** @brief Zero: J_a is not a per-state quantity. */
        ompl::base::Cost stateCost(const ompl::base::State *s) const override;

        /** @brief Zero: J_a is not a per-motion quantity (see the class documentation). */
        ompl::base::Cost motionCost(const ompl::base::State *s1, const ompl::base::State *s2) const override;

        /** @brief Solve the NMPC along @p path from the start state; the summary carries J_a and the status.
         *  @throws errt::Exception for an empty path. */
        NmpcSummary solvePath(const ompl::geometric::PathGeometric &path) const;

        /** @brief As solvePath(path), warm-started from @p initialInputs. @throws errt::Exception as solvePath(path).
         */
        NmpcSummary solvePath(const ompl::geometric::PathGeometric &path,
                              const std::vector<Eigen::VectorXd> &initialInputs) const;

        /**
         * @brief J_a of @p path (>= 0). On a failed solve it is the J_a of the solver's best defined inputs
         *        (see NmpcSummary); call solvePath() to see the status.
         */
        ompl::base::Cost pathActuation(const ompl::geometric::PathGeometric &path) const;

        /** @brief The NMPC references for @p path: its positions, resampled if getReferenceSpacing() > 0 (then at
         *  most the solver's n_p points, all the solver uses). */
        std::vector<Eigen::Vector3d> referencePositions(const ompl::geometric::PathGeometric &path) const;

        /** @brief Set the measured state the vehicle starts in. @throws errt::Exception for a wrong size or a
         *  non-finite entry. */
        void setStartState(const Eigen::VectorXd &startState);
        /** @brief The measured state the vehicle starts in. */
        const Eigen::VectorXd &getStartState() const { return startState_; }

        /** @brief Resample paths at this arc-length spacing [m] before solving; 0 (default) uses the states.
         *  @throws errt::Exception unless finite and >= 0. */
        void setReferenceSpacing(double spacing);
        /** @brief The resampling spacing [m]; 0 means none. */
        double getReferenceSpacing() const { return referenceSpacing_; }

        /** @brief The shared solver. */
        const NmpcSolverPtr &getSolver() const { return solver_; }

    private:
        NmpcSolverPtr solver_;
        StatePosition position_;
        Eigen::VectorXd startState_;
        double referenceSpacing_{0.0};
    };
}  // namespace errt
