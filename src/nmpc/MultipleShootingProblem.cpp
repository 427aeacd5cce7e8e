#include "MultipleShootingProblem.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace
{
    bool finite(const double *v, int n)
    {
        for (int i = 0; i < n; ++i)
            if (!std::isfinite(v[i]))
                return false;
        return true;
    }
}  // namespace

errt::detail::MultipleShootingProblem::MultipleShootingProblem(const DynamicsModel &model, const NmpcOptions &options)
    : NmpcProblem(model, options),
      jac_(Eigen::MatrixXd::Zero(nx_, nx_ + nu_)),
      hess_(Eigen::MatrixXd::Zero(nx_ + nu_, nx_ + nu_)),
      xNext_(nx_),
      weights_(nx_)
{
    const unsigned int n = horizon_;
    numVariables_ = static_cast<int>(n) * nu_ + static_cast<int>(n - 1) * nx_;
    numConstraints_ = static_cast<int>(n - 1) * nx_;

    // Constraint Jacobian: block j holds I on x_{j+1} and -[A_j, B_j] on (x_j, u_j).
    jacPattern_ = model_.getStepJacobianPattern();
    jacSlots_.assign(n > 0 ? n - 1 : 0, Slots());
    for (unsigned int j = 0; j + 1 < n; ++j)
    {
        const int row0 = static_cast<int>(j) * nx_;
        for (int i = 0; i < nx_; ++i)
        {
            identitySlots_.push_back(static_cast<int>(jacRows_.size()));
            jacRows_.push_back(row0 + i);
            jacCols_.push_back(stateOffset(j + 1) + i);
        }
        Slots &slots = jacSlots_[j];
        for (const auto &[r, c] : jacPattern_)
        {
            if (c < nx_ && j == 0)
            {
                slots.push_back(-1);
                continue;
            }
            slots.push_back(static_cast<int>(jacRows_.size()));
            jacRows_.push_back(row0 + r);
            jacCols_.push_back(c < nx_ ? stateOffset(j) + c : inputOffset(j) + (c - nx_));
        }
    }

    // Hessian of the Lagrangian, lower triangle, duplicates merged.
    std::map<std::pair<int, int>, int> slotOf;
    auto slot = [&](int r, int c) {
        if (r < c)
            std::swap(r, c);
        const auto [it, inserted] = slotOf.emplace(std::make_pair(r, c), static_cast<int>(hessRows_.size()));
        if (inserted)
        {
            hessRows_.push_back(r);
            hessCols_.push_back(c);
        }
        return it->second;
    };
    for (unsigned int j = 0; j < n; ++j)
    {
        if (j >= 1)
            for (int i = 0; i < nx_; ++i)
                objHess_.emplace_back(slot(stateOffset(j) + i, stateOffset(j) + i), 2.0 * qx_[i]);
        for (int i = 0; i < nu_; ++i)
        {
            const double diag = 2.0 * (qu_[i] + qdu_[i] + (j + 1 < n ? qdu_[i] : 0.0));
            objHess_.emplace_back(slot(inputOffset(j) + i, inputOffset(j) + i), diag);
            if (j >= 1)
                objHess_.emplace_back(slot(inputOffset(j) + i, inputOffset(j - 1) + i), -2.0 * qdu_[i]);
        }
    }
    if (exactHessian_)
    {
        hessPattern_ = model_.getStepHessianPattern();
        hessSlots_.assign(n > 0 ? n - 1 : 0, Slots());
        for (unsigned int j = 0; j + 1 < n; ++j)
            for (const auto &[r, c] : hessPattern_)
            {
                if (j == 0 && (r < nx_ || c < nx_))
                {
                    hessSlots_[j].push_back(-1);
                    continue;
                }
                const int gr = r < nx_ ? stateOffset(j) + r : inputOffset(j) + (r - nx_);
                const int gc = c < nx_ ? stateOffset(j) + c : inputOffset(j) + (c - nx_);
                hessSlots_[j].push_back(slot(gr, gc));
            }
    }
}

void errt::detail::MultipleShootingProblem::variableBounds(double *lower, double *upper) const
{
    constexpr double inf = 1e20;  // Ipopt's default nlp_upper_bound_inf
    std::fill(lower, lower + numVariables_, -inf);
    std::fill(upper, upper + numVariables_, inf);
    for (unsigned int j = 0; j < horizon_; ++j)
        for (int i = 0; i < nu_; ++i)
        {
            lower[inputOffset(j) + i] = uMin_[i];
            upper[inputOffset(j) + i] = uMax_[i];
        }
}

bool errt::detail::MultipleShootingProblem::objective(const double *z, double &f) const
{
    f = 0.0;
    const double *uLast = uPrev_.data();
    for (unsigned int j = 0; j < horizon_; ++j)
    {
        const double *x = stateAt(z, j);
        const double *u = z + inputOffset(j);
        const double *r = xRef_[j].data();
        for (int i = 0; i < nx_; ++i)
            f += qx_[i] * (r[i] - x[i]) * (r[i] - x[i]);
        for (int i = 0; i < nu_; ++i)
            f += qu_[i] * (uRef_[i] - u[i]) * (uRef_[i] - u[i]) + qdu_[i] * (u[i] - uLast[i]) * (u[i] - uLast[i]);
        uLast = u;
    }
    return std::isfinite(f);
}

bool errt::detail::MultipleShootingProblem::gradient(const double *z, double *g) const
{
    const unsigned int n = horizon_;
    for (unsigned int j = 0; j < n; ++j)
    {
        if (j >= 1)
        {
            const double *x = z + stateOffset(j);
            const double *r = xRef_[j].data();
            double *gx = g + stateOffset(j);
            for (int i = 0; i < nx_; ++i)
                gx[i] = 2.0 * qx_[i] * (x[i] - r[i]);
        }
        const double *u = z + inputOffset(j);
        const double *uLast = j == 0 ? uPrev_.data() : z + inputOffset(j - 1);
        double *gu = g + inputOffset(j);
        for (int i = 0; i < nu_; ++i)
        {
            gu[i] = 2.0 * qu_[i] * (u[i] - uRef_[i]) + 2.0 * qdu_[i] * (u[i] - uLast[i]);
            if (j + 1 < n)
                gu[i] -= 2.0 * qdu_[i] * (z[inputOffset(j + 1) + i] - u[i]);
        }
    }
    return finite(g, numVariables_);
}

bool errt::detail::MultipleShootingProblem::constraints(const double *z, double *c) const
{
    for (unsigned int j = 0; j + 1 < horizon_; ++j)
    {
        const Eigen::Map<const Eigen::VectorXd> x(stateAt(z, j), nx_);
        const Eigen::Map<const Eigen::VectorXd> u(z + inputOffset(j), nu_);
        model_.step(x, u, ts_, xNext_);
        const double *xn = z + stateOffset(j + 1);
        for (int i = 0; i < nx_; ++i)
            c[static_cast<int>(j) * nx_ + i] = xn[i] - xNext_[i];
    }
    return finite(c, numConstraints_);
}

void errt::detail::MultipleShootingProblem::jacobianStructure(int *rows, int *cols) const
{
    std::copy(jacRows_.begin(), jacRows_.end(), rows);
    std::copy(jacCols_.begin(), jacCols_.end(), cols);
}

bool errt::detail::MultipleShootingProblem::jacobianValues(const double *z, double *values) const
{
    for (int s : identitySlots_)
        values[s] = 1.0;
    for (unsigned int j = 0; j + 1 < horizon_; ++j)
    {
        const Eigen::Map<const Eigen::VectorXd> x(stateAt(z, j), nx_);
        const Eigen::Map<const Eigen::VectorXd> u(z + inputOffset(j), nu_);
        model_.stepJacobian(x, u, ts_, jac_);
        const Slots &slots = jacSlots_[j];
        for (std::size_t k = 0; k < slots.size(); ++k)
            if (slots[k] >= 0)
                values[slots[k]] = -jac_(jacPattern_[k].first, jacPattern_[k].second);
    }
    return finite(values, getJacobianNonZeros());
}

void errt::detail::MultipleShootingProblem::hessianStructure(int *rows, int *cols) const
{
    std::copy(hessRows_.begin(), hessRows_.end(), rows);
    std::copy(hessCols_.begin(), hessCols_.end(), cols);
}

bool errt::detail::MultipleShootingProblem::hessianValues(const double *z, double objFactor, const double *lambda,
                                                          double *values) const
{
    std::fill(values, values + getHessianNonZeros(), 0.0);
    for (const auto &[s, v] : objHess_)
        values[s] += objFactor * v;
    if (!exactHessian_)
        return true;
    for (unsigned int j = 0; j + 1 < horizon_; ++j)
    {
        const Eigen::Map<const Eigen::VectorXd> x(stateAt(z, j), nx_);
        const Eigen::Map<const Eigen::VectorXd> u(z + inputOffset(j), nu_);
        // c_j = x_{j+1} - zeta(x_j, u_j): its curvature is -d^2 zeta.
        for (int i = 0; i < nx_; ++i)
            weights_[i] = -lambda[static_cast<int>(j) * nx_ + i];
        for (const auto &[r, c] : hessPattern_)
            hess_(r, c) = 0.0;
        model_.addStepHessian(x, u, ts_, weights_, hess_);
        const Slots &slots = hessSlots_[j];
        for (std::size_t k = 0; k < slots.size(); ++k)
            if (slots[k] >= 0)
                values[slots[k]] += hess_(hessPattern_[k].first, hessPattern_[k].second);
    }
    return finite(values, getHessianNonZeros());
}

void errt::detail::MultipleShootingProblem::initialPoint(const std::vector<Eigen::VectorXd> &inputs,
                                                         bool statesFromReferences, double *z) const
{
    Eigen::VectorXd x = x0_;
    for (unsigned int j = 0; j < horizon_; ++j)
    {
        const Eigen::VectorXd &u = inputs[j];
        std::copy(u.data(), u.data() + nu_, z + inputOffset(j));
        if (j + 1 < horizon_)
        {
            if (statesFromReferences)
                x = xRef_[j + 1];
            else
            {
                model_.step(x, u, ts_, xNext_);
                x = xNext_;
            }
            std::copy(x.data(), x.data() + nx_, z + stateOffset(j + 1));
        }
    }
}

std::vector<Eigen::VectorXd> errt::detail::MultipleShootingProblem::extractInputs(const double *z) const
{
    std::vector<Eigen::VectorXd> inputs(horizon_);
    for (unsigned int j = 0; j < horizon_; ++j)
        inputs[j] = Eigen::Map<const Eigen::VectorXd>(z + inputOffset(j), nu_);
    return inputs;
}
