#include <errt/mission/MissionOptions.h>

#include <cmath>
#include <sstream>

namespace
{
    std::string bad(const char *name, double value, const char *bound)
    {
        std::ostringstream out;
        out << "MissionOptions: '" << name << "' is " << value << "; it must be " << bound;
        return out.str();
    }

    bool isFiniteValue(double v)
    {
        return std::isfinite(v);
    }
}  // namespace

errt::ExplorationProblem::Parameters errt::MissionOptions::defaultPlanner()
{
    ExplorationProblem::Parameters p;
    // Goals are sampled in a box around the vehicle first (falling back to the whole known map when it yields
    // none), and at least 1 m from the robot, so that a new path leads somewhere new.
    p.localBox = true;
    p.localBoxHalfExtent = Eigen::Vector3d(p.rS + 2.0, p.rS + 2.0, p.rS + 2.0);
    p.minGoalDistance = 1.0;
    return p;
}

std::string errt::MissionOptions::validate() const
{
    const std::string plannerError = planner.validate();
    if (!plannerError.empty())
        return plannerError;
    if (start && !start->allFinite())
        return "MissionOptions: 'start' is not finite";
    if (!(isFiniteValue(discoveryMargin) && discoveryMargin >= 0.0))
        return bad("discovery_margin", discoveryMargin, "finite and >= 0");
    if (!(isFiniteValue(initialKnownRadius) && initialKnownRadius >= 0.0))
        return bad("initial_known_radius", initialKnownRadius, "finite and >= 0");
    if (!(isFiniteValue(timeLimit) && timeLimit > 0.0))
        return bad("time_limit", timeLimit, "finite and > 0");
    if (!(isFiniteValue(replanDistance) && replanDistance >= 0.0))
        return bad("replan_distance", replanDistance, "finite and >= 0");
    if (!(maxInFlightTurn >= 0.0 && maxInFlightTurn <= 3.14159265358979323846))
        return bad("max_in_flight_turn", maxInFlightTurn, "in [0, pi] radians");
    if (!(isFiniteValue(maxInFlightLateralSpeed) && maxInFlightLateralSpeed > 0.0))
        return bad("max_in_flight_lateral_speed", maxInFlightLateralSpeed, "finite and > 0");
    // Longer holds of one input make the path follower unstable (control_period 3 s ended in a collision 18 m
    // below the world).
    // Shorter ones only multiply the steps (1e-9 s made a mission of 1e12 steps).
    if (!(isFiniteValue(controlPeriod) && controlPeriod >= 1e-3 && controlPeriod <= 0.2))
        return bad("control_period", controlPeriod, "in [0.001, 0.2] s");
    if (!(isFiniteValue(sensorPeriod) && sensorPeriod > 0.0))
        return bad("sensor_period", sensorPeriod, "finite and > 0");
    if (!(isFiniteValue(trajectoryPeriod) && trajectoryPeriod > 0.0))
        return bad("trajectory_period", trajectoryPeriod, "finite and > 0");
    if (!(isFiniteValue(coveragePeriod) && coveragePeriod > 0.0))
        return bad("coverage_period", coveragePeriod, "finite and > 0");
    if (!isFiniteValue(planningCharge))
        return bad("planning_charge", planningCharge, "finite (negative = measured)");
    if (maxFailedPlans == 0)
        return "MissionOptions: 'max_failed_plans' is 0; it must be >= 1";
    if (!(isFiniteValue(pathTimeoutFactor) && pathTimeoutFactor > 1.0))
        return bad("path_timeout_factor", pathTimeoutFactor, "finite and > 1");
    const std::string followerError = follower.validate();
    if (!followerError.empty())
        return followerError;
    const std::string vehicleError = vehicle.validate();
    if (!vehicleError.empty())
        return vehicleError;
    if (vehicle.bodyRadius > planner.robotRadius)
        return bad("vehicle body_radius", vehicle.bodyRadius, "<= the planner's robot_radius");
    return {};
}
