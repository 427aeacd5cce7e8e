#include "NmpcProblem.h"

#include <algorithm>
#include <cmath>
#include <limits>

errt::detail::NmpcProblem::NmpcProblem(const DynamicsModel &model, const NmpcOptions &options)
    : model_(model),
      nx_(static_cast<int>(model.getStateDimension())),
      nu_(static_cast<int>(model.getInputDimension())),
      horizon_(options.horizon),
      ts_(options.sampleTime),
      qx_(options.stateWeights),
      qu_(options.inputWeights),
      qdu_(options.inputRateWeights),
      uRef_(options.inputReference),
      uPrev_(options.getPreviousInput()),
      uMin_(options.inputLowerBounds),
      uMax_(options.inputUpperBounds),
      exactHessian_(options.hessian == NmpcOptions::Hessian::Exact),
      x0_(Eigen::VectorXd::Zero(nx_)),
      xRef_(options.horizon, Eigen::VectorXd::Zero(nx_))
{
}

void errt::detail::NmpcProblem::setReferences(const std::vector<Eigen::Vector3d> &path, const Eigen::VectorXd &x0)
{
    x0_ = x0;
    for (unsigned int j = 0; j < horizon_; ++j)
        model_.referenceState(path[std::min<std::size_t>(j, path.size() - 1)], xRef_[j]);
    referencesChanged();
}

double errt::detail::NmpcProblem::inputStageCost(const double *u, const double *uLast) const
{
    double f = 0.0;
    for (int i = 0; i < nu_; ++i)
        f += qu_[i] * (uRef_[i] - u[i]) * (uRef_[i] - u[i]) + qdu_[i] * (u[i] - uLast[i]) * (u[i] - uLast[i]);
    return f;
}

void errt::detail::NmpcProblem::inputGradient(const double *uLast, const double *u, const double *uNext,
                                              double *g) const
{
    if (uLast == nullptr)
        uLast = uPrev_.data();
    for (int i = 0; i < nu_; ++i)
    {
        g[i] = 2.0 * qu_[i] * (u[i] - uRef_[i]) + 2.0 * qdu_[i] * (u[i] - uLast[i]);
        if (uNext != nullptr)
            g[i] -= 2.0 * qdu_[i] * (uNext[i] - u[i]);
    }
}

double errt::detail::NmpcProblem::constraintViolation(const double *z) const
{
    std::vector<double> c(static_cast<std::size_t>(getNumConstraints()));
    if (c.empty())
        return 0.0;
    constraints(z, c.data());
    double v = 0.0;
    for (double ci : c)
        v = std::isfinite(ci) ? std::max(v, std::abs(ci)) : std::numeric_limits<double>::infinity();
    return v;
}

void errt::detail::NmpcProblem::projectInputs(std::vector<Eigen::VectorXd> &inputs) const
{
    for (Eigen::VectorXd &u : inputs)
        for (int i = 0; i < nu_; ++i)
            u[i] = std::isfinite(u[i]) ? std::clamp(u[i], uMin_[i], uMax_[i]) : uRef_[i];
}

std::vector<Eigen::VectorXd> errt::detail::NmpcProblem::simulate(const std::vector<Eigen::VectorXd> &inputs) const
{
    std::vector<Eigen::VectorXd> states(horizon_ + 1, Eigen::VectorXd(nx_));
    states[0] = x0_;
    for (unsigned int j = 0; j < horizon_; ++j)
        model_.step(states[j], inputs[j], ts_, states[j + 1]);
    return states;
}

double errt::detail::NmpcProblem::cost(const std::vector<Eigen::VectorXd> &states,
                                       const std::vector<Eigen::VectorXd> &inputs) const
{
    double f = actuationCost(inputs);
    for (unsigned int j = 0; j < horizon_; ++j)
        f += (xRef_[j] - states[j]).cwiseAbs2().dot(qx_);
    return f;
}

double errt::detail::NmpcProblem::actuationCost(const std::vector<Eigen::VectorXd> &inputs) const
{
    double f = 0.0;
    const double *uLast = uPrev_.data();
    for (unsigned int j = 0; j < horizon_; ++j)
    {
        f += inputStageCost(inputs[j].data(), uLast);
        uLast = inputs[j].data();
    }
    return f;
}
