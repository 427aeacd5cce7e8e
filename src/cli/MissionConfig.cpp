#include "MissionConfig.h"

#include "common/MessageText.h"
#include "CliError.h"
#include "PlannerConfig.h"
#include "YamlFields.h"

#include <cstdint>
#include <limits>
#include <ostream>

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
             o.maxInFlightTurn = yamlRadians(degrees);
         }},
        {"max_in_flight_lateral_speed", number("max_in_flight_lateral_speed", o.maxInFlightLateralSpeed)},
        {"max_failed_plans",
         [&](const YAML::Node &n) {
             o.maxFailedPlans = static_cast<unsigned int>(
                 yamlInteger(s, "max_failed_plans", n, std::numeric_limits<unsigned int>::max(), 1));
         }},
    };
    yamlParseMap(it->second, s, "mission", handlers);
    const std::string error = o.validate();
    if (!error.empty())
        throw CliError(s + ": " + error);
}

void errt::cli::writeMissionTuning(std::ostream &out, const MissionOptions &options)
{
    const auto number = [](double v) { return yamlNumberText(v); };
    const MissionOptions &o = options;
    // The mission seed is the `seed` key's value, when the key can hold it.
    constexpr std::uint64_t kSeedKeyMax = 0xffffffffULL;
    const bool seedFits = o.seed >= 1 && o.seed <= kSeedKeyMax;
    ExplorationProblem::Parameters planner = o.planner;
    planner.seed = seedFits ? o.seed : planner.seed;
    writePlannerConfig(out, planner, seedFits);
    if (!seedFits)
        out << "# seed: the mission seed " << o.seed << " is outside the key's range [1, " << kSeedKeyMax
            << "]: give it with --seed " << o.seed << "\n";
    out << "mission:\n"
        << "  speed: " << number(o.follower.speed) << "\n"
        << "  replan_distance: " << number(o.replanDistance) << "\n"
        << "  time_limit: " << number(o.timeLimit) << "\n"
        << "  discovery_margin: " << number(o.discoveryMargin) << "\n"
        << "  initial_known_radius: " << number(o.initialKnownRadius) << "\n"
        << "  control_period: " << number(o.controlPeriod) << "\n"
        << "  sensor_period: " << number(o.sensorPeriod) << "\n"
        << "  max_in_flight_turn: " << number(yamlDegrees(o.maxInFlightTurn)) << "  # degrees\n"
        << "  max_in_flight_lateral_speed: " << number(o.maxInFlightLateralSpeed) << "\n"
        << "  max_failed_plans: " << o.maxFailedPlans << "\n"
        << "  planning_charge: " << number(o.planningCharge) << "\n"
        << "  position_noise: " << number(o.vehicle.positionNoise) << "\n"
        << "  velocity_noise: " << number(o.vehicle.velocityNoise) << "\n"
        << "  body_radius: " << number(o.vehicle.bodyRadius) << "\n"
        << "  integration_step: " << number(o.vehicle.integrationStep) << "\n";
}
