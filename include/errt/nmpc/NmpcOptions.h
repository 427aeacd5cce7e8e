#pragma once

#include <Eigen/Core>

#include <map>
#include <string>

namespace errt
{
    class DynamicsModel;

    /**
     * @brief Settings of the NMPC actuation problem (paper eq. 8-9) and of its Ipopt solve.
     *
     * The defaults: n_p = 50, Ts = 0.5 s and u_ref = [9.81, 0, 0] from the paper; the weights
     * Q_x = diag(30, 30, 30, 2, 2, 2, 4, 4), Q_u = Q_du = diag(2, 2, 2) and the bounds T in [5, 13.5],
     * phi_ref and theta_ref in [-0.7, 0.7] from the authors' planning NMPC (the paper gives no values). Weights are
     * diagonal matrices given by their diagonals. Dimensions must match the DynamicsModel the solver uses (checked by
     * isValid(model, error)).
     */
    struct NmpcOptions
    {
        /** @brief How the Hessian of the Lagrangian is obtained. */
        enum class Hessian
        {
            /** @brief Exact second derivatives (requires DynamicsModel::hasSecondDerivatives()). */
            Exact,
            /** @brief Gauss-Newton: the cost's curvature only, without the dynamics' second derivatives (PSD). */
            GaussNewton,
            /** @brief Ipopt's limited-memory BFGS approximation. */
            LimitedMemory
        };

        /** @brief How the problem is posed to Ipopt. */
        enum class Formulation
        {
            /** @brief Only the inputs are variables (n_p n_u of them); states are simulated; dense Hessian. */
            SingleShooting,
            /** @brief Inputs and states are variables, dynamics are sparse equality constraints. */
            MultipleShooting
        };

        /** @brief Where a solve without a supplied initial guess starts. */
        enum class InitialGuess
        {
            /** @brief Inputs u_ref, states on the path references (deterministic). */
            Reference,
            /** @brief The inputs of the previous solve (same horizon), else as Reference. */
            Previous
        };

        /** @brief Sparse symmetric indefinite solver for Ipopt's KKT systems (see docs/nmpc.md, "Linear solver"). */
        enum class LinearSolver
        {
            /**
             * @brief errt's frontal LDL^T with threshold pivoting (exact, reentrant), given to Ipopt through its MA27
             *        interface; solves of separate solvers may run in parallel threads. Process-wide: once a solver
             *        with it has solved, `linear_solver ma27` in any IpoptApplication of the process means this
             *        solver (Ipopt's linear-solver loader holds one MA27; docs/nmpc.md). Mumps leaves Ipopt as is.
             */
            Frontal,
            /** @brief Ipopt's MUMPS (Debian's sequential MUMPS 5.5): solves of all solvers run one at a time. */
            Mumps
        };

        /** @brief Default options for the UAV model (see the class description for their sources). */
        NmpcOptions();

        /** @brief Prediction horizon n_p (1..kMaxHorizon): number of inputs and of path references. */
        unsigned int horizon{50};
        /** @brief Sampling time Ts [s] (> 0): time between consecutive path references. */
        double sampleTime{0.5};
        /** @brief Diagonal of the state weight Q_x (n_x entries, each >= 0). */
        Eigen::VectorXd stateWeights;
        /** @brief Diagonal of the input weight Q_u (n_u entries, each >= 0). */
        Eigen::VectorXd inputWeights;
        /** @brief Diagonal of the input-rate weight Q_du (n_u entries, each >= 0; Q_u + Q_du > 0). */
        Eigen::VectorXd inputRateWeights;
        /** @brief Reference input u_ref (n_u entries, within the bounds). The default is the UAV's hover at the
         * default gravity, (9.81, 0, 0): with another UavModel gravity, set it to UavModel::hoverInput(). */
        Eigen::VectorXd inputReference;
        /** @brief The input applied before the horizon, u_{-1}; empty means u_ref. */
        Eigen::VectorXd previousInput;
        /** @brief Lower input bounds u_min (n_u entries). */
        Eigen::VectorXd inputLowerBounds;
        /** @brief Upper input bounds u_max (n_u entries, > u_min). */
        Eigen::VectorXd inputUpperBounds;

        /** @brief Ipopt `tol`: convergence tolerance (> 0). */
        double tolerance{1e-6};
        /** @brief Ipopt `acceptable_tol` (>= tolerance): a solve stuck near this level is "acceptable". */
        double acceptableTolerance{1e-4};
        /** @brief Ipopt `constr_viol_tol`: tolerance on the dynamics constraints (> 0). */
        double constraintTolerance{1e-6};
        /** @brief Ipopt `max_iter` (1..kMaxIterations). */
        unsigned int maxIterations{100};
        /** @brief Problem formulation (see docs/nmpc.md for the measurements behind the default). */
        Formulation formulation{Formulation::MultipleShooting};
        /** @brief Hessian strategy (exact by default: see docs/nmpc.md for the measurements). */
        Hessian hessian{Hessian::Exact};
        /** @brief Start of a solve without a supplied guess. */
        InitialGuess initialGuess{InitialGuess::Reference};
        /** @brief Ipopt `mu_init` of a solve from the default start (> 0; docs/nmpc.md gives the measurement). */
        double initialBarrier{1e-7};
        /** @brief Ipopt `mu_init` of a warm-started solve (> 0). */
        double warmStartBarrier{1e-6};
        /**
         * @brief On a warm start, also start from the previous solve's multipliers (Ipopt
         *        `warm_start_init_point`); they are kept only between solves of the same horizon.
         */
        bool warmStartMultipliers{true};
        /** @brief Linear solver of Ipopt's Newton steps (Frontal by default: measured 4x faster, docs/nmpc.md). */
        LinearSolver linearSolver{LinearSolver::Frontal};
        /**
         * @brief Threads of NmpcSolver::solveAll() (1..kMaxThreads): the solver's own plus threads - 1 helper
         *        solvers, each on its own persistent thread (at most the machine's hardware threads run). It is also
         *        the width of the exploration evaluator's rounds of solves, so it changes how many candidates are
         *        solved, never which one is selected. Only used with LinearSolver::Frontal (MUMPS solves run one at
         *        a time).
         */
        unsigned int threads{2};
        /** @brief Upper bound of threads. */
        static constexpr unsigned int kMaxThreads = 64;
        /** @brief Upper bound of horizon, as the planner's `n_p` (4294967295 made the solver allocate until it failed).
         */
        static constexpr unsigned int kMaxHorizon = 1000;
        /** @brief Upper bound of maxIterations: Ipopt's `max_iter` is an int (larger values wrapped to negative). */
        static constexpr unsigned int kMaxIterations = 1000000;
        /** @brief Ipopt `mu_strategy`: true = adaptive, false = monotone. */
        bool adaptiveBarrier{false};
        /** @brief Ipopt `print_level` (0..12); 0 keeps Ipopt silent. */
        int printLevel{0};
        /**
         * @brief Further Ipopt options by name, values as text, applied after the ones above (advanced). An unknown
         *        name or a malformed value makes NmpcSolver's constructor and setOptions() throw IpoptOptionError
         *        naming the option, and setOptions() then keeps the previous options; `mu_init` and
         *        `warm_start_init_point` are set at every solve (initialBarrier, warmStartBarrier,
         *        warmStartMultipliers) and refused here, as is `linear_solver` (linearSolver: it decides the MUMPS
         *        lock and the parallel solves). An option left out of a later setOptions() returns to Ipopt's default.
         */
        std::map<std::string, std::string> ipoptOptions;

        /** @brief u_{-1}: previousInput, or inputReference when previousInput is empty. */
        Eigen::VectorXd getPreviousInput() const;

        /**
         * @brief Check every option on its own and against each other (dimensions of the weights, bounds,
         *        references; finiteness; definiteness of the weights). On failure, return false and write a
         *        message naming the option and the bound it broke to @p error (if not null).
         */
        bool isValid(std::string *error) const;

        /** @brief isValid(error), plus the dimensions and the sampling time against @p model. */
        bool isValid(const DynamicsModel &model, std::string *error) const;
    };
}  // namespace errt
