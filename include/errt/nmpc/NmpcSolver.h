#pragma once

#include <errt/nmpc/DynamicsModel.h>
#include <errt/nmpc/NmpcOptions.h>
#include <errt/nmpc/NmpcSummary.h>

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <vector>

namespace errt
{
    /** @cond IGNORE */
    OMPL_CLASS_FORWARD(NmpcSolver);
    /** @endcond */

    /**
     * @brief Solves the paper's NMPC problem (eq. 9) along a path and reports the actuation cost J_a (eq. 10).
     *
     * For a path (positions at the sampling-time spacing) and a measured state x_hat, it minimises
     * @code
     *   J_nmpc = sum_{j=0}^{n_p-1} |r_j - x_j|^2_{Q_x} + |u_ref - u_j|^2_{Q_u} + |u_j - u_{j-1}|^2_{Q_du}
     *   s.t.  x_{j+1} = zeta(x_j, u_j, Ts),  u_min <= u_j <= u_max,  x_0 = x_hat,  u_{-1} = u_prev
     * @endcode
     * where r_j = DynamicsModel::referenceState(path point j) for the first n_p points of the path (the last
     * point repeated when the path is shorter). x_j is the predicted state at time j Ts, and u_j acts over
     * [j Ts, (j+1) Ts]. The problem is solved with Ipopt in multiple-shooting form (inputs and states are
     * variables, the dynamics are sparse equality constraints) with exact first and second derivatives; Ipopt's
     * Newton systems are factorised by errt's frontal LDL^T (or MUMPS, NmpcOptions::linearSolver).
     *
     * One solver owns one Ipopt application, initialised once and reused for every solve; solves with the same
     * horizon reuse Ipopt's internal structures. A solve can start from a supplied guess of the inputs (warm
     * start). Numerical trouble never throws: it is reported by NmpcSummary::status, and the summary's costs
     * stay defined. Invalid input (empty or non-finite path or state, wrong dimensions) throws errt::Exception.
     *
     * Thread safety: a solver must not be used from two threads at once, and stays on the thread that made it
     * (isOnItsThread(); Ipopt 3.11 tags its objects from a thread-local counter): setOptions(), solve() and solveAll()
     * on another thread throw errt::Exception. Separate solvers may be used from separate threads. With the
     * default frontal linear solver (NmpcOptions::LinearSolver::Frontal) their solves run in parallel; with MUMPS
     * they run one at a time, since Debian's MUMPS 5.5 keeps global state and aborts the process when two
     * factorizations run concurrently (every MUMPS solve holds one process-wide lock; docs/nmpc.md). solveAll()
     * spreads cold solves over persistent helper threads.
     */
    class NmpcSolver
    {
    public:
        /** @brief A solver for @p model with @p options; throws errt::Exception if the options are invalid. */
        explicit NmpcSolver(std::shared_ptr<const DynamicsModel> model, const NmpcOptions &options = NmpcOptions());
        /** @brief Releases the Ipopt application (under the process-wide MUMPS lock, see docs/nmpc.md). */
        ~NmpcSolver();

        /** @brief Not copyable: a solver owns its Ipopt application. */
        NmpcSolver(const NmpcSolver &) = delete;
        /** @brief Not copyable: a solver owns its Ipopt application. */
        NmpcSolver &operator=(const NmpcSolver &) = delete;

        /** @brief The model. */
        const std::shared_ptr<const DynamicsModel> &getModel() const;

        /** @brief The options. */
        const NmpcOptions &getOptions() const;

        /** @brief Replace the options (e.g. a new horizon); throws errt::Exception if they are invalid. */
        void setOptions(const NmpcOptions &options);

        /**
         * @brief Solve along @p path from the measured state @p x0; the start is the previous solution if
         *        NmpcOptions::initialGuess says so, else u_j = u_ref.
         */
        NmpcSummary solve(const std::vector<Eigen::Vector3d> &path, const Eigen::VectorXd &x0);

        /**
         * @brief Solve along @p path from @p x0, starting from the inputs @p initialInputs (warm start). A guess
         *        shorter than n_p is extended with its last input, a longer one is cut; it is projected onto the
         *        input bounds. The states are simulated from @p x0 with the guess.
         */
        NmpcSummary solve(const std::vector<Eigen::Vector3d> &path, const Eigen::VectorXd &x0,
                          const std::vector<Eigen::VectorXd> &initialInputs);

        /**
         * @brief Solve every path of @p paths from @p x0 from the default start (as solve(path, x0) with
         *        NmpcOptions::InitialGuess::Reference), one summary per path in order.
         *
         * With NmpcOptions::threads > 1 and the frontal linear solver, the solves are shared between this thread
         * and persistent helper threads, each owning a helper solver with the same options (created on the first
         * call, kept until this solver is destroyed; an Ipopt application is always used from the thread that
         * created it). A solve from the default start depends only on the path, x0 and the options, so the
         * summaries equal those of solving the paths one by one with solve() (bit for bit; tested), whichever
         * thread solved them. Throws errt::Exception, before any solve, if a path or x0 is invalid.
         */
        std::vector<NmpcSummary> solveAll(const std::vector<const std::vector<Eigen::Vector3d> *> &paths,
                                          const Eigen::VectorXd &x0);

        /**
         * @brief Solves solveAll() runs at once: NmpcOptions::threads (1 with MUMPS). It runs them on at most the
         *        hardware's threads, but this figure does not depend on the machine, so the evaluator's rounds (and
         *        the candidates it solves) are the same on any machine.
         */
        unsigned int getParallelism() const;

        /** @brief Forget the previous solution (used by NmpcOptions::InitialGuess::Previous). */
        void clearWarmStart();

        /**
         * @brief Whether the calling thread is the one that made this solver, the only one on which setOptions(),
         *        solve() and solveAll() may run (they throw errt::Exception on another): Ipopt 3.11 tags its objects
         *        from a thread-local counter, so its application on another thread could take a changed object for an
         *        unchanged one. Threads are told apart by a number never given twice in the process (a
         *        std::thread::id may be reused by a later thread).
         */
        bool isOnItsThread() const;

    private:
        void checkThread(const char *what) const;

        class Impl;
        std::unique_ptr<Impl> impl_;
        std::uint64_t thread_;
    };
}  // namespace errt
