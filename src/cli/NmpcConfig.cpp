#include "NmpcConfig.h"

#include "CliError.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>
#include <vector>

namespace
{
    using errt::cli::CliError;

    std::string where(const std::string &source, const std::string &key, const YAML::Node &node)
    {
        std::ostringstream out;
        out << source;
        if (!node.Mark().is_null())
            out << ":" << node.Mark().line + 1;
        out << ": key '" << key << "'";
        return out.str();
    }

    double number(const std::string &source, const std::string &key, const YAML::Node &node)
    {
        if (!node.IsScalar())
            throw CliError(where(source, key, node) + ": expected a number");
        double value = 0.0;
        try
        {
            value = node.as<double>();
        }
        catch (const YAML::Exception &)
        {
            throw CliError(where(source, key, node) + ": expected a number, got '" + node.Scalar() + "'");
        }
        if (!std::isfinite(value))
            throw CliError(where(source, key, node) + ": expected a finite number, got '" + node.Scalar() + "'");
        return value;
    }

    long integer(const std::string &source, const std::string &key, const YAML::Node &node)
    {
        if (!node.IsScalar())
            throw CliError(where(source, key, node) + ": expected an integer");
        try
        {
            return node.as<long>();
        }
        catch (const YAML::Exception &)
        {
            throw CliError(where(source, key, node) + ": expected an integer, got '" + node.Scalar() + "'");
        }
    }

    bool boolean(const std::string &source, const std::string &key, const YAML::Node &node)
    {
        try
        {
            if (node.IsScalar())
                return node.as<bool>();
        }
        catch (const YAML::Exception &)
        {
        }
        throw CliError(where(source, key, node) + ": expected true or false");
    }

    Eigen::VectorXd vector(const std::string &source, const std::string &key, const YAML::Node &node, std::size_t size)
    {
        if (!node.IsSequence() || node.size() != size)
            throw CliError(where(source, key, node) + ": expected a list of " + std::to_string(size) + " numbers");
        Eigen::VectorXd v(static_cast<Eigen::Index>(size));
        for (std::size_t i = 0; i < size; ++i)
            v[static_cast<Eigen::Index>(i)] = number(source, key + "[" + std::to_string(i) + "]", node[i]);
        return v;
    }

    std::string choice(const std::string &source, const std::string &key, const YAML::Node &node,
                       const std::vector<std::string> &allowed)
    {
        if (node.IsScalar() && std::find(allowed.begin(), allowed.end(), node.Scalar()) != allowed.end())
            return node.Scalar();
        std::string list;
        for (const std::string &a : allowed)
            list += (list.empty() ? "" : ", ") + a;
        throw CliError(where(source, key, node) + ": expected one of " + list +
                       (node.IsScalar() ? ", got '" + node.Scalar() + "'" : ""));
    }

    using Handler = std::function<void(const YAML::Node &)>;

    void parseMap(const YAML::Node &node, const std::string &source, const std::string &prefix,
                  const std::map<std::string, Handler> &handlers)
    {
        if (!node.IsMap())
            throw CliError(source + ": " + (prefix.empty() ? "the configuration" : "'" + prefix + "'") +
                           " must be a map of keys to values");
        for (const auto &entry : node)
        {
            const std::string key = entry.first.as<std::string>();
            const auto it = handlers.find(key);
            if (it == handlers.end())
            {
                std::string known;
                for (const auto &[name, handler] : handlers)
                    known += (known.empty() ? "" : ", ") + name;
                throw CliError(where(source, prefix + key, entry.first) + " is unknown (known keys: " + known + ")");
            }
            it->second(entry.second);
        }
    }
}  // namespace

errt::cli::NmpcConfig errt::cli::parseNmpcConfig(const YAML::Node &node, const std::string &source)
{
    NmpcConfig config;
    NmpcOptions &o = config.options;
    UavModel::Parameters &m = config.model;
    const std::string &s = source;

    std::map<std::string, Handler> solver{
        {"tolerance", [&](const YAML::Node &n) { o.tolerance = number(s, "solver.tolerance", n); }},
        {"acceptable_tolerance",
         [&](const YAML::Node &n) { o.acceptableTolerance = number(s, "solver.acceptable_tolerance", n); }},
        {"constraint_tolerance",
         [&](const YAML::Node &n) { o.constraintTolerance = number(s, "solver.constraint_tolerance", n); }},
        {"max_iterations",
         [&](const YAML::Node &n) {
             const long v = integer(s, "solver.max_iterations", n);
             if (v < 1)
                 throw CliError(where(s, "solver.max_iterations", n) + ": must be >= 1, got " + std::to_string(v));
             o.maxIterations = static_cast<unsigned int>(v);
         }},
        {"hessian",
         [&](const YAML::Node &n) {
             const std::string v = choice(s, "solver.hessian", n, {"exact", "gauss-newton", "limited-memory"});
             o.hessian = v == "exact"          ? NmpcOptions::Hessian::Exact
                         : v == "gauss-newton" ? NmpcOptions::Hessian::GaussNewton
                                               : NmpcOptions::Hessian::LimitedMemory;
         }},
        {"formulation",
         [&](const YAML::Node &n) {
             const std::string v = choice(s, "solver.formulation", n, {"multiple-shooting", "single-shooting"});
             o.formulation = v == "multiple-shooting" ? NmpcOptions::Formulation::MultipleShooting
                                                      : NmpcOptions::Formulation::SingleShooting;
         }},
        {"initial_guess",
         [&](const YAML::Node &n) {
             const std::string v = choice(s, "solver.initial_guess", n, {"reference", "previous"});
             o.initialGuess =
                 v == "reference" ? NmpcOptions::InitialGuess::Reference : NmpcOptions::InitialGuess::Previous;
         }},
        {"initial_barrier", [&](const YAML::Node &n) { o.initialBarrier = number(s, "solver.initial_barrier", n); }},
        {"warm_start_barrier",
         [&](const YAML::Node &n) { o.warmStartBarrier = number(s, "solver.warm_start_barrier", n); }},
        {"warm_start_multipliers",
         [&](const YAML::Node &n) { o.warmStartMultipliers = boolean(s, "solver.warm_start_multipliers", n); }},
        {"mu_strategy",
         [&](const YAML::Node &n) {
             o.adaptiveBarrier = choice(s, "solver.mu_strategy", n, {"monotone", "adaptive"}) == "adaptive";
         }},
        {"print_level",
         [&](const YAML::Node &n) { o.printLevel = static_cast<int>(integer(s, "solver.print_level", n)); }},
        {"ipopt",
         [&](const YAML::Node &n) {
             if (!n.IsMap())
                 throw CliError(where(s, "solver.ipopt", n) + ": expected a map of Ipopt option names to values");
             for (const auto &entry : n)
             {
                 const std::string name = entry.first.as<std::string>();
                 if (!entry.second.IsScalar())
                     throw CliError(where(s, "solver.ipopt." + name, entry.second) + ": expected a single value");
                 o.ipoptOptions[name] = entry.second.Scalar();
             }
         }},
    };

    std::map<std::string, Handler> top{
        {"n_p",
         [&](const YAML::Node &n) {
             const long v = integer(s, "n_p", n);
             if (v < 1)
                 throw CliError(where(s, "n_p", n) + ": the horizon must be >= 1, got " + std::to_string(v));
             o.horizon = static_cast<unsigned int>(v);
         }},
        {"Ts", [&](const YAML::Node &n) { o.sampleTime = number(s, "Ts", n); }},
        {"Q_x", [&](const YAML::Node &n) { o.stateWeights = vector(s, "Q_x", n, 8); }},
        {"Q_u", [&](const YAML::Node &n) { o.inputWeights = vector(s, "Q_u", n, 3); }},
        {"Q_du", [&](const YAML::Node &n) { o.inputRateWeights = vector(s, "Q_du", n, 3); }},
        {"u_ref", [&](const YAML::Node &n) { o.inputReference = vector(s, "u_ref", n, 3); }},
        {"u_prev", [&](const YAML::Node &n) { o.previousInput = vector(s, "u_prev", n, 3); }},
        {"u_min", [&](const YAML::Node &n) { o.inputLowerBounds = vector(s, "u_min", n, 3); }},
        {"u_max", [&](const YAML::Node &n) { o.inputUpperBounds = vector(s, "u_max", n, 3); }},
        {"g", [&](const YAML::Node &n) { m.gravity = number(s, "g", n); }},
        {"A", [&](const YAML::Node &n) { m.drag = vector(s, "A", n, 3); }},
        {"tau_phi", [&](const YAML::Node &n) { m.tauPhi = number(s, "tau_phi", n); }},
        {"tau_theta", [&](const YAML::Node &n) { m.tauTheta = number(s, "tau_theta", n); }},
        {"K_phi", [&](const YAML::Node &n) { m.gainPhi = number(s, "K_phi", n); }},
        {"K_theta", [&](const YAML::Node &n) { m.gainTheta = number(s, "K_theta", n); }},
        {"solver", [&](const YAML::Node &n) { parseMap(n, s, "solver.", solver); }},
    };

    if (node.IsNull())
        return config;  // an empty file: all defaults
    parseMap(node, s, "", top);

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
    YAML::Node node;
    try
    {
        node = YAML::LoadFile(path);
    }
    catch (const YAML::BadFile &)
    {
        throw CliError("cannot read config file '" + path + "'");
    }
    catch (const YAML::Exception &e)
    {
        throw CliError(path + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
    }
    return parseNmpcConfig(node, path);
}
