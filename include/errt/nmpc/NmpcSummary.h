#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace errt
{
    /**
     * @brief The result of one NMPC solve: status, effort, costs and the predicted trajectory.
     *
     * Whatever the status, the inputs are finite and within the bounds and actuationCost is finite and >= 0: on a
     * failed solve the inputs come from the solver's last iterate projected onto the bounds (or, if that is not
     * finite, from the initial guess), and states, cost and actuationCost are computed from them. The states are
     * finite unless the model's step() is not (then cost is the largest double), see docs/nmpc.md. Check
     * succeeded() before trusting them as optimal.
     */
    struct NmpcSummary
    {
        /** @brief How the solve ended. */
        enum class Status
        {
            /** @brief Converged to the requested tolerance. */
            Success,
            /** @brief Converged to the acceptable tolerance only (usable). */
            AcceptableLevel,
            /** @brief Stopped at the iteration limit. */
            IterationLimit,
            /** @brief Stopped at the CPU time limit. */
            TimeLimit,
            /** @brief The restoration phase failed (the solver could not regain feasibility). */
            RestorationFailed,
            /** @brief The solver reported the problem locally infeasible or the iterates diverging. */
            Infeasible,
            /** @brief NaN/Inf in a function or derivative, a failed step computation or a too small step. */
            NumericalError,
            /** @brief The solver rejected the problem or an option (invalid problem definition). */
            InvalidInput,
            /** @brief Any other solver failure (exception, memory). */
            InternalError,
            /** @brief No solve has run. */
            NotSolved
        };

        /** @brief How the solve ended. */
        Status status{Status::NotSolved};
        /** @brief The solver's own wording of its status (e.g. "Solve_Succeeded"). */
        std::string message;
        /** @brief Interior-point iterations. */
        unsigned int iterations{0};
        /** @brief Wall-clock time of the solve [s] (set-up, Ipopt, evaluation of the result). */
        double solveTime{0.0};
        /** @brief J_nmpc (paper eq. 8) of the returned inputs and states. */
        double cost{0.0};
        /** @brief J_a (paper eq. 10): input and input-rate terms of the returned inputs. */
        double actuationCost{0.0};
        /** @brief Largest violation of the dynamics x_{j+1} = zeta(x_j, u_j) in the solver's final iterate. */
        double constraintViolation{0.0};
        /** @brief True if a supplied or previous initial guess was used. */
        bool warmStarted{false};
        /** @brief Optimal inputs u_0 .. u_{n_p-1}. */
        std::vector<Eigen::VectorXd> inputs;
        /** @brief Predicted states x_0 = measured state .. x_{n_p}, simulated from the inputs. */
        std::vector<Eigen::VectorXd> states;

        /** @brief True for Success and AcceptableLevel. */
        bool succeeded() const;

        /** @brief True when @p status is Success or AcceptableLevel (a converged solve). */
        static bool isSuccess(Status status);

        /** @brief One line: status, iterations, time, J_nmpc and J_a. */
        std::string briefReport() const;

        /** @brief The name of @p status ("success", "acceptable", "iteration_limit", ...). */
        static std::string statusName(Status status);
    };
}  // namespace errt
