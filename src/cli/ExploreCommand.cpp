// `errt explore`: an exploration mission in simulation, with its results and pictures.

#include "common/MessageText.h"
#include "CliError.h"
#include "Commands.h"
#include "IntegerOption.h"
#include "MissionOutputs.h"
#include "MissionConfig.h"
#include "OutputFiles.h"
#include "StopSignal.h"
#include "WorldSource.h"

#include <errt/Exception.h>
#include <errt/mission/DiscoverableSpace.h>
#include <errt/mission/ExplorationMission.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

using errt::detail::numberText;

namespace
{
    struct ExploreArgs
    {
        std::string world{"cave"};
        std::vector<double> start;
        double resolution{0.0};
        std::uint64_t seed{1};
        std::string tuning{"greedy"};
        double timeLimit{1200.0};
        std::string planner{"errt"};
        std::string out;
        double planningCharge{-1.0};
        bool noPlots{false};
        bool quiet{false};
        // Given on the command line (they win over the tuning file's values).
        CLI::Option *timeLimitOption{nullptr};
        CLI::Option *plannerOption{nullptr};
        CLI::Option *planningChargeOption{nullptr};
        CLI::Option *seedOption{nullptr};
    };

    std::string defaultOut(const ExploreArgs &args, const errt::MissionOptions &options)
    {
        std::string name = args.world;
        const auto slash = name.find_last_of('/');
        if (slash != std::string::npos)
            name = name.substr(slash + 1);
        const auto dot = name.find_last_of('.');
        if (dot != std::string::npos && dot > 0)
            name = name.substr(0, dot);
        return "results/explore-" + name + "-" + args.tuning.substr(args.tuning.find_last_of('/') + 1) + "-" +
               errt::toString(options.planner.planner) + "-seed" + std::to_string(options.seed);
    }

    bool given(const CLI::Option *option)
    {
        return option != nullptr && option->count() > 0;
    }

    /** The mission's files in @p out (summary.json with what the mission ran with). */
    void writeOutputs(const ExploreArgs &args, const errt::World &world, const errt::MissionOptions &options,
                      const errt::ExplorationMission &mission, const errt::MissionSummary &summary,
                      const std::string &out)
    {
        nlohmann::json extra;
        extra["world"] = args.world;
        extra["world_description"] = world.description();
        extra["resolution_m"] = world.resolution();
        extra["start"] = {mission.start().x(), mission.start().y(), mission.start().z()};
        extra["planner"] = errt::toString(options.planner.planner);
        extra["tuning"] = args.tuning;
        extra["seed"] = options.seed;
        extra["time_limit_s"] = options.timeLimit;
        // null: each call's measured planning time is charged.
        extra["planning_charge_s"] =
            options.planningCharge >= 0.0 ? nlohmann::json(options.planningCharge) : nlohmann::json(nullptr);
        errt::cli::writeMissionOutputs(out, mission, summary, extra);
    }

    void explore(const ExploreArgs &args)
    {
        // NaN passes CLI::NonNegativeNumber, and its message prints DBL_MAX in full: checked here instead.
        errt::cli::require(
            std::isfinite(args.resolution) && args.resolution >= 0.0,
            "--resolution: " + numberText(args.resolution) + " must be a finite number >= 0 (0: the world's own)");
        std::optional<Eigen::Vector3d> start;
        if (!args.start.empty())
            start = Eigen::Vector3d(args.start[0], args.start[1], args.start[2]);
        const errt::World world = errt::cli::loadWorld(args.world, args.resolution, start);
        errt::cli::require(start || world.start(),
                           "--world " + args.world + " has no start of its own: give one with --start X Y Z");

        errt::MissionOptions options;
        try
        {
            errt::cli::loadMissionTuning(args.tuning, options);
        }
        catch (const errt::cli::CliError &e)
        {
            throw errt::cli::CliError(std::string("--tuning: ") + e.what());
        }
        // The flags win over the tuning file; what the file sets and no flag overrides is kept.
        if (given(args.plannerOption))
            errt::cli::require(errt::plannerFromString(args.planner, options.planner.planner) &&
                                   options.planner.planner != errt::ExplorationPlanner::RRTstar,
                               "--planner: expected errt, nbvp or frontier, got '" + args.planner + "'");
        else
            errt::cli::require(
                options.planner.planner != errt::ExplorationPlanner::RRTstar,
                "--tuning " + args.tuning + ": planner 'rrtstar' cannot fly a mission (errt, nbvp or frontier can)");
        // The mission's seed: --seed, else the tuning file's `seed` (the planner's calls derive theirs from it).
        options.seed = given(args.seedOption) ? args.seed : options.planner.seed;
        std::string error = options.validate();
        errt::cli::require(error.empty(), "--tuning " + args.tuning + ": " + error);
        options.start = start;
        error = options.validate();
        errt::cli::require(error.empty(), "--start: " + error);
        const auto override = [&](const CLI::Option *flag, double value, double &target) {
            if (!given(flag))
                return;
            target = value;
            error = options.validate();
            errt::cli::require(error.empty(), flag->get_name() + ": " + error);
        };
        override(args.timeLimitOption, args.timeLimit, options.timeLimit);
        override(args.planningChargeOption, args.planningCharge, options.planningCharge);

        const std::string out = args.out.empty() ? defaultOut(args, options) : args.out;
        errt::cli::refuseInputsAmongOutputs(out, {{"--world", args.world}, {"--tuning", args.tuning}});
        std::optional<errt::ExplorationMission> mission;
        try
        {
            mission.emplace(world, options);
        }
        catch (const errt::Exception &e)
        {
            std::string message = e.what();
            if (!start && message.find("start") != std::string::npos)
                message += " (the world's own start; give another with --start X Y Z)";
            throw errt::cli::CliError(message);
        }
        errt::cli::createOutputFolder(out);  // before the mission, not after it
        const bool tty = isatty(fileno(stderr)) != 0;
        if (!args.quiet)
            std::cerr << "errt explore: " << world.description() << ", " << mission->discoverable().size()
                      << " discoverable voxels, start (" << mission->start().transpose() << "), tuning " << args.tuning
                      << ", seed " << options.seed << std::endl;
        const auto progress = [&](const errt::MissionLog &log, const errt::MissionSummary &s) {
            if (args.quiet)
                return;
            if (!tty && log.plans.size() % 10 != 1)
                return;
            std::ostringstream line;
            line << std::fixed << std::setprecision(1) << "t " << std::setw(6) << s.missionTime << " s  coverage "
                 << std::setw(5) << 100.0 * s.coverageFinal << " %  distance " << std::setw(6) << s.distance
                 << " m  plans " << std::setw(4) << log.plans.size() << std::setprecision(3) << "  last "
                 << log.plans.back().times.total << " s (" << errt::toString(log.plans.back().outcome) << ")";
            std::cerr << (tty ? "\r" : "") << line.str() << (tty ? "   " : "\n") << std::flush;
        };
        // An error during the mission (outcome `error`) keeps what it has too: written and printed, then the command
        // fails with its message.
        // Ctrl-C (or SIGTERM) during the mission stops it at its next step, and what it has is written; during the
        // writing it waits for the files; during the pictures it ends the process as usual (the files are there).
        // A signal after the mission ended (during the writing) stops nothing: the results are complete, and the
        // process ends by that signal once they are reported.
        errt::MissionSummary summary;
        int signal = 0;  // the first SIGINT or SIGTERM, during the mission or the writing
        {
            const errt::cli::StopSignal stop;
            summary = mission->run(progress, [&stop] { return stop.received(); });
            if (tty && !args.quiet)
                std::cerr << std::endl;
            writeOutputs(args, world, options, *mission, summary, out);
            signal = stop.signal();
        }
        std::string plotError;
        if (!args.noPlots)
            plotError = errt::cli::plotMission(out);

        const auto figure = [](double v, const char *unit) {
            std::ostringstream s;
            if (std::isfinite(v))
                s << std::fixed << std::setprecision(1) << v << ' ' << unit;
            else
                s << "not reached";
            return s.str();
        };
        std::cout << std::fixed << std::setprecision(1) << "outcome " << errt::toString(summary.outcome) << ": "
                  << summary.message << "\n"
                  << "coverage " << 100.0 * summary.coverageFinal << " % of " << summary.discoverableVoxels
                  << " discoverable voxels; mission " << summary.missionTime << " s (flight " << summary.flightTime
                  << " s, planning " << summary.planningTime << " s"
                  << (options.planningCharge >= 0.0
                          ? " measured, " + figure(summary.chargedPlanningTime, "s") + " charged,"
                          : std::string())
                  << " in " << summary.planningCalls << " calls, p50 " << std::setprecision(3)
                  << summary.planningTimeP50 << " s); distance " << std::setprecision(1) << summary.distance << " m\n";
        std::cout << "90 %: " << figure(summary.timeTo90, "s") << ", " << figure(summary.distanceTo90, "m")
                  << "; 100 %: " << figure(summary.timeTo100, "s") << ", " << figure(summary.distanceTo100, "m")
                  << "\nresults in " << out
                  << "/ (summary.json, tuning.yaml, coverage.csv, trajectory.csv, plans.csv, candidates.csv, "
                     "map_topdown.csv, "
                     "final_map.bt"
                  << (args.noPlots || !plotError.empty() ? "" : ", coverage.png, map.png") << ")" << std::endl;
        if (!plotError.empty())
            std::cerr << "errt explore: warning: no pictures: " << plotError << std::endl;
        if (signal != 0)
            throw errt::cli::CliError::stoppedBy(
                signal, std::string("stopped by ") + errt::cli::StopSignal::signalName(signal) +
                            (summary.outcome == errt::MissionSummary::Outcome::Stopped
                                 ? "; the results so far are in "
                                 : " after the mission ended (" + std::string(errt::toString(summary.outcome)) +
                                       (summary.outcome == errt::MissionSummary::Outcome::Error ? ": " + summary.message
                                                                                                : std::string()) +
                                       "); its results are in ") +
                            out + "/");
        if (summary.outcome == errt::MissionSummary::Outcome::Error)
            throw errt::cli::CliError(
                "the mission ended in an error: " + summary.message + "; the results so far are in " + out + "/", 1);
    }
}  // namespace

void errt::cli::registerExploreCommand(CLI::App &app)
{
    auto args = std::make_shared<ExploreArgs>();
    CLI::App *cmd = app.add_subcommand("explore", "Run an exploration mission in simulation and write its results");
    cmd->add_option("--world", args->world, "cave (built-in), FILE.bt|.ot, or a mesh FILE.stl|.obj|.dae|.ply")
        ->capture_default_str();
    cmd->add_option("--start", args->start, "Start position X Y Z (default: the world's start)")->expected(3);
    cmd->add_option("--resolution", args->resolution,
                    "Grid the mission plans and simulates on [m] (default: the world's own)");
    args->seedOption =
        cmd->add_option("--seed", args->seed, "Seed of the mission (planner and noise; default: the tuning's seed, 1)")
            ->transform(errt::cli::integerIn(std::uint64_t{0}, std::numeric_limits<std::uint64_t>::max(), false))
            ->capture_default_str();
    cmd->add_option("--tuning", args->tuning, "greedy, conservative or a YAML file")->capture_default_str();
    args->timeLimitOption =
        cmd->add_option("--time-limit", args->timeLimit, "Mission time limit [s] (default: the tuning's, 1200 s)");
    args->plannerOption = cmd->add_option("--planner", args->planner,
                                          "Planner: errt, nbvp (next-best-view baseline) or frontier (frontier + "
                                          "RRT*) (default: the tuning's, errt)");
    cmd->add_option("--out", args->out, "Output folder (default: results/explore-<world>-<tuning>-<planner>-seed<S>)");
    args->planningChargeOption = cmd->add_option(
        "--planning-charge", args->planningCharge,
        "Planning seconds charged to the mission clock per call (negative = measured; default: the tuning's, -1)");
    cmd->add_flag("--no-plots", args->noPlots, "Do not draw the pictures");
    cmd->add_flag("--quiet", args->quiet, "No progress line");
    cmd->callback([args] { explore(*args); });
}
