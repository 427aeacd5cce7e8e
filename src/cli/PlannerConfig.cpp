#include "PlannerConfig.h"

#include "CliError.h"
#include "PlannerPresets.h"
#include "YamlFields.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <limits>
#include <ostream>
#include <sstream>

namespace
{
    using errt::cli::CliError;
    using Parameters = errt::ExplorationProblem::Parameters;

    using Handler = std::function<void(const YAML::Node &)>;
}  // namespace

std::vector<std::string> errt::cli::plannerPresetNames()
{
    return {"greedy", "conservative"};
}

std::map<std::string, YAML::Node> errt::cli::parsePlannerConfig(const YAML::Node &node, const std::string &source,
                                                                ExplorationProblem::Parameters &parameters,
                                                                const std::vector<std::string> &sections)
{
    const std::string initial = parameters.validate();
    if (!initial.empty())
        throw CliError(source + ": the parameters before the configuration are invalid: " + initial);

    const std::string &s = source;
    Parameters p = parameters;
    // Each handler sets one member; the key's value is then checked by the whole validate() (the other members
    // are valid, so a failure is this key's).
    std::map<std::string, Handler> handlers{
        {"n_goal", [&](const YAML::Node &n) { p.nGoal = yamlInteger(s, "n_goal", n, 1u << 30, 1); }},
        {"r_s", [&](const YAML::Node &n) { p.rS = yamlNumber(s, "r_s", n); }},
        {"theta_s", [&](const YAML::Node &n) { p.thetaS = yamlRadians(yamlNumber(s, "theta_s", n)); }},
        {"l_s", [&](const YAML::Node &n) { p.lS = yamlNumber(s, "l_s", n); }},
        {"K_d", [&](const YAML::Node &n) { p.kD = yamlNumber(s, "K_d", n); }},
        {"K_nu", [&](const YAML::Node &n) { p.kNu = yamlNumber(s, "K_nu", n); }},
        {"K_a", [&](const YAML::Node &n) { p.kA = yamlNumber(s, "K_a", n); }},
        {"Q_u", [&](const YAML::Node &n) { p.qU = yamlVector3(s, "Q_u", n); }},
        {"Q_du", [&](const YAML::Node &n) { p.qDu = yamlVector3(s, "Q_du", n); }},
        {"iter",
         [&](const YAML::Node &n) {
             p.iter = static_cast<unsigned int>(yamlInteger(s, "iter", n, std::numeric_limits<unsigned int>::max(), 1));
         }},
        {"g_res", [&](const YAML::Node &n) { p.gRes = yamlNumber(s, "g_res", n); }},
        {"n_p",
         [&](const YAML::Node &n) {
             p.nP = static_cast<unsigned int>(yamlInteger(s, "n_p", n, std::numeric_limits<unsigned int>::max(), 1));
         }},
        {"range", [&](const YAML::Node &n) { p.range = yamlNumber(s, "range", n); }},
        {"goal_radius", [&](const YAML::Node &n) { p.goalRadius = yamlNumber(s, "goal_radius", n); }},
        {"interpolation_spacing",
         [&](const YAML::Node &n) { p.interpolationSpacing = yamlNumber(s, "interpolation_spacing", n); }},
        {"robot_radius", [&](const YAML::Node &n) { p.robotRadius = yamlNumber(s, "robot_radius", n); }},
        {"seed", [&](const YAML::Node &n) { p.seed = yamlInteger(s, "seed", n, 0xffffffffULL, 1); }},
        {"pruning", [&](const YAML::Node &n) { p.pruning = yamlBoolean(s, "pruning", n); }},
        {"local_box", [&](const YAML::Node &n) { p.localBox = yamlBoolean(s, "local_box", n); }},
        {"local_box_half_extent",
         [&](const YAML::Node &n) { p.localBoxHalfExtent = yamlVector3(s, "local_box_half_extent", n); }},
        {"min_goal_distance", [&](const YAML::Node &n) { p.minGoalDistance = yamlNumber(s, "min_goal_distance", n); }},
        {"planner",
         [&](const YAML::Node &n) {
             const std::string v = n.IsScalar() ? n.Scalar() : "";
             if (!plannerFromString(v, p.planner))
                 throw CliError(yamlWhere(s, "planner", n) + ": expected errt, rrtstar, nbvp or frontier" +
                                (n.IsScalar() ? ", got '" + v + "'" : ""));
         }},
    };

    std::map<std::string, YAML::Node> found;
    if (node.IsNull())
        return found;  // an empty file: nothing changes
    if (!node.IsMap())
        throw CliError(source + ": the configuration must be a map of keys to values");
    yamlRejectDuplicateKeys(node, source, "");
    for (const auto &entry : node)
    {
        const std::string key = yamlKey(source, entry.first);
        if (std::find(sections.begin(), sections.end(), key) != sections.end())
        {
            found[key] = entry.second;
            continue;
        }
        const auto it = handlers.find(key);
        if (it == handlers.end())
        {
            std::vector<std::string> known;
            for (const auto &h : handlers)
                known.push_back(h.first);
            known.insert(known.end(), sections.begin(), sections.end());
            throw CliError(yamlUnknownKey(source, key, entry.first, known));
        }
        yamlRequireValue(source, key, entry.first, entry.second);
        it->second(entry.second);
        const std::string error = p.validate();
        if (!error.empty())
            throw CliError(yamlWhere(source, key, entry.second) + ": " + error +
                           (key == "theta_s" ? " (the file gives theta_s in degrees: " + entry.second.Scalar() +
                                                   " deg; accepted: [0.573, 179.9] deg)"
                                             : ""));
    }
    parameters = p;
    return found;
}

std::map<std::string, YAML::Node> errt::cli::loadPlannerConfig(const std::string &nameOrFile,
                                                               ExplorationProblem::Parameters &parameters,
                                                               const std::vector<std::string> &sections)
{
    const std::map<std::string, const char *> presets{{"greedy", presets::kGreedy},
                                                      {"conservative", presets::kConservative}};
    const auto preset = presets.find(nameOrFile);
    if (preset != presets.end())
        return parsePlannerConfig(YAML::Load(preset->second), "preset '" + nameOrFile + "'", parameters, sections);
    return parsePlannerConfig(yamlLoadFile(nameOrFile, " (and it is not a preset: greedy, conservative)"), nameOrFile,
                              parameters, sections);
}

void errt::cli::writePlannerConfig(std::ostream &out, const ExplorationProblem::Parameters &parameters, bool withSeed)
{
    const auto number = [](double v) { return yamlNumberText(v); };
    const auto vector = [&](const Eigen::Vector3d &v) {
        return "[" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + "]";
    };
    const auto boolean = [](bool b) { return b ? "true" : "false"; };
    const Parameters &p = parameters;
    out << "n_goal: " << p.nGoal << "\n"
        << "r_s: " << number(p.rS) << "\n"
        << "theta_s: " << number(yamlDegrees(p.thetaS)) << "  # degrees\n"
        << "l_s: " << number(p.lS) << "\n"
        << "K_d: " << number(p.kD) << "\n"
        << "K_nu: " << number(p.kNu) << "\n"
        << "K_a: " << number(p.kA) << "\n"
        << "Q_u: " << vector(p.qU) << "\n"
        << "Q_du: " << vector(p.qDu) << "\n"
        << "iter: " << p.iter << "\n"
        << "g_res: " << number(p.gRes) << "\n"
        << "n_p: " << p.nP << "\n"
        << "range: " << number(p.range) << "\n"
        << "goal_radius: " << number(p.goalRadius) << "\n"
        << "interpolation_spacing: " << number(p.interpolationSpacing) << "\n"
        << "robot_radius: " << number(p.robotRadius) << "\n";
    if (withSeed)
        out << "seed: " << p.seed << "\n";
    out << "pruning: " << boolean(p.pruning) << "\n"
        << "local_box: " << boolean(p.localBox) << "\n"
        << "local_box_half_extent: " << vector(p.localBoxHalfExtent) << "\n"
        << "min_goal_distance: " << number(p.minGoalDistance) << "\n"
        << "planner: " << toString(p.planner) << "\n";
}
