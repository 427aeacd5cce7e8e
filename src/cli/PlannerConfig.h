#pragma once

#include <errt/planners/ExplorationProblem.h>

#include <yaml-cpp/yaml.h>

#include <iosfwd>
#include <map>
#include <string>
#include <vector>

namespace errt::cli
{
    /** @brief The names of the built-in presets ("greedy", "conservative"), embedded at build time. */
    std::vector<std::string> plannerPresetNames();

    /**
     * @brief Apply the planner configuration in the YAML map @p node to @p parameters; @p source names it in
     * messages (a file name or "preset 'greedy'").
     *
     * Keys (the paper's Table I names): n_goal, r_s, theta_s (degrees), l_s, K_d, K_nu, K_a, Q_u and Q_du (a
     * list of 3 numbers or one number for all three), iter, g_res; practical ones: n_p, range, goal_radius,
     * interpolation_spacing, robot_radius, seed, pruning, local_box, local_box_half_extent (3 numbers or one),
     * min_goal_distance, planner (errt | rrtstar). Missing keys keep the values @p parameters already holds.
     *
     * Strict: an unknown key is an error naming it and @p source and suggesting the closest known key; a value of
     * the wrong type or out of range (ExplorationParameters::validate()) is an error naming the key. Top-level keys
     * listed in @p sections are allowed as well: their nodes are returned, unparsed, by name (a caller's own
     * section such as `mission:`).
     * @throws CliError
     */
    std::map<std::string, YAML::Node> parsePlannerConfig(const YAML::Node &node, const std::string &source,
                                                         ExplorationProblem::Parameters &parameters,
                                                         const std::vector<std::string> &sections = {});

    /**
     * @brief parsePlannerConfig() on a preset (@p nameOrFile is "greedy" or "conservative") or on the YAML file
     * @p nameOrFile.
     * @throws CliError for an unreadable file or invalid YAML (naming the file and line), and as parsePlannerConfig()
     */
    std::map<std::string, YAML::Node> loadPlannerConfig(const std::string &nameOrFile,
                                                        ExplorationProblem::Parameters &parameters,
                                                        const std::vector<std::string> &sections = {});

    /**
     * @brief Write @p parameters to @p out as the YAML keys parsePlannerConfig() reads, one per line: every key,
     * numbers in the shortest form that reads back exactly, theta_s in degrees. Parsing the text gives @p parameters
     * again. @p withSeed false leaves out the `seed` key (its value is then the caller's to state).
     */
    void writePlannerConfig(std::ostream &out, const ExplorationProblem::Parameters &parameters, bool withSeed = true);
}  // namespace errt::cli
