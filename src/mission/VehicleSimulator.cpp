#include <errt/mission/VehicleSimulator.h>

#include "common/MessageText.h"

#include <errt/Exception.h>
#include <errt/map/PlanningMap.h>
#include <errt/nmpc/UavModel.h>
#include <errt/world/World.h>

#include <cmath>
#include <string>

using errt::detail::numberText;

namespace
{
    std::string bad(const std::string &name, double value, const std::string &bound)
    {
        return "VehicleSimulator: " + name + " = " + numberText(value) + " must be " + bound;
    }
}  // namespace

std::string errt::VehicleSimulator::Options::validate() const
{
    // Below 1e-4 s a mission takes hours (and 1e-300 overflowed the sub-step count).
    if (!std::isfinite(integrationStep) || !(integrationStep >= 1e-4 && integrationStep <= 0.1))
        return bad("integrationStep", integrationStep, "finite and in [1e-4, 0.1]");
    if (!std::isfinite(positionNoise) || !(positionNoise >= 0.0))
        return bad("positionNoise", positionNoise, "finite and >= 0");
    if (!std::isfinite(velocityNoise) || !(velocityNoise >= 0.0))
        return bad("velocityNoise", velocityNoise, "finite and >= 0");
    if (!std::isfinite(bodyRadius) || !(bodyRadius >= 0.0))
        return bad("bodyRadius", bodyRadius, "finite and >= 0");
    return {};
}

errt::VehicleSimulator::VehicleSimulator(std::shared_ptr<const UavModel> model, const World &world,
                                         const Options &options, const Eigen::VectorXd &initialState)
    : model_(std::move(model)), options_(options), bounds_(world.bounds()), rng_(options.seed)
{
    if (!model_)
        throw Exception("VehicleSimulator: the model is null");
    const std::string error = options_.validate();
    if (!error.empty())
        throw Exception(error);
    if (initialState.size() != 8)
        throw Exception("VehicleSimulator: the initial state has " + std::to_string(initialState.size()) +
                        " numbers, expected 8 [p, v, phi, theta]");
    if (!initialState.allFinite())
        throw Exception("VehicleSimulator: the initial state is not finite");
    PlanningMap::Options mapOptions;
    mapOptions.robotRadius = options_.bodyRadius;
    mapOptions.unknownIsObstacle = true;  // outside the world is solid
    truth_ = std::make_unique<PlanningMap>(world.tree(), world.bounds(), mapOptions);
    state_ = initialState;
    updateContact();
}

errt::VehicleSimulator::~VehicleSimulator() = default;

bool errt::VehicleSimulator::isContact(const Eigen::Vector3d &position) const
{
    return !bounds_.contains(position) || !truth_->isSphereFree(position);
}

void errt::VehicleSimulator::updateContact()
{
    const bool contact = isContact(state_.head<3>());
    if (contact && !inContact_)
        ++contactCount_;
    inContact_ = contact;
}

void errt::VehicleSimulator::step(const Eigen::Vector3d &input, double duration)
{
    if (!input.allFinite())
        throw Exception("VehicleSimulator::step: the input is not finite");
    if (!std::isfinite(duration) || !(duration >= 0.0))
        throw Exception("VehicleSimulator::step: duration = " + numberText(duration) + " must be finite and >= 0");
    const Eigen::VectorXd u = input;
    Eigen::VectorXd k1(8), k2(8), k3(8), k4(8), x(8);
    const double h0 = options_.integrationStep;
    const long n = std::max(1L, static_cast<long>(std::ceil(duration / h0 - 1e-9)));
    if (duration <= 0.0)
        return;
    for (long i = 0; i < n; ++i)
    {
        const double h = i + 1 < n ? h0 : duration - h0 * static_cast<double>(n - 1);
        if (h <= 0.0)
            break;
        model_->dynamics(state_, u, k1);
        x = state_ + 0.5 * h * k1;
        model_->dynamics(x, u, k2);
        x = state_ + 0.5 * h * k2;
        model_->dynamics(x, u, k3);
        x = state_ + h * k3;
        model_->dynamics(x, u, k4);
        const Eigen::Vector3d before = state_.head<3>();
        state_ += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        distance_ += (state_.head<3>() - before).norm();
        time_ += h;
        updateContact();
    }
}

Eigen::VectorXd errt::VehicleSimulator::measuredState()
{
    Eigen::VectorXd m = state_;
    std::normal_distribution<double> unit(0.0, 1.0);
    for (int i = 0; i < 3; ++i)
        m[i] += options_.positionNoise * unit(rng_);
    for (int i = 3; i < 6; ++i)
        m[i] += options_.velocityNoise * unit(rng_);
    return m;
}
