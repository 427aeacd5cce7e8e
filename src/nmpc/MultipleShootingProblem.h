#pragma once

#include "NmpcProblem.h"

#include <utility>
#include <vector>

namespace errt::detail
{
    /**
     * @brief Multiple-shooting (simultaneous) form: inputs and states are variables, the dynamics are equality
     *        constraints.
     *
     * z = [u_0, x_1, u_1, x_2, ..., x_{N-1}, u_{N-1}], c_j = x_{j+1} - zeta(x_j, u_j) = 0 for j = 0..N-2.
     * The constraint Jacobian is block banded and the Hessian of the Lagrangian block diagonal plus the
     * input-rate coupling, both with the model's sparsity.
     */
    class MultipleShootingProblem : public NmpcProblem
    {
    public:
        /** @brief Build the structure for @p model and @p options (both already validated). */
        MultipleShootingProblem(const DynamicsModel &model, const NmpcOptions &options);

        /** @brief Offset of u_j in z. */
        int inputOffset(unsigned int j) const { return static_cast<int>(j) * (nu_ + nx_); }
        /** @brief Offset of x_j (j >= 1) in z. */
        int stateOffset(unsigned int j) const { return static_cast<int>(j - 1) * (nu_ + nx_) + nu_; }

        int getNumVariables() const override { return numVariables_; }
        int getNumConstraints() const override { return numConstraints_; }
        int getJacobianNonZeros() const override { return static_cast<int>(jacRows_.size()); }
        int getHessianNonZeros() const override { return static_cast<int>(hessRows_.size()); }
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

    private:
        using Slots = std::vector<int>;

        const double *stateAt(const double *z, unsigned int j) const
        {
            return j == 0 ? x0_.data() : z + stateOffset(j);
        }

        int numVariables_{0};
        int numConstraints_{0};
        DynamicsModel::SparsityPattern jacPattern_;   // model's (row, col) in [x, u]
        DynamicsModel::SparsityPattern hessPattern_;  // model's (row >= col) in [x, u]
        std::vector<int> jacRows_, jacCols_;
        std::vector<Slots> jacSlots_;  // per stage: slot of each model pattern entry, -1 if on x_0
        std::vector<int> identitySlots_;
        std::vector<int> hessRows_, hessCols_;
        std::vector<std::pair<int, double>> objHess_;  // (slot, value) of the constant objective Hessian
        std::vector<Slots> hessSlots_;                 // per stage: slot of each model pattern entry, -1 if on x_0

        mutable Eigen::MatrixXd jac_, hess_;
        mutable Eigen::VectorXd xNext_, weights_;
    };
}  // namespace errt::detail
