#include "MissionConfig.h"

#include "common/MessageText.h"
#include "CliError.h"
#include "PlannerConfig.h"
#include "YamlFields.h"

#include <limits>

void errt::cli::loadMissionTuning(const std::string &nameOrFile, MissionOptions &options)
{
    const auto sections = loadPlannerConfig(nameOrFile, options.planner, {"mission"});
    const auto it = sections.find("mission");
    if (it == sections.end())
        return;
    const std::string &s = nameOrFile;
    MissionOptions &o = options;
    const auto number = [&s](const char *key, double &target) {
        return [&s, key, &target](const YAML::Node &n) { target = yamlNumber(s, key, n); };
    };
    const YamlHandlers handlers{
        {"speed", number("speed", o.follower.speed)},
        {"replan_distance", number("replan_distance", o.replanDistance)},
        {"time_limit", number("time_limit", o.timeLimit)},
        {"discovery_margin", number("discovery_margin", o.discoveryMargin)},
        {"initial_known_radius", number("initial_known_radius", o.initialKnownRadius)},
        {"control_period", number("control_period", o.controlPeriod)},
        {"sensor_period", number("sensor_period", o.sensorPeriod)},
        {"planning_charge", number("planning_charge", o.planningCharge)},
        {"position_noise", number("position_noise", o.vehicle.positionNoise)},
        {"velocity_noise", number("velocity_noise", o.vehicle.velocityNoise)},
        {"body_radius", number("body_radius", o.vehicle.bodyRadius)},
        {"integration_step", number("integration_step", o.vehicle.integrationStep)},
        {"max_in_flight_turn",
         [&](const YAML::Node &n) {
             const double degrees = yamlNumber(s, "max_in_flight_turn", n);
             if (!(degrees >= 0.0 && degrees <= 180.0))
                 throw CliError(yamlWhere(s, "max_in_flight_turn", n) + ": 'max_in_flight_turn' is " +
                                detail::numberText(degrees) + " degrees; it must be in [0, 180] degrees");
             o.maxInFlightTurn = degrees * 3.14159265358979323846 / 180.0;
         }},
        {"max_in_flight_lateral_speed", number("max_in_flight_lateral_speed", o.maxInFlightLateralSpeed)},
        {"max_failed_plans",
         [&](const YAML::Node &n) {
             o.maxFailedPlans = static_cast<unsigned int>(
                 yamlInteger(s, "max_failed_plans", n, std::numeric_limits<unsigned int>::max()));
         }},
    };
    yamlParseMap(it->second, s, "mission", handlers);
    const std::string error = o.validate();
    if (!error.empty())
        throw CliError(s + ": " + error);
}
