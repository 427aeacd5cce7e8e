#pragma once

#include "NmpcProblem.h"

#include <vector>

namespace errt::detail
{
    /**
     * @brief Single-shooting (condensed) form: only the inputs are variables; the states are simulated.
     *
     * z = [u_0, ..., u_{N-1}], no constraints besides the bounds. The gradient comes from the adjoint
     * (backward) recursion, the exact Hessian from a backward Riccati-like recursion on the second derivative of
     * the cost-to-go, P_k = W_k + A_k^T P_{k+1} A_k, with W_k = 2 Q_x + sum_i lambda_{k+1,i} d^2 zeta_i/dx^2:
     * O(N^2 n_x^2 n_u) per evaluation. The Hessian is dense (lower triangle of N n_u squared).
     */
    class SingleShootingProblem : public NmpcProblem
    {
    public:
        /** @brief Build the structure for @p model and @p options (both already validated). */
        SingleShootingProblem(const DynamicsModel &model, const NmpcOptions &options);

        int getNumVariables() const override { return numVariables_; }
        int getNumConstraints() const override { return 0; }
        int getJacobianNonZeros() const override { return 0; }
        int getHessianNonZeros() const override { return numVariables_ * (numVariables_ + 1) / 2; }
        void variableBounds(double *lower, double *upper) const override;
        bool objective(const double *z, double &f) const override;
        bool gradient(const double *z, double *g) const override;
        bool constraints(const double *z, double *c) const override;
        void jacobianStructure(int *rows, int *cols) const override;
        bool jacobianValues(const double *z, double *values) const override;
        void hessianStructure(int *rows, int *cols) const override;
        bool hessianValues(const double *z, double objFactor, const double *lambda, double *values) const override;
        void initialPoint(const std::vector<Eigen::VectorXd> &inputs, bool statesFromReferences,
                          double *z) const override;
        std::vector<Eigen::VectorXd> extractInputs(const double *z) const override;

    protected:
        /** @brief Drops the cached rollout (it depends on x_0 and the references). */
        void referencesChanged() override;

    private:
        /** @brief Simulate the states for z (cached while z does not change). */
        void rollout(const double *z) const;
        /** @brief Jacobians along the rollout and the adjoints (cached while z does not change). */
        void linearize(const double *z) const;

        int numVariables_;
        DynamicsModel::SparsityPattern hessPattern_;

        mutable std::vector<double> rolloutAt_, linearizedAt_;
        mutable std::vector<Eigen::VectorXd> x_;       // x_0 .. x_{N-1}
        mutable std::vector<Eigen::MatrixXd> jac_;     // [A_k, B_k], k = 0..N-2
        mutable std::vector<Eigen::VectorXd> lambda_;  // lambda_1 .. lambda_{N-1} (index k = lambda_k)
        mutable Eigen::MatrixXd hess_, p_, pNext_, pa_, v_, y_, yNext_;
        mutable Eigen::VectorXd tmp_;
    };
}  // namespace errt::detail
