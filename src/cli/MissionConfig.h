#pragma once

#include <errt/mission/MissionOptions.h>

#include <string>

namespace errt::cli
{
    /**
     * @brief Apply a mission tuning to @p options: a planner preset ("greedy", "conservative") or a YAML file with
     * the planner's keys (see PlannerConfig.h) and an optional `mission:` section.
     *
     * `mission:` keys (strict, as the planner's): speed, replan_distance, time_limit, discovery_margin,
     * initial_known_radius, max_in_flight_turn (degrees), control_period, sensor_period, max_failed_plans,
     * planning_charge, position_noise, velocity_noise, body_radius, integration_step. Missing keys keep @p options'
     * values.
     * @throws CliError naming the file and the key.
     */
    void loadMissionTuning(const std::string &nameOrFile, MissionOptions &options);
}  // namespace errt::cli
