#include <errt/nmpc/UavModel.h>

#include "ValidationMessages.h"

#include <errt/Exception.h>

#include <algorithm>
#include <cmath>
#include <sstream>

using errt::detail::fail;
using errt::detail::numberText;

bool errt::UavModel::Parameters::isValid(std::string *error) const
{
    if (!std::isfinite(gravity) || gravity <= 0.0)
        return fail(error, "UAV gravity g must be > 0, got " + numberText(gravity));
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(drag[i]) || drag[i] < 0.0)
            return fail(error, "UAV drag A[" + std::to_string(i) + "] must be >= 0, got " + numberText(drag[i]));
    if (!std::isfinite(tauPhi) || tauPhi <= 0.0)
        return fail(error, "UAV tau_phi must be > 0, got " + numberText(tauPhi));
    if (!std::isfinite(tauTheta) || tauTheta <= 0.0)
        return fail(error, "UAV tau_theta must be > 0, got " + numberText(tauTheta));
    if (!std::isfinite(gainPhi) || gainPhi <= 0.0)
        return fail(error, "UAV K_phi must be > 0, got " + numberText(gainPhi));
    if (!std::isfinite(gainTheta) || gainTheta <= 0.0)
        return fail(error, "UAV K_theta must be > 0, got " + numberText(gainTheta));
    return true;
}

errt::UavModel::UavModel() = default;

errt::UavModel::UavModel(const Parameters &parameters) : parameters_(parameters)
{
    std::string error;
    if (!parameters_.isValid(&error))
        throw Exception(error);
}

std::string errt::UavModel::getName() const
{
    return "uav";
}

void errt::UavModel::dynamics(const Eigen::Ref<const Eigen::VectorXd> &x, const Eigen::Ref<const Eigen::VectorXd> &u,
                              Eigen::Ref<Eigen::VectorXd> xDot) const
{
    const Parameters &c = parameters_;
    const double cphi = std::cos(x[PHI]), sphi = std::sin(x[PHI]);
    const double cth = std::cos(x[THETA]), sth = std::sin(x[THETA]);
    const double thrust = u[THRUST];
    xDot[PX] = x[VX];
    xDot[PY] = x[VY];
    xDot[PZ] = x[VZ];
    xDot[VX] = thrust * cphi * sth - c.drag[0] * x[VX];
    xDot[VY] = -thrust * sphi - c.drag[1] * x[VY];
    xDot[VZ] = thrust * cphi * cth - c.gravity - c.drag[2] * x[VZ];
    xDot[PHI] = (c.gainPhi * u[PHI_REF] - x[PHI]) / c.tauPhi;
    xDot[THETA] = (c.gainTheta * u[THETA_REF] - x[THETA]) / c.tauTheta;
}

void errt::UavModel::step(const Eigen::Ref<const Eigen::VectorXd> &x, const Eigen::Ref<const Eigen::VectorXd> &u,
                          double ts, Eigen::Ref<Eigen::VectorXd> xNext) const
{
    Eigen::Matrix<double, 8, 1> xDot;
    dynamics(x, u, xDot);
    xNext = x + ts * xDot;
}

void errt::UavModel::stepJacobian(const Eigen::Ref<const Eigen::VectorXd> &x,
                                  const Eigen::Ref<const Eigen::VectorXd> &u, double ts,
                                  Eigen::Ref<Eigen::MatrixXd> jac) const
{
    const Parameters &c = parameters_;
    const double cphi = std::cos(x[PHI]), sphi = std::sin(x[PHI]);
    const double cth = std::cos(x[THETA]), sth = std::sin(x[THETA]);
    const double thrust = u[THRUST];
    constexpr int T = 8 + THRUST, PR = 8 + PHI_REF, TR = 8 + THETA_REF;
    jac.setZero();
    for (int i = 0; i < 3; ++i)
    {
        jac(PX + i, PX + i) = 1.0;
        jac(PX + i, VX + i) = ts;
        jac(VX + i, VX + i) = 1.0 - ts * c.drag[i];
    }
    jac(VX, PHI) = -ts * thrust * sphi * sth;
    jac(VX, THETA) = ts * thrust * cphi * cth;
    jac(VX, T) = ts * cphi * sth;
    jac(VY, PHI) = -ts * thrust * cphi;
    jac(VY, T) = -ts * sphi;
    jac(VZ, PHI) = -ts * thrust * sphi * cth;
    jac(VZ, THETA) = -ts * thrust * cphi * sth;
    jac(VZ, T) = ts * cphi * cth;
    jac(PHI, PHI) = 1.0 - ts / c.tauPhi;
    jac(PHI, PR) = ts * c.gainPhi / c.tauPhi;
    jac(THETA, THETA) = 1.0 - ts / c.tauTheta;
    jac(THETA, TR) = ts * c.gainTheta / c.tauTheta;
}

errt::DynamicsModel::SparsityPattern errt::UavModel::getStepJacobianPattern() const
{
    constexpr int T = 8 + THRUST, PR = 8 + PHI_REF, TR = 8 + THETA_REF;
    SparsityPattern p;
    for (int i = 0; i < 3; ++i)
    {
        p.emplace_back(PX + i, PX + i);
        p.emplace_back(PX + i, VX + i);
        p.emplace_back(VX + i, VX + i);
    }
    p.insert(p.end(), {{VX, PHI},
                       {VX, THETA},
                       {VX, T},
                       {VY, PHI},
                       {VY, T},
                       {VZ, PHI},
                       {VZ, THETA},
                       {VZ, T},
                       {PHI, PHI},
                       {PHI, PR},
                       {THETA, THETA},
                       {THETA, TR}});
    return p;
}

void errt::UavModel::addStepHessian(const Eigen::Ref<const Eigen::VectorXd> &x,
                                    const Eigen::Ref<const Eigen::VectorXd> &u, double ts,
                                    const Eigen::Ref<const Eigen::VectorXd> &weights,
                                    Eigen::Ref<Eigen::MatrixXd> hessian) const
{
    // Only v' depends nonlinearly on (T, phi, theta); all other rows are affine.
    const double cphi = std::cos(x[PHI]), sphi = std::sin(x[PHI]);
    const double cth = std::cos(x[THETA]), sth = std::sin(x[THETA]);
    const double thrust = u[THRUST];
    const double wx = ts * weights[VX], wy = ts * weights[VY], wz = ts * weights[VZ];
    constexpr int T = 8 + THRUST;
    // f_vx = T cphi sth, f_vy = -T sphi, f_vz = T cphi cth
    hessian(PHI, PHI) += wx * (-thrust * cphi * sth) + wy * (thrust * sphi) + wz * (-thrust * cphi * cth);
    hessian(THETA, PHI) += wx * (-thrust * sphi * cth) + wz * (thrust * sphi * sth);
    hessian(THETA, THETA) += wx * (-thrust * cphi * sth) + wz * (-thrust * cphi * cth);
    hessian(T, PHI) += wx * (-sphi * sth) + wy * (-cphi) + wz * (-sphi * cth);
    hessian(T, THETA) += wx * (cphi * cth) + wz * (-cphi * sth);
}

errt::DynamicsModel::SparsityPattern errt::UavModel::getStepHessianPattern() const
{
    constexpr int T = 8 + THRUST;
    return {{PHI, PHI}, {THETA, PHI}, {THETA, THETA}, {T, PHI}, {T, THETA}};
}

Eigen::VectorXd errt::UavModel::restState(const Eigen::Vector3d &position) const
{
    Eigen::VectorXd x = Eigen::VectorXd::Zero(8);
    x.head<3>() = position;
    return x;
}

bool errt::UavModel::isSampleTimeValid(double ts, std::string *error) const
{
    if (!std::isfinite(ts) || ts <= 0.0)
        return fail(error, "sampling time Ts must be > 0, got " + numberText(ts));
    const double tau = std::min(parameters_.tauPhi, parameters_.tauTheta);
    if (ts >= 2.0 * tau)
        return fail(error, "sampling time Ts must be < 2 * min(tau_phi, tau_theta) = " + numberText(2.0 * tau) +
                               " for the explicit Euler step to be stable, got " + numberText(ts));
    const double drag = parameters_.drag.maxCoeff();
    if (ts * drag >= 2.0)
        return fail(error, "sampling time Ts must be < 2 / max(A) = " + numberText(2.0 / drag) +
                               " for the explicit Euler step to be stable, got " + numberText(ts));
    return true;
}

Eigen::Vector3d errt::UavModel::hoverInput() const
{
    return {parameters_.gravity, 0.0, 0.0};
}
