#include <errt/nmpc/DynamicsModel.h>

#include "ValidationMessages.h"

#include <errt/Exception.h>

#include <cmath>
#include <sstream>

using errt::detail::numberText;

errt::DynamicsModel::SparsityPattern errt::DynamicsModel::getStepJacobianPattern() const
{
    const int nx = static_cast<int>(getStateDimension());
    const int nu = static_cast<int>(getInputDimension());
    SparsityPattern pattern;
    pattern.reserve(static_cast<std::size_t>(nx * (nx + nu)));
    for (int r = 0; r < nx; ++r)
        for (int c = 0; c < nx + nu; ++c)
            pattern.emplace_back(r, c);
    return pattern;
}

void errt::DynamicsModel::addStepHessian(const Eigen::Ref<const Eigen::VectorXd> & /*x*/,
                                         const Eigen::Ref<const Eigen::VectorXd> & /*u*/, double /*ts*/,
                                         const Eigen::Ref<const Eigen::VectorXd> & /*weights*/,
                                         Eigen::Ref<Eigen::MatrixXd> /*hessian*/) const
{
    throw Exception("DynamicsModel '" + getName() +
                    "': addStepHessian() is not implemented (hasSecondDerivatives() is false)");
}

errt::DynamicsModel::SparsityPattern errt::DynamicsModel::getStepHessianPattern() const
{
    const int n = static_cast<int>(getStateDimension() + getInputDimension());
    SparsityPattern pattern;
    pattern.reserve(static_cast<std::size_t>(n * (n + 1) / 2));
    for (int r = 0; r < n; ++r)
        for (int c = 0; c <= r; ++c)
            pattern.emplace_back(r, c);
    return pattern;
}

void errt::DynamicsModel::referenceState(const Eigen::Vector3d &position, Eigen::Ref<Eigen::VectorXd> xRef) const
{
    xRef.setZero();
    xRef.head<3>() = position;
}

Eigen::Vector3d errt::DynamicsModel::position(const Eigen::Ref<const Eigen::VectorXd> &x) const
{
    return x.head<3>();
}

Eigen::VectorXd errt::DynamicsModel::restState(const Eigen::Vector3d &position) const
{
    Eigen::VectorXd x(getStateDimension());
    referenceState(position, x);
    return x;
}

bool errt::DynamicsModel::isSampleTimeValid(double ts, std::string *error) const
{
    if (std::isfinite(ts) && ts > 0.0)
        return true;
    if (error != nullptr)
        *error = "sampling time Ts must be > 0, got " + numberText(ts);
    return false;
}
