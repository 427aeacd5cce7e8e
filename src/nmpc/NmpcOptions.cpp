#include <errt/nmpc/NmpcOptions.h>

#include "ValidationMessages.h"

#include <errt/nmpc/DynamicsModel.h>

#include <cmath>
#include <sstream>

using errt::detail::fail;
using errt::detail::numberText;

namespace
{
    bool allFinite(const Eigen::VectorXd &v, const std::string &name, std::string *error)
    {
        for (Eigen::Index i = 0; i < v.size(); ++i)
            if (!std::isfinite(v[i]))
                return fail(error, name + "[" + std::to_string(i) + "] must be finite, got " + numberText(v[i]));
        return true;
    }

    bool hasSize(const Eigen::VectorXd &v, Eigen::Index size, const std::string &name, const std::string &what,
                 std::string *error)
    {
        if (v.size() == size)
            return true;
        return fail(error, name + " must have " + std::to_string(size) + " entries (" + what + "), got " +
                               std::to_string(v.size()));
    }
}  // namespace

errt::NmpcOptions::NmpcOptions()
{
    stateWeights.resize(8);
    stateWeights << 30, 30, 30, 2, 2, 2, 4, 4;
    inputWeights = Eigen::Vector3d(2, 2, 2);
    inputRateWeights = Eigen::Vector3d(2, 2, 2);
    inputReference = Eigen::Vector3d(9.81, 0, 0);
    inputLowerBounds = Eigen::Vector3d(5.0, -0.7, -0.7);
    inputUpperBounds = Eigen::Vector3d(13.5, 0.7, 0.7);
}

Eigen::VectorXd errt::NmpcOptions::getPreviousInput() const
{
    return previousInput.size() == 0 ? inputReference : previousInput;
}

bool errt::NmpcOptions::isValid(std::string *error) const
{
    if (horizon < 1 || horizon > kMaxHorizon)
        return fail(error,
                    "horizon n_p must be in [1, " + std::to_string(kMaxHorizon) + "], got " + std::to_string(horizon));
    if (!std::isfinite(sampleTime) || sampleTime <= 0.0)
        return fail(error, "sampling time Ts must be > 0, got " + numberText(sampleTime));
    if (threads < 1 || threads > kMaxThreads)
        return fail(error,
                    "threads must be within [1, " + std::to_string(kMaxThreads) + "], got " + std::to_string(threads));

    const Eigen::Index nu = inputReference.size();
    if (nu < 1)
        return fail(error, "u_ref must have at least 1 entry, got 0");
    if (stateWeights.size() < 1)
        return fail(error, "Q_x must have at least 1 entry, got 0");
    if (!hasSize(inputWeights, nu, "Q_u", "one per input, as u_ref", error) ||
        !hasSize(inputRateWeights, nu, "Q_du", "one per input, as u_ref", error) ||
        !hasSize(inputLowerBounds, nu, "u_min", "one per input, as u_ref", error) ||
        !hasSize(inputUpperBounds, nu, "u_max", "one per input, as u_ref", error))
        return false;
    if (previousInput.size() != 0 && !hasSize(previousInput, nu, "u_prev", "one per input, as u_ref", error))
        return false;

    if (!allFinite(stateWeights, "Q_x", error) || !allFinite(inputWeights, "Q_u", error) ||
        !allFinite(inputRateWeights, "Q_du", error) || !allFinite(inputReference, "u_ref", error) ||
        !allFinite(previousInput, "u_prev", error) || !allFinite(inputLowerBounds, "u_min", error) ||
        !allFinite(inputUpperBounds, "u_max", error))
        return false;

    for (Eigen::Index i = 0; i < stateWeights.size(); ++i)
        if (stateWeights[i] < 0.0)
            return fail(error, "Q_x must be positive semidefinite: Q_x[" + std::to_string(i) + "] must be >= 0, got " +
                                   numberText(stateWeights[i]));
    for (Eigen::Index i = 0; i < nu; ++i)
    {
        const std::string idx = "[" + std::to_string(i) + "]";
        if (inputWeights[i] < 0.0)
            return fail(error, "Q_u must be positive semidefinite: Q_u" + idx + " must be >= 0, got " +
                                   numberText(inputWeights[i]));
        if (inputRateWeights[i] < 0.0)
            return fail(error, "Q_du must be positive semidefinite: Q_du" + idx + " must be >= 0, got " +
                                   numberText(inputRateWeights[i]));
        if (inputWeights[i] + inputRateWeights[i] <= 0.0)
            return fail(error,
                        "Q_u + Q_du must be positive definite: Q_u" + idx + " + Q_du" + idx + " must be > 0, got 0");
        if (!(inputLowerBounds[i] < inputUpperBounds[i]))
            return fail(error, "u_min" + idx + " must be < u_max" + idx + ", got " + numberText(inputLowerBounds[i]) +
                                   " >= " + numberText(inputUpperBounds[i]));
        if (inputReference[i] < inputLowerBounds[i] || inputReference[i] > inputUpperBounds[i])
            return fail(error, "u_ref" + idx + " must be within [u_min, u_max] = [" + numberText(inputLowerBounds[i]) +
                                   ", " + numberText(inputUpperBounds[i]) + "], got " + numberText(inputReference[i]));
    }

    if (!std::isfinite(tolerance) || tolerance <= 0.0)
        return fail(error, "solver tolerance must be > 0, got " + numberText(tolerance));
    if (!std::isfinite(acceptableTolerance) || acceptableTolerance < tolerance)
        return fail(error, "solver acceptable_tolerance must be >= tolerance = " + numberText(tolerance) + ", got " +
                               numberText(acceptableTolerance));
    if (!std::isfinite(constraintTolerance) || constraintTolerance <= 0.0)
        return fail(error, "solver constraint_tolerance must be > 0, got " + numberText(constraintTolerance));
    if (!std::isfinite(initialBarrier) || initialBarrier <= 0.0)
        return fail(error, "solver initial_barrier must be > 0, got " + numberText(initialBarrier));
    if (!std::isfinite(warmStartBarrier) || warmStartBarrier <= 0.0)
        return fail(error, "solver warm_start_barrier must be > 0, got " + numberText(warmStartBarrier));
    if (maxIterations < 1 || maxIterations > kMaxIterations)
        return fail(error, "solver max_iterations must be in [1, " + std::to_string(kMaxIterations) + "], got " +
                               std::to_string(maxIterations));
    if (printLevel < 0 || printLevel > 12)
        return fail(error, "solver print_level must be in [0, 12], got " + std::to_string(printLevel));
    return true;
}

bool errt::NmpcOptions::isValid(const DynamicsModel &model, std::string *error) const
{
    if (!isValid(error))
        return false;
    const std::string name = "model '" + model.getName() + "'";
    if (!hasSize(stateWeights, model.getStateDimension(), "Q_x", "one per state of " + name, error) ||
        !hasSize(inputReference, model.getInputDimension(), "u_ref", "one per input of " + name, error))
        return false;
    if (hessian == Hessian::Exact && !model.hasSecondDerivatives())
        return fail(error, "solver hessian 'exact' needs second derivatives, which " + name +
                               " does not provide (use 'gauss-newton' or 'limited-memory')");
    return model.isSampleTimeValid(sampleTime, error);
}
