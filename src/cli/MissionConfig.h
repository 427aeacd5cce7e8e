#pragma once

#include <errt/mission/MissionOptions.h>

#include <iosfwd>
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

    /**
     * @brief Write @p options as a tuning file that loadMissionTuning() reads back to the same options: every
     * planner key (writePlannerConfig()), with `seed` the mission seed (a comment instead when it is outside the
     * key's range [1, 2^32 - 1]), and every `mission:` key. Options no key sets keep their defaults either way.
     */
    void writeMissionTuning(std::ostream &out, const MissionOptions &options);
}  // namespace errt::cli
