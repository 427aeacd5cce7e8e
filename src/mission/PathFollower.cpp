#include <errt/mission/PathFollower.h>

#include "common/MessageText.h"

#include <errt/Exception.h>
#include <errt/nmpc/UavModel.h>

#include <algorithm>
#include <cmath>
#include <string>

using errt::detail::numberText;

namespace
{
    constexpr double kHalfPi = 1.57079632679489661923;

    bool positiveFinite(double x)
    {
        return std::isfinite(x) && x > 0.0;
    }

    std::string bad(const std::string &name, double value, const std::string &bound)
    {
        return "PathFollower: " + name + " = " + numberText(value) + " must be " + bound;
    }
}  // namespace

std::string errt::PathFollower::Options::validate() const
{
    if (!positiveFinite(speed))
        return bad("speed", speed, "finite and > 0");
    if (!positiveFinite(positionGain))
        return bad("positionGain", positionGain, "finite and > 0");
    if (!positiveFinite(velocityGain))
        return bad("velocityGain", velocityGain, "finite and > 0");
    if (!positiveFinite(goalTolerance))
        return bad("goalTolerance", goalTolerance, "finite and > 0");
    if (!positiveFinite(stopSpeed))
        return bad("stopSpeed", stopSpeed, "finite and > 0");
    if (!positiveFinite(maxAcceleration))
        return bad("maxAcceleration", maxAcceleration, "finite and > 0");
    if (!positiveFinite(cornerSpeedJump))
        return bad("cornerSpeedJump", cornerSpeedJump, "finite and > 0");
    if (!std::isfinite(attitudeLead) || !(attitudeLead >= 0.0))
        return bad("attitudeLead", attitudeLead, "finite and >= 0");
    if (!positiveFinite(maxLead))
        return bad("maxLead", maxLead, "finite and > 0");
    static const char *names[3] = {"T", "phi_ref", "theta_ref"};
    for (int i = 0; i < 3; ++i)
    {
        if (!std::isfinite(inputLower[i]) || !std::isfinite(inputUpper[i]) || !(inputLower[i] < inputUpper[i]))
            return "PathFollower: inputLower/inputUpper of " + std::string(names[i]) + " = [" +
                   numberText(inputLower[i]) + ", " + numberText(inputUpper[i]) + "] must be finite with lower < upper";
    }
    if (!(inputLower[0] >= 0.0))
        return bad("inputLower[T]", inputLower[0], ">= 0");
    for (int i = 1; i < 3; ++i)
        if (!(inputLower[i] > -kHalfPi && inputUpper[i] < kHalfPi))
            return "PathFollower: the bounds of " + std::string(names[i]) + " must lie in (-pi/2, pi/2)";
    return {};
}

errt::PathFollower::PathFollower(std::shared_ptr<const UavModel> model, const Options &options)
    : model_(std::move(model)), options_(options)
{
    if (!model_)
        throw Exception("PathFollower: the model is null");
    const std::string error = options_.validate();
    if (!error.empty())
        throw Exception(error);
}

void errt::PathFollower::setPath(const std::vector<Eigen::Vector3d> &path)
{
    if (path.empty())
        throw Exception("PathFollower::setPath: the path is empty (need at least one point)");
    for (std::size_t i = 0; i < path.size(); ++i)
        if (!path[i].allFinite())
            throw Exception("PathFollower::setPath: path point " + std::to_string(i) + " is not finite");
    path_ = path;
    vertices_.clear();
    arc_.clear();
    for (const Eigen::Vector3d &p : path_)
        if (vertices_.empty() || (p - vertices_.back()).norm() > 1e-9)
        {
            arc_.push_back(vertices_.empty() ? 0.0 : arc_.back() + (p - vertices_.back()).norm());
            vertices_.push_back(p);
        }
    const std::size_t n = vertices_.size();
    // Corner speeds: the reference velocity jumps by 2 sigma sin(alpha / 2) at a turn of alpha.
    vertexSpeed_.assign(n, options_.speed);
    for (std::size_t k = 1; k + 1 < n; ++k)
    {
        const Eigen::Vector3d a = (vertices_[k] - vertices_[k - 1]).normalized();
        const Eigen::Vector3d b = (vertices_[k + 1] - vertices_[k]).normalized();
        const double halfTurnSin = 0.5 * (b - a).norm();  // sin(alpha / 2)
        if (halfTurnSin > 1e-12)
            vertexSpeed_[k] = std::min(options_.speed, options_.cornerSpeedJump / (2.0 * halfTurnSin));
    }
    vertexSpeed_[n - 1] = 0.0;
    // Braking: each vertex's limit must be reachable from the next one's at maxAcceleration.
    for (std::size_t k = n - 1; k-- > 0;)
        vertexSpeed_[k] =
            std::min(vertexSpeed_[k], std::sqrt(vertexSpeed_[k + 1] * vertexSpeed_[k + 1] +
                                                2.0 * options_.maxAcceleration * (arc_[k + 1] - arc_[k])));
    s_ = 0.0;
    sigma_ = 0.0;
    fresh_ = true;
    reference_ = vertices_.front();
    referenceVelocity_.setZero();
    hoverSet_ = true;
}

void errt::PathFollower::clearPath()
{
    path_.clear();
    vertices_.clear();
    arc_.clear();
    vertexSpeed_.clear();
    s_ = sigma_ = 0.0;
    fresh_ = false;
    referenceVelocity_.setZero();
}

Eigen::Vector3d errt::PathFollower::pointAt(double s, std::size_t *segment) const
{
    const std::size_t n = vertices_.size();
    if (n == 1 || s <= 0.0)
    {
        *segment = 0;
        return vertices_.front();
    }
    if (s >= arc_.back())
    {
        *segment = n - 2;
        return vertices_.back();
    }
    const std::size_t k =
        static_cast<std::size_t>(std::upper_bound(arc_.begin(), arc_.end(), s) - arc_.begin()) - 1;  // arc_[k] <= s
    *segment = std::min(k, n - 2);
    const double t = (s - arc_[*segment]) / (arc_[*segment + 1] - arc_[*segment]);
    return vertices_[*segment] + t * (vertices_[*segment + 1] - vertices_[*segment]);
}

double errt::PathFollower::allowedSpeed(double s, std::size_t segment) const
{
    if (vertices_.size() < 2)
        return 0.0;
    const double next = vertexSpeed_[segment + 1];
    const double toGo = std::max(0.0, arc_[segment + 1] - s);
    return std::min(options_.speed, std::sqrt(next * next + 2.0 * options_.maxAcceleration * toGo));
}

Eigen::Vector3d errt::PathFollower::control(const Eigen::VectorXd &measuredState, double dt)
{
    if (measuredState.size() != 8)
        throw Exception("PathFollower::control: the state has " + std::to_string(measuredState.size()) +
                        " numbers, expected 8 [p, v, phi, theta]");
    if (!measuredState.allFinite())
        throw Exception("PathFollower::control: the state is not finite");
    if (!std::isfinite(dt) || !(dt >= 0.0))
        throw Exception("PathFollower::control: dt = " + numberText(dt) + " must be finite and >= 0");
    const Eigen::Vector3d p = measuredState.segment<3>(0);
    const Eigen::Vector3d v = measuredState.segment<3>(3);
    const double phi = measuredState[6], theta = measuredState[7];

    Eigen::Vector3d aff = Eigen::Vector3d::Zero();
    if (vertices_.size() >= 2)
    {
        std::size_t segment = 0;
        pointAt(s_, &segment);
        if (fresh_)
        {
            // Start with the vehicle's speed along the first segment (in-flight replanning keeps moving).
            const Eigen::Vector3d t0 = (vertices_[1] - vertices_[0]).normalized();
            sigma_ = std::clamp(v.dot(t0), 0.0, allowedSpeed(s_, segment));
            fresh_ = false;
        }
        const double before = sigma_;
        if ((reference_ - p).norm() > options_.maxLead)
            sigma_ = 0.0;  // wait for the vehicle
        else
        {
            sigma_ = std::min(sigma_ + options_.maxAcceleration * dt, allowedSpeed(s_, segment));
            s_ = std::min(arc_.back(), s_ + sigma_ * dt);
            pointAt(s_, &segment);
            sigma_ = std::min(sigma_, allowedSpeed(s_, segment));
        }
        reference_ = pointAt(s_, &segment);
        const Eigen::Vector3d t = (vertices_[segment + 1] - vertices_[segment]).normalized();
        referenceVelocity_ = sigma_ * t;
        if (dt > 0.0)
        {
            const double accel =
                std::clamp((sigma_ - before) / dt, -2.0 * options_.maxAcceleration, 2.0 * options_.maxAcceleration);
            aff = accel * t;
        }
    }
    else
    {
        fresh_ = false;
        if (!hoverSet_)
        {
            reference_ = p;
            hoverSet_ = true;
        }
        referenceVelocity_.setZero();
    }

    const UavModel::Parameters &m = model_->getParameters();
    const Eigen::Vector3d a =
        aff + options_.positionGain * (reference_ - p) + options_.velocityGain * (referenceVelocity_ - v);
    const Eigen::Vector3d f = a + Eigen::Vector3d(0.0, 0.0, m.gravity) + m.drag.cwiseProduct(v);
    const Eigen::Vector3d &lo = options_.inputLower, &hi = options_.inputUpper;
    const double fz = std::max(f.z(), 1e-3);
    const double norm = std::max(f.norm(), 1e-9);
    const double phiD = std::clamp(std::asin(std::clamp(-f.y() / norm, -1.0, 1.0)), lo[1], hi[1]);
    const double thetaD = std::clamp(std::atan2(f.x(), fz), lo[2], hi[2]);
    Eigen::Vector3d u;
    u[0] = std::clamp(fz / std::max(std::cos(phi) * std::cos(theta), 0.1), lo[0], hi[0]);
    u[1] = std::clamp((phiD + options_.attitudeLead * (phiD - phi)) / m.gainPhi, lo[1], hi[1]);
    u[2] = std::clamp((thetaD + options_.attitudeLead * (thetaD - theta)) / m.gainTheta, lo[2], hi[2]);
    return u;
}

double errt::PathFollower::remainingLength() const
{
    return arc_.empty() ? 0.0 : std::max(0.0, arc_.back() - s_);
}

bool errt::PathFollower::finished(const Eigen::VectorXd &measuredState) const
{
    if (vertices_.empty())
        return true;
    if (measuredState.size() != 8 || !measuredState.allFinite())
        return false;
    return s_ >= arc_.back() && (measuredState.segment<3>(0) - vertices_.back()).norm() <= options_.goalTolerance &&
           measuredState.segment<3>(3).norm() <= options_.stopSpeed;
}

Eigen::Vector3d errt::PathFollower::reference() const
{
    return reference_;
}

Eigen::Vector3d errt::PathFollower::referenceVelocity() const
{
    return referenceVelocity_;
}
