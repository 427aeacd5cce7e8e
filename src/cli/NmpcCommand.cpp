// `errt nmpc`: the NMPC actuation cost J_a (paper eq. 10) of a path given as CSV.

#include "CliError.h"
#include "Commands.h"
#include "NmpcConfig.h"
#include "TextFile.h"

#include <errt/Exception.h>
#include <errt/nmpc/IpoptOptionError.h>
#include <errt/nmpc/NmpcSolver.h>
#include <errt/nmpc/UavModel.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace
{
    struct NmpcArgs
    {
        std::string path;
        std::string config;
        std::vector<double> state;
        bool json{false};
    };

    std::string trim(const std::string &s)
    {
        const auto begin = std::find_if_not(s.begin(), s.end(), [](unsigned char c) { return std::isspace(c); });
        const auto end = std::find_if_not(s.rbegin(), s.rend(), [](unsigned char c) { return std::isspace(c); });
        return begin < end.base() ? std::string(begin, end.base()) : std::string();
    }

    std::vector<std::string> split(const std::string &line)
    {
        std::vector<std::string> fields;
        std::stringstream in(line);
        std::string field;
        while (std::getline(in, field, ','))
            fields.push_back(trim(field));
        if (!line.empty() && line.back() == ',')
            fields.emplace_back();
        return fields;
    }

    /** Read a CSV with header x,y,z; blank lines and lines starting with '#' are skipped. */
    std::vector<Eigen::Vector3d> readPath(const std::string &file)
    {
        std::istringstream in(errt::cli::readTextFile(file, "a path"));
        std::vector<Eigen::Vector3d> path;
        std::string line;
        int lineNumber = 0;
        bool header = false;
        while (std::getline(in, line))
        {
            ++lineNumber;
            if (!line.empty() && line.back() == '\r')
                line.pop_back();
            const std::string text = trim(line);
            if (text.empty() || text[0] == '#')
                continue;
            const std::vector<std::string> fields = split(text);
            const std::string at = file + ":" + std::to_string(lineNumber) + ": ";
            if (!header)
            {
                errt::cli::require(fields == std::vector<std::string>{"x", "y", "z"},
                                   at + "expected the header 'x,y,z', got '" + text + "'");
                header = true;
                continue;
            }
            errt::cli::require(fields.size() == 3, at + "expected 3 comma-separated numbers, got " +
                                                       std::to_string(fields.size()) + " fields");
            Eigen::Vector3d p;
            for (int i = 0; i < 3; ++i)
            {
                const std::string &f = fields[static_cast<std::size_t>(i)];
                char *end = nullptr;
                p[i] = std::strtod(f.c_str(), &end);
                errt::cli::require(!f.empty() && end == f.c_str() + f.size() && std::isfinite(p[i]),
                                   at + "'" + f + "' is not a finite number");
            }
            path.push_back(p);
        }
        errt::cli::require(header, file + ": empty file (expected the header 'x,y,z' and at least one point)");
        errt::cli::require(!path.empty(), file + ": the path has no points (line " + std::to_string(lineNumber) +
                                              " is the last line)");
        return path;
    }

    nlohmann::json rows(const std::vector<Eigen::VectorXd> &vectors)
    {
        nlohmann::json out = nlohmann::json::array();
        for (const Eigen::VectorXd &v : vectors)
            out.push_back(std::vector<double>(v.data(), v.data() + v.size()));
        return out;
    }

    void run(const NmpcArgs &args)
    {
        errt::cli::NmpcConfig config;
        if (!args.config.empty())
            try
            {
                config = errt::cli::loadNmpcConfig(args.config);
            }
            catch (const errt::cli::CliError &e)
            {
                throw errt::cli::CliError(std::string("--config: ") + e.what());
            }
        // Ipopt prints its log on stdout, where it would break the JSON.
        errt::cli::require(!args.json || config.options.printLevel == 0,
                           "--json: solver.print_level " + std::to_string(config.options.printLevel) +
                               " prints Ipopt's log on stdout, into the JSON; use print_level 0 with --json");
        if (args.json)
            for (const auto &[name, value] : config.options.ipoptOptions)
                errt::cli::require(name.rfind("print_", 0) != 0 && name != "file_print_level",
                                   "--json: solver.ipopt." + name + " (" + value +
                                       ") is an Ipopt output option, whose output goes to stdout, into the JSON; "
                                       "leave it out with --json");
        const std::vector<Eigen::Vector3d> path = readPath(args.path);

        try
        {
            auto model = std::make_shared<errt::UavModel>(config.model);
            Eigen::VectorXd x0 = model->restState(path.front());
            if (!args.state.empty())
            {
                x0 = Eigen::Map<const Eigen::VectorXd>(args.state.data(), static_cast<Eigen::Index>(args.state.size()));
                errt::cli::require(x0.allFinite(), "--state: all 8 entries must be finite numbers");
            }
            // An Ipopt option of the file that Ipopt does not know, or whose value it refuses, names its line.
            std::unique_ptr<errt::NmpcSolver> made;
            try
            {
                made = std::make_unique<errt::NmpcSolver>(model, config.options);
            }
            catch (const errt::IpoptOptionError &e)
            {
                const auto where = config.ipoptOptionWhere.find(e.option());
                if (where == config.ipoptOptionWhere.end())
                    throw;
                throw errt::cli::CliError("--config: " + where->second + ": " + e.what());
            }
            errt::NmpcSolver &solver = *made;
            const errt::NmpcSummary summary = solver.solve(path, x0);

            if (args.json)
            {
                nlohmann::json j;
                j["status"] = errt::NmpcSummary::statusName(summary.status);
                j["message"] = summary.message;
                j["actuation"] = summary.actuationCost;
                j["cost"] = summary.cost;
                j["iterations"] = summary.iterations;
                j["time_s"] = summary.solveTime;
                j["constraint_violation"] = summary.constraintViolation;
                j["n_p"] = config.options.horizon;
                j["Ts"] = config.options.sampleTime;
                j["inputs"] = rows(summary.inputs);
                j["states"] = rows(summary.states);
                std::cout << j.dump(2) << std::endl;
                return;
            }

            const unsigned int n = config.options.horizon;
            double worst = 0.0;
            for (unsigned int j = 0; j < n; ++j)
                worst = std::max(
                    worst, (summary.states[j].head<3>() - path[std::min<std::size_t>(j, path.size() - 1)]).norm());
            const Eigen::VectorXd &u0 = summary.inputs.front();
            // Streams, not a fixed buffer: a path at 1e300 m cut the lines short.
            std::ostringstream text;
            text << summary.briefReport() << "\n"
                 << "path: " << path.size() << " points ("
                 << (path.size() >= n ? "first n_p used" : "last point repeated") << "), Ts " << std::setprecision(3)
                 << config.options.sampleTime << " s; start (" << std::fixed << x0[0] << ", " << x0[1] << ", " << x0[2]
                 << ")\n"
                 << std::setprecision(4) << "first input: T " << u0[0] << ", phi_ref " << u0[1] << ", theta_ref "
                 << u0[2] << "\n"
                 << std::setprecision(3) << "largest predicted position error over the horizon: " << worst << " m\n";
            std::cout << text.str();
            std::cout << "actuation J_a = " << summary.actuationCost << " (" << (summary.succeeded() ? "" : "NOT ")
                      << "converged)" << std::endl;
        }
        catch (const errt::Exception &e)
        {
            throw errt::cli::CliError(e.what());
        }
    }
}  // namespace

void errt::cli::registerNmpcCommand(CLI::App &app)
{
    auto args = std::make_shared<NmpcArgs>();
    CLI::App *cmd = app.add_subcommand(
        "nmpc", "Solve the NMPC along a path and print its actuation cost J_a (paper eq. 10); see docs/nmpc.md");
    cmd->add_option("--path", args->path, "CSV file with header x,y,z: the path, points Ts apart in time")->required();
    cmd->add_option("--config", args->config,
                    "YAML file: n_p, Ts, Q_x, Q_u, Q_du, u_ref, u_prev, u_min, u_max, model constants (g, A, "
                    "tau_phi, tau_theta, K_phi, K_theta) and a solver map");
    cmd->add_option("--state", args->state,
                    "Measured state x y z vx vy vz phi theta (default: hovering at the first path point)")
        ->expected(8);
    cmd->add_flag("--json", args->json, "Print machine-readable JSON");
    cmd->callback([args] { run(*args); });
}
