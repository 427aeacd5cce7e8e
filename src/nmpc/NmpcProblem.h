#pragma once

#include <errt/nmpc/DynamicsModel.h>
#include <errt/nmpc/NmpcOptions.h>

#include <Eigen/Core>

#include <vector>

namespace errt::detail
{
    /**
     * @brief The paper's NMPC problem (eq. 8-9) as a nonlinear program, independent of any solver library.
     *
     * The cost is sum_{j=0}^{N-1} |r_j - x_j|^2_{Q_x} + |u_ref - u_j|^2_{Q_u} + |u_j - u_{j-1}|^2_{Q_du}
     * (N = n_p, u_{-1} = u_prev, x_0 the measured state), subject to x_{j+1} = zeta(x_j, u_j) and the input
     * bounds. x_N is not weighed by eq. 8, so it is not part of the program. Subclasses choose the variables
     * (a formulation) and provide the function values, exact first derivatives and the exact Hessian of the
     * Lagrangian (lower triangle, triplet form); this base holds the data and the formulation-free helpers.
     */
    class NmpcProblem
    {
    public:
        /** @brief The problem for @p model and @p options (both already validated). */
        NmpcProblem(const DynamicsModel &model, const NmpcOptions &options);
        virtual ~NmpcProblem() = default;

        /** @brief Set the references (first n_p path points, last one repeated) and the measured state. */
        void setReferences(const std::vector<Eigen::Vector3d> &path, const Eigen::VectorXd &x0);

        /** @brief Horizon N. */
        unsigned int getHorizon() const { return horizon_; }

        /** @brief Number of variables. */
        virtual int getNumVariables() const = 0;
        /** @brief Number of equality constraints. */
        virtual int getNumConstraints() const = 0;
        /** @brief Non-zeros of the constraint Jacobian. */
        virtual int getJacobianNonZeros() const = 0;
        /** @brief Non-zeros of the lower triangle of the Hessian of the Lagrangian. */
        virtual int getHessianNonZeros() const = 0;
        /** @brief Variable bounds (inputs bounded, states free). */
        virtual void variableBounds(double *lower, double *upper) const = 0;
        /** @brief f(z); false if not finite. */
        virtual bool objective(const double *z, double &f) const = 0;
        /** @brief grad f(z); false if not finite. */
        virtual bool gradient(const double *z, double *g) const = 0;
        /** @brief c(z); false if not finite. */
        virtual bool constraints(const double *z, double *c) const = 0;
        /** @brief Triplet structure of the constraint Jacobian. */
        virtual void jacobianStructure(int *rows, int *cols) const = 0;
        /** @brief Values of the constraint Jacobian; false if not finite. */
        virtual bool jacobianValues(const double *z, double *values) const = 0;
        /** @brief Triplet structure of the Hessian of the Lagrangian (lower triangle). */
        virtual void hessianStructure(int *rows, int *cols) const = 0;
        /** @brief Values of objFactor * hess f + sum lambda_i hess c_i; false if not finite. */
        virtual bool hessianValues(const double *z, double objFactor, const double *lambda, double *values) const = 0;
        /**
         * @brief z from @p inputs (N of them). States, if they are variables, are the reference states
         *        (@p statesFromReferences) or simulated from x_0 with the inputs.
         */
        virtual void initialPoint(const std::vector<Eigen::VectorXd> &inputs, bool statesFromReferences,
                                  double *z) const = 0;
        /** @brief The inputs stored in z. */
        virtual std::vector<Eigen::VectorXd> extractInputs(const double *z) const = 0;

        /** @brief max |c(z)| (0 without constraints; infinity if not finite). */
        double constraintViolation(const double *z) const;
        /** @brief Project @p inputs onto the bounds; replaces non-finite entries by u_ref. */
        void projectInputs(std::vector<Eigen::VectorXd> &inputs) const;
        /** @brief x_0 .. x_N simulated from x_0 with @p inputs. */
        std::vector<Eigen::VectorXd> simulate(const std::vector<Eigen::VectorXd> &inputs) const;
        /** @brief J_nmpc (eq. 8) of @p states (x_0..x_{N-1} used) and @p inputs. */
        double cost(const std::vector<Eigen::VectorXd> &states, const std::vector<Eigen::VectorXd> &inputs) const;
        /** @brief J_a (eq. 10) of @p inputs. */
        double actuationCost(const std::vector<Eigen::VectorXd> &inputs) const;

    protected:
        /** @brief Called after setReferences(): drop anything cached for the previous references. */
        virtual void referencesChanged() {}

        /** @brief Input cost terms of u_j given u_{j-1} = @p uLast. */
        double inputStageCost(const double *u, const double *uLast) const;
        /**
         * @brief Write the gradient of the input terms with respect to u_j to @p g, given u_{j-1} (@p uLast, null
         *        for u_prev), u_j and u_{j+1} (@p uNext, null for the last input).
         */
        void inputGradient(const double *uLast, const double *u, const double *uNext, double *g) const;

        const DynamicsModel &model_;
        int nx_;
        int nu_;
        unsigned int horizon_;
        double ts_;
        Eigen::VectorXd qx_, qu_, qdu_, uRef_, uPrev_, uMin_, uMax_;
        bool exactHessian_;
        Eigen::VectorXd x0_;
        std::vector<Eigen::VectorXd> xRef_;  // N reference states
    };
}  // namespace errt::detail
