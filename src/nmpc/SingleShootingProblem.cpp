#include "SingleShootingProblem.h"

#include <algorithm>
#include <cmath>

namespace
{
    bool finite(const double *v, int n)
    {
        for (int i = 0; i < n; ++i)
            if (!std::isfinite(v[i]))
                return false;
        return true;
    }

    /** Slot of (row, col), row >= col, in a row-major lower triangle. */
    inline int lowerSlot(int row, int col)
    {
        return row * (row + 1) / 2 + col;
    }
}  // namespace

errt::detail::SingleShootingProblem::SingleShootingProblem(const DynamicsModel &model, const NmpcOptions &options)
    : NmpcProblem(model, options),
      numVariables_(static_cast<int>(options.horizon) * nu_),
      x_(options.horizon, Eigen::VectorXd::Zero(nx_)),
      jac_(options.horizon, Eigen::MatrixXd::Zero(nx_, nx_ + nu_)),
      lambda_(options.horizon, Eigen::VectorXd::Zero(nx_)),
      hess_(Eigen::MatrixXd::Zero(nx_ + nu_, nx_ + nu_)),
      p_(nx_, nx_),
      pNext_(nx_, nx_),
      pa_(nx_, nx_),
      v_(nx_, nu_),
      y_(nx_, nu_),
      yNext_(nx_, nu_),
      tmp_(nx_)
{
    if (exactHessian_)
        hessPattern_ = model_.getStepHessianPattern();
}

void errt::detail::SingleShootingProblem::referencesChanged()
{
    rolloutAt_.clear();
    linearizedAt_.clear();
}

void errt::detail::SingleShootingProblem::rollout(const double *z) const
{
    if (rolloutAt_.size() == static_cast<std::size_t>(numVariables_) &&
        std::equal(z, z + numVariables_, rolloutAt_.begin()))
        return;
    x_[0] = x0_;
    for (unsigned int k = 0; k + 1 < horizon_; ++k)
        model_.step(x_[k], Eigen::Map<const Eigen::VectorXd>(z + k * nu_, nu_), ts_, x_[k + 1]);
    rolloutAt_.assign(z, z + numVariables_);
    linearizedAt_.clear();
}

void errt::detail::SingleShootingProblem::linearize(const double *z) const
{
    rollout(z);
    if (!linearizedAt_.empty())
        return;
    const unsigned int n = horizon_;
    for (unsigned int k = 0; k + 1 < n; ++k)
        model_.stepJacobian(x_[k], Eigen::Map<const Eigen::VectorXd>(z + k * nu_, nu_), ts_, jac_[k]);
    // lambda_k = d f / d x_k (total) = 2 Q (x_k - r_k) + A_k^T lambda_{k+1}, lambda_N = 0 (x_N is not weighed).
    if (n >= 2)
    {
        lambda_[n - 1] = 2.0 * qx_.cwiseProduct(x_[n - 1] - xRef_[n - 1]);
        for (unsigned int k = n - 2; k >= 1; --k)
        {
            lambda_[k].noalias() = jac_[k].leftCols(nx_).transpose() * lambda_[k + 1];
            lambda_[k] += 2.0 * qx_.cwiseProduct(x_[k] - xRef_[k]);
        }
    }
    linearizedAt_ = rolloutAt_;
}

void errt::detail::SingleShootingProblem::variableBounds(double *lower, double *upper) const
{
    for (unsigned int j = 0; j < horizon_; ++j)
        for (int i = 0; i < nu_; ++i)
        {
            lower[j * nu_ + i] = uMin_[i];
            upper[j * nu_ + i] = uMax_[i];
        }
}

bool errt::detail::SingleShootingProblem::objective(const double *z, double &f) const
{
    rollout(z);
    f = 0.0;
    const double *uLast = uPrev_.data();
    for (unsigned int j = 0; j < horizon_; ++j)
    {
        f += (xRef_[j] - x_[j]).cwiseAbs2().dot(qx_);
        f += inputStageCost(z + j * nu_, uLast);
        uLast = z + j * nu_;
    }
    return std::isfinite(f);
}

bool errt::detail::SingleShootingProblem::gradient(const double *z, double *g) const
{
    linearize(z);
    const unsigned int n = horizon_;
    for (unsigned int k = 0; k < n; ++k)
    {
        const double *u = z + k * nu_;
        inputGradient(k == 0 ? nullptr : u - nu_, u, k + 1 < n ? u + nu_ : nullptr, g + k * nu_);
        // d x_{k+1} / d u_k = B_k, and x_{k+1} is weighed only for k + 1 <= N - 1.
        if (k + 1 < n)
            Eigen::Map<Eigen::VectorXd>(g + k * nu_, nu_).noalias() +=
                jac_[k].rightCols(nu_).transpose() * lambda_[k + 1];
    }
    return finite(g, numVariables_);
}

bool errt::detail::SingleShootingProblem::constraints(const double * /*z*/, double * /*c*/) const
{
    return true;
}

void errt::detail::SingleShootingProblem::jacobianStructure(int * /*rows*/, int * /*cols*/) const {}

bool errt::detail::SingleShootingProblem::jacobianValues(const double * /*z*/, double * /*values*/) const
{
    return true;
}

void errt::detail::SingleShootingProblem::hessianStructure(int *rows, int *cols) const
{
    int k = 0;
    for (int r = 0; r < numVariables_; ++r)
        for (int c = 0; c <= r; ++c, ++k)
        {
            rows[k] = r;
            cols[k] = c;
        }
}

bool errt::detail::SingleShootingProblem::hessianValues(const double *z, double objFactor, const double * /*lambda*/,
                                                        double *values) const
{
    const unsigned int n = horizon_;
    const int nnz = getHessianNonZeros();
    std::fill(values, values + nnz, 0.0);

    // Input terms: block tridiagonal.
    for (unsigned int j = 0; j < n; ++j)
        for (int i = 0; i < nu_; ++i)
        {
            const int r = static_cast<int>(j) * nu_ + i;
            values[lowerSlot(r, r)] += 2.0 * (qu_[i] + qdu_[i] + (j + 1 < n ? qdu_[i] : 0.0));
            if (j >= 1)
                values[lowerSlot(r, r - nu_)] -= 2.0 * qdu_[i];
        }

    if (n >= 2)
    {
        linearize(z);
        // Backward over j = N-2 .. 0: P holds P_{j+1} = d^2 (cost-to-go from x_{j+1}) / d x_{j+1}^2, with
        // P_{N-1} = 2 Q_x and P_k = W_k + A_k^T P_{k+1} A_k.
        p_ = (2.0 * qx_).asDiagonal();
        for (int j = static_cast<int>(n) - 2; j >= 0; --j)
        {
            const auto a = jac_[j].leftCols(nx_);
            const auto b = jac_[j].rightCols(nu_);
            // Second derivatives of the dynamics at step j, weighted by lambda_{j+1}: [[M_xx, C], [C^T, D]].
            bool curvature = exactHessian_;
            if (curvature)
            {
                for (const auto &[r, c] : hessPattern_)
                    hess_(r, c) = 0.0;
                model_.addStepHessian(x_[j], Eigen::Map<const Eigen::VectorXd>(z + j * nu_, nu_), ts_, lambda_[j + 1],
                                      hess_);
                for (const auto &[r, c] : hessPattern_)
                    hess_(c, r) = hess_(r, c);
            }
            // Diagonal block: B^T P B + D.
            v_.noalias() = p_ * b;  // P_{j+1} B_j
            const int row0 = j * nu_;
            for (int r = 0; r < nu_; ++r)
                for (int c = 0; c <= r; ++c)
                {
                    double h = b.col(r).dot(v_.col(c));
                    if (curvature)
                        h += hess_(nx_ + r, nx_ + c);
                    values[lowerSlot(row0 + r, row0 + c)] += h;
                }
            if (j >= 1)
            {
                // V_j = A_j^T P_{j+1} B_j + C_j; H_{i,j} = B_i^T Phi(j, i+1)^T V_j for i < j.
                y_.noalias() = a.transpose() * v_;
                if (curvature)
                    y_ += hess_.topRightCorner(nx_, nu_);
                for (int i = j - 1; i >= 0; --i)
                {
                    const auto bi = jac_[i].rightCols(nu_);
                    const int col0 = i * nu_;
                    for (int r = 0; r < nu_; ++r)      // component of u_j (row)
                        for (int c = 0; c < nu_; ++c)  // component of u_i (column)
                            values[lowerSlot(row0 + r, col0 + c)] += bi.col(c).dot(y_.col(r));
                    if (i >= 1)
                    {
                        yNext_.noalias() = jac_[i].leftCols(nx_).transpose() * y_;
                        y_.swap(yNext_);
                    }
                }
                // P_j = W_j + A_j^T P_{j+1} A_j, W_j = 2 Q + M_xx.
                pa_.noalias() = p_ * a;
                pNext_.noalias() = a.transpose() * pa_;
                pNext_.diagonal() += 2.0 * qx_;
                if (curvature)
                    pNext_ += hess_.topLeftCorner(nx_, nx_);
                p_.swap(pNext_);
            }
        }
    }
    if (objFactor != 1.0)
        for (int k = 0; k < nnz; ++k)
            values[k] *= objFactor;
    return finite(values, nnz);
}

void errt::detail::SingleShootingProblem::initialPoint(const std::vector<Eigen::VectorXd> &inputs,
                                                       bool /*statesFromReferences*/, double *z) const
{
    for (unsigned int j = 0; j < horizon_; ++j)
        std::copy(inputs[j].data(), inputs[j].data() + nu_, z + j * nu_);
}

std::vector<Eigen::VectorXd> errt::detail::SingleShootingProblem::extractInputs(const double *z) const
{
    std::vector<Eigen::VectorXd> inputs(horizon_);
    for (unsigned int j = 0; j < horizon_; ++j)
        inputs[j] = Eigen::Map<const Eigen::VectorXd>(z + j * nu_, nu_);
    return inputs;
}
