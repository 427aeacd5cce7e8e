// `errt plan`: one exploration planning call (ERRT or stock RRT*) on a known map.

#include "CliError.h"
#include "Commands.h"
#include "PlannerOptions.h"
#include "world/OcTreeFile.h"

#include <errt/Exception.h>
#include <errt/planners/ExplorationProblem.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace
{
    struct PlanArgs
    {
        std::string map;
        std::vector<double> start;
        std::vector<double> bounds;
        errt::cli::PlannerOptions plannerOptions;  // --config, --goals, --iterations, --seed
        std::string planner{"errt"};
        bool json{false};
        const CLI::Option *plannerOption{nullptr};  // given, it overrides the configuration file's planner
    };

    nlohmann::json number(double v)
    {
        return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
    }

    nlohmann::json point(const Eigen::Vector3d &p)
    {
        return nlohmann::json::array({p.x(), p.y(), p.z()});
    }

    errt::Bounds mapBounds(const octomap::OcTree &tree, const std::vector<double> &given)
    {
        errt::Bounds b;
        if (!given.empty())
        {
            b.min = Eigen::Vector3d(given[0], given[1], given[2]);
            b.max = Eigen::Vector3d(given[3], given[4], given[5]);
            errt::cli::require(b.isValid(), "--bounds: max must exceed min on every axis, all finite");
            return b;
        }
        double x0, y0, z0, x1, y1, z1;
        tree.getMetricMin(x0, y0, z0);
        tree.getMetricMax(x1, y1, z1);
        b.min = Eigen::Vector3d(x0, y0, z0);
        b.max = Eigen::Vector3d(x1, y1, z1);
        return b;
    }

    void run(const PlanArgs &args)
    {
        std::shared_ptr<const octomap::OcTree> tree;
        try
        {
            // Validated reading; unknown voxels stay unknown (World::load would fill them as solid).
            tree = errt::detail::readOcTreeFile(args.map).tree;
        }
        catch (const errt::Exception &e)
        {
            throw errt::cli::CliError(std::string("--map: ") + e.what());
        }
        const errt::Bounds bounds = mapBounds(*tree, args.bounds);
        const Eigen::Vector3d start(args.start[0], args.start[1], args.start[2]);
        errt::cli::require(start.allFinite(), "--start: coordinates must be finite");
        if (!bounds.contains(start))
        {
            std::ostringstream out;
            out << "--start (" << start.x() << ", " << start.y() << ", " << start.z() << ") is outside the map bounds ["
                << bounds.min.x() << ", " << bounds.max.x() << "] x [" << bounds.min.y() << ", " << bounds.max.y()
                << "] x [" << bounds.min.z() << ", " << bounds.max.z() << "]";
            throw errt::cli::CliError(out.str());
        }

        errt::ExplorationProblem::Parameters p = args.plannerOptions.parameters();
        if (args.plannerOptions.config().empty() || args.plannerOption->count() > 0)
            errt::plannerFromString(args.planner, p.planner);  // checked by the option
        const std::string invalid = p.validate();
        errt::cli::require(invalid.empty(), invalid);

        errt::ExplorationProblem problem;
        errt::ExplorationProblem::Result r;
        try
        {
            r = problem.solve(tree, bounds, errt::ExplorationProblem::uavState(start), p);
        }
        catch (const errt::Exception &e)  // a parameter that does not fit this map (g_res), bounds too large, ...
        {
            throw errt::cli::CliError(e.what());
        }
        if (r.outcome == errt::ExplorationProblem::Outcome::InvalidStart)
            throw errt::cli::CliError("--start: " + r.message);

        if (!args.json)
        {
            std::cout << errt::toString(r.outcome) << ": " << r.message << "\n"
                      << "goals " << r.goals.size() << ", time " << r.times.total << " s (goals " << r.times.goals
                      << ", tree " << r.times.tree << ", improve " << r.times.improve << ", gain " << r.times.gain
                      << ", nmpc " << r.times.nmpc << ", select " << r.times.select << "), NMPC solves " << r.nmpcSolves
                      << "\n";
            for (const Eigen::Vector3d &q : r.path)
                std::cout << q.x() << " " << q.y() << " " << q.z() << "\n";
            return;
        }
        nlohmann::json j;
        j["status"] = errt::toString(r.outcome);
        j["message"] = r.message;
        j["planner"] = errt::toString(p.planner);
        const std::string &config = args.plannerOptions.config();
        j["config"] = config.empty() ? nlohmann::json(nullptr) : nlohmann::json(config);
        j["parameters"] = {
            {"n_goal", p.nGoal},  {"r_s", p.rS},          {"theta_s_deg", p.thetaS * 180.0 / 3.14159265358979323846},
            {"K_d", p.kD},        {"K_nu", p.kNu},        {"K_a", p.kA},
            {"Q_u", point(p.qU)}, {"Q_du", point(p.qDu)}, {"iter", p.iter},
            {"n_p", p.nP},        {"seed", p.seed}};
        j["time_s"] = r.times.total;
        j["stages"] = {{"goals_s", r.times.goals}, {"tree_s", r.times.tree}, {"improve_s", r.times.improve},
                       {"gain_s", r.times.gain},   {"nmpc_s", r.times.nmpc}, {"select_s", r.times.select}};
        j["nmpc_solves"] = r.nmpcSolves;
        nlohmann::json candidates = nlohmann::json::array();
        for (std::size_t i = 0; i < r.candidates.size(); ++i)
        {
            const errt::Candidate &c = r.candidates[i];
            nlohmann::json k;
            k["goal"] = c.goal;
            k["goal_position"] = point(r.goals[c.goal]);
            k["reached"] = c.reached;
            k["length"] = c.reached ? number(c.length) : nlohmann::json(nullptr);
            if (i < r.evaluations.size())
            {
                const auto &e = r.evaluations[i];
                k["evaluation"] = errt::toString(e.state);
                k["info_gain"] = e.gainComputed ? nlohmann::json(e.gain) : nlohmann::json(nullptr);
                k["lower_bound"] = number(e.lowerBound);
                k["actuation"] = number(e.actuation);
                k["nmpc_status"] = e.nmpcStatus == errt::NmpcSummary::Status::NotSolved
                                       ? nlohmann::json(nullptr)
                                       : nlohmann::json(errt::NmpcSummary::statusName(e.nmpcStatus));
                k["cost"] = number(e.total);
            }
            nlohmann::json path = nlohmann::json::array();
            if (c.path)
                for (const ompl::base::State *s : c.path->getStates())
                {
                    const auto *v = s->as<ompl::base::RealVectorStateSpace::StateType>();
                    path.push_back(nlohmann::json::array({v->values[0], v->values[1], v->values[2]}));
                }
            k["path"] = path;
            candidates.push_back(k);
        }
        j["candidates"] = candidates;
        j["selected"] = r.selected >= 0 ? nlohmann::json(r.selected) : nlohmann::json(nullptr);
        // The plan of every planner (the baselines have no candidates): empty when nothing was selected.
        nlohmann::json plan = nlohmann::json::array();
        for (const Eigen::Vector3d &q : r.path)
            plan.push_back(point(q));
        j["path"] = plan;
        std::cout << j.dump(2) << std::endl;
    }
}  // namespace

void errt::cli::registerPlanCommand(CLI::App &app)
{
    auto args = std::make_shared<PlanArgs>();
    CLI::App *cmd = app.add_subcommand("plan", "Plan where to explore next on a known map (paper, Algorithm 3)");
    cmd->add_option("--map", args->map, "Known map: OctoMap .bt or .ot (absent voxels are unknown)")->required();
    cmd->add_option("--start", args->start, "Robot position X Y Z (at rest)")->expected(3)->required();
    cmd->add_option("--bounds", args->bounds, "XMIN YMIN ZMIN XMAX YMAX ZMAX (default: the map's extent)")->expected(6);
    args->plannerOptions.add(*cmd, "iter: tree iterations of errt, rrtstar and frontier (nbvp has its own budget)",
                             "Random seed (>= 1)");
    args->plannerOption =
        cmd->add_option("--planner", args->planner,
                        "errt, rrtstar (OMPL's RRT* toward the same goals), nbvp (next-best view: its first edge) or "
                        "frontier (best frontier goal, planned with RRT*)")
            ->capture_default_str()
            ->check(CLI::IsMember({"errt", "rrtstar", "nbvp", "frontier"}));
    cmd->add_flag("--json", args->json, "Print machine-readable JSON");
    cmd->callback([args] { run(*args); });
}
