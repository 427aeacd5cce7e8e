#include "NmpcConfig.h"

#include "CliError.h"
#include "YamlFields.h"

#include <yaml-cpp/yaml.h>

#include <limits>

namespace
{
    using errt::cli::CliError;
    using errt::cli::yamlBoolean;
    using errt::cli::yamlChoice;
    using errt::cli::yamlInteger;
    using errt::cli::yamlNumber;
    using errt::cli::yamlRequireValue;
    using errt::cli::yamlVector;
    using errt::cli::yamlWhere;

    /** A positive integer that fits an unsigned int, else CliError naming @p key. */
    unsigned int positive(const std::string &source, const std::string &key, const YAML::Node &node)
    {
        return static_cast<unsigned int>(yamlInteger(source, key, node, std::numeric_limits<unsigned int>::max(), 1));
    }
}  // namespace

errt::cli::NmpcConfig errt::cli::parseNmpcConfig(const YAML::Node &node, const std::string &source)
{
    NmpcConfig config;
    NmpcOptions &o = config.options;
    UavModel::Parameters &m = config.model;
    const std::string &s = source;

    const errt::cli::YamlHandlers solver{
        {"tolerance", [&](const YAML::Node &n) { o.tolerance = yamlNumber(s, "solver.tolerance", n); }},
        {"acceptable_tolerance",
         [&](const YAML::Node &n) { o.acceptableTolerance = yamlNumber(s, "solver.acceptable_tolerance", n); }},
        {"constraint_tolerance",
         [&](const YAML::Node &n) { o.constraintTolerance = yamlNumber(s, "solver.constraint_tolerance", n); }},
        {"max_iterations", [&](const YAML::Node &n) { o.maxIterations = positive(s, "solver.max_iterations", n); }},
        {"hessian",
         [&](const YAML::Node &n) {
             const std::string v = yamlChoice(s, "solver.hessian", n, {"exact", "gauss-newton", "limited-memory"});
             o.hessian = v == "exact"          ? NmpcOptions::Hessian::Exact
                         : v == "gauss-newton" ? NmpcOptions::Hessian::GaussNewton
                                               : NmpcOptions::Hessian::LimitedMemory;
         }},
        {"formulation",
         [&](const YAML::Node &n) {
             const std::string v = yamlChoice(s, "solver.formulation", n, {"multiple-shooting", "single-shooting"});
             o.formulation = v == "multiple-shooting" ? NmpcOptions::Formulation::MultipleShooting
                                                      : NmpcOptions::Formulation::SingleShooting;
         }},
        {"initial_guess",
         [&](const YAML::Node &n) {
             const std::string v = yamlChoice(s, "solver.initial_guess", n, {"reference", "previous"});
             o.initialGuess =
                 v == "reference" ? NmpcOptions::InitialGuess::Reference : NmpcOptions::InitialGuess::Previous;
         }},
        {"initial_barrier",
         [&](const YAML::Node &n) { o.initialBarrier = yamlNumber(s, "solver.initial_barrier", n); }},
        {"warm_start_barrier",
         [&](const YAML::Node &n) { o.warmStartBarrier = yamlNumber(s, "solver.warm_start_barrier", n); }},
        {"warm_start_multipliers",
         [&](const YAML::Node &n) { o.warmStartMultipliers = yamlBoolean(s, "solver.warm_start_multipliers", n); }},
        {"mu_strategy",
         [&](const YAML::Node &n) {
             o.adaptiveBarrier = yamlChoice(s, "solver.mu_strategy", n, {"monotone", "adaptive"}) == "adaptive";
         }},
        {"print_level",
         [&](const YAML::Node &n) { o.printLevel = static_cast<int>(yamlInteger(s, "solver.print_level", n, 12)); }},
        {"linear_solver",
         [&](const YAML::Node &n) {
             o.linearSolver = yamlChoice(s, "solver.linear_solver", n, {"frontal", "mumps"}) == "mumps"
                                  ? errt::NmpcOptions::LinearSolver::Mumps
                                  : errt::NmpcOptions::LinearSolver::Frontal;
         }},
        {"ipopt",
         [&](const YAML::Node &n) {
             if (!n.IsMap())
                 throw CliError(yamlWhere(s, "solver.ipopt", n) + ": expected a map of Ipopt option names to values");
             yamlRejectDuplicateKeys(n, s, "solver.ipopt");
             for (const auto &entry : n)
             {
                 const std::string name = errt::cli::yamlKey(s, entry.first);
                 const std::string key = "solver.ipopt." + name;
                 yamlRequireValue(s, key, entry.first, entry.second);
                 const std::string where = yamlWhere(s, key, entry.second);
                 if (!entry.second.IsScalar())
                     throw CliError(where + ": expected a single value");
                 if (name == "mu_init" || name == "warm_start_init_point")
                     throw CliError(where +
                                    ": set at every solve; use solver.initial_barrier, solver.warm_start_barrier "
                                    "or solver.warm_start_multipliers");
                 if (name == "linear_solver")
                     throw CliError(where + ": use solver.linear_solver (frontal or mumps)");
                 o.ipoptOptions[name] = entry.second.Scalar();
                 config.ipoptOptionWhere[name] = where;
             }
         }},
    };

    const errt::cli::YamlHandlers top{
        {"n_p", [&](const YAML::Node &n) { o.horizon = positive(s, "n_p", n); }},
        {"Ts", [&](const YAML::Node &n) { o.sampleTime = yamlNumber(s, "Ts", n); }},
        {"Q_x", [&](const YAML::Node &n) { o.stateWeights = yamlVector(s, "Q_x", n, 8); }},
        {"Q_u", [&](const YAML::Node &n) { o.inputWeights = yamlVector(s, "Q_u", n, 3); }},
        {"Q_du", [&](const YAML::Node &n) { o.inputRateWeights = yamlVector(s, "Q_du", n, 3); }},
        {"u_ref", [&](const YAML::Node &n) { o.inputReference = yamlVector(s, "u_ref", n, 3); }},
        {"u_prev", [&](const YAML::Node &n) { o.previousInput = yamlVector(s, "u_prev", n, 3); }},
        {"u_min", [&](const YAML::Node &n) { o.inputLowerBounds = yamlVector(s, "u_min", n, 3); }},
        {"u_max", [&](const YAML::Node &n) { o.inputUpperBounds = yamlVector(s, "u_max", n, 3); }},
        {"g", [&](const YAML::Node &n) { m.gravity = yamlNumber(s, "g", n); }},
        {"A", [&](const YAML::Node &n) { m.drag = yamlVector(s, "A", n, 3); }},
        {"tau_phi", [&](const YAML::Node &n) { m.tauPhi = yamlNumber(s, "tau_phi", n); }},
        {"tau_theta", [&](const YAML::Node &n) { m.tauTheta = yamlNumber(s, "tau_theta", n); }},
        {"K_phi", [&](const YAML::Node &n) { m.gainPhi = yamlNumber(s, "K_phi", n); }},
        {"K_theta", [&](const YAML::Node &n) { m.gainTheta = yamlNumber(s, "K_theta", n); }},
        {"solver", [&](const YAML::Node &n) { yamlParseMap(n, s, "solver", solver); }},
    };

    if (node.IsNull())
        return config;                           // an empty file: all defaults
    yamlParseMap(node, s, "", top, {"solver"});  // an empty `solver:` keeps the solver's defaults

    std::string error;
    if (!m.isValid(&error))
        throw CliError(s + ": " + error);
    const UavModel model(m);
    if (!o.isValid(model, &error))
        throw CliError(s + ": " + error);
    return config;
}

errt::cli::NmpcConfig errt::cli::loadNmpcConfig(const std::string &path)
{
    return parseNmpcConfig(yamlLoadFile(path), path);
}
