// `errt bench planning`: an ompl::tools::Benchmark of the exploration planners on saved exploration snapshots.
//
// For each snapshot (benchmarks/data/snapshots.yaml: a partly known map of the paper cave and the robot's start),
// ExplorationProblem::buildSetup() builds the problem of one exploration call (space, snapshot, checker, motion
// validator, sensor, the n_goal goals as one MultiGoalRegion, the ExplorationObjective). Every planner runs on that
// one SimpleSetup:
//   ERRT        errt::ERRT, candidates evaluated as `errt plan` evaluates them (ExplorationEvaluator, NMPC);
//   RRTstar     OMPL's RRTstar toward the same MultiGoalRegion, stopped after the same iterations (or the limit);
//   NBVP        errt::NBVPlanner (receding-horizon next-best-view), on the same sensor model and snapshot;
//   ERRTnoNMPC  errt::ERRT with K_a = 0 and no NMPC solve: candidates ranked by J_d + J_e only.
// A post-run event evaluates each solution path the same way for all planners (interpolated at
// interpolation_spacing, then ExplorationObjective::evaluatePath with the configured K_d, K_nu and K_a = 1 when
// K_a is 0, so ERRTnoNMPC's choices are scored with actuation too) and records "length REAL",
// "information gain REAL", "actuation REAL" and "total cost REAL" ("nan" without an exact solution).

#include "BenchPlanning.h"

#include "CliError.h"
#include "OutputFiles.h"
#include "DataDirectories.h"
#include "IntegerOption.h"
#include "PlannerOptions.h"
#include "YamlFields.h"
#include "common/OrderStatistics.h"
#include "world/OcTreeFile.h"

#include <errt/Exception.h>
#include <errt/map/PlanningMap.h>
#include <errt/objectives/ExplorationObjective.h>
#include <errt/planners/ERRT.h>
#include <errt/planners/ExplorationProblem.h>
#include <errt/planners/MultiGoalRegion.h>
#include <errt/planners/NBVPlanner.h>
#include <errt/planners/SeededRRTstar.h>
#include <errt/planners/SeededRealVectorSampler.h>
#include <errt/planners/TrajectoryImprover.h>

#include <CLI/CLI.hpp>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <octomap/OcTree.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace fs = std::filesystem;

namespace
{
    const std::vector<std::string> kPlanners = {"errt", "rrtstar", "nbvp", "errt_nonmpc"};

    struct BenchPlanningArgs
    {
        unsigned int runs{10};
        double timeLimit{10.0};
        std::vector<std::string> snapshots;
        std::vector<std::string> planners{kPlanners};
        std::string out{"bench-planning"};
        std::string index;
        errt::cli::PlannerOptions plannerOptions;  // --config, --goals, --iterations, --seed
        bool noDatabase{false};
        bool quiet{false};
    };

    /** One entry of the snapshot index. */
    struct Snapshot
    {
        std::string name;
        std::string file;
        double explored{0.0};
        Eigen::Vector3d start{Eigen::Vector3d::Zero()};
        errt::Bounds bounds;
    };

    /** OMPL's RRTstar, stopped after a fixed number of iterations per solve() (or by the termination condition). */
    class IterationBoundedRRTstar : public errt::SeededRRTstar
    {
    public:
        IterationBoundedRRTstar(const ob::SpaceInformationPtr &si, unsigned int iterations, std::uint_fast32_t seed)
            : errt::SeededRRTstar(si, seed), iterationLimit_(iterations)
        {
            setName("RRTstar");
            params().declareParam<unsigned int>(
                "iterations", std::function<void(unsigned int)>([this](unsigned int n) { iterationLimit_ = n; }),
                std::function<unsigned int()>([this] { return iterationLimit_; }));
            params()["iterations"].setRangeSuggestion("1:1:100000000");
        }

        ob::PlannerStatus solve(const ob::PlannerTerminationCondition &ptc) override
        {
            const unsigned int first = numIterations();
            const unsigned int limit = iterationLimit_;
            return errt::SeededRRTstar::solve(ob::plannerOrTerminationCondition(
                ptc,
                ob::PlannerTerminationCondition([this, first, limit] { return numIterations() - first >= limit; })));
        }

    private:
        unsigned int iterationLimit_;
    };

    std::string real(double v)
    {
        if (!std::isfinite(v))
            return "nan";
        std::ostringstream out;
        out << std::setprecision(10) << v;
        return out.str();
    }

    std::string defaultIndex()
    {
        std::string tried;
        for (const fs::path &dir : errt::cli::dataDirectories(ERRT_SNAPSHOT_DIR, "snapshots"))
        {
            if (fs::exists(dir / "snapshots.yaml"))
                return (dir / "snapshots.yaml").string();
            tried += (tried.empty() ? "" : ", ") + dir.string();
        }
        throw errt::cli::CliError("--index: no snapshots.yaml in " + tried + "; give one with --index");
    }

    std::vector<Snapshot> readIndex(const std::string &file)
    {
        using namespace errt::cli;
        YAML::Node root;
        try
        {
            root = yamlLoadFile(file);
        }
        catch (const CliError &e)
        {
            throw CliError(std::string("--index: ") + e.what());
        }
        std::vector<Snapshot> out;
        std::vector<std::string> lines;  // of each snapshot's entry
        const fs::path dir = fs::path(file).parent_path();
        // As strict as every other YAML input: unknown or repeated keys, wrong types and non-finite numbers are
        // errors naming the file and line.
        const auto readSnapshot = [&](const YAML::Node &entry) {
            Snapshot s;
            const std::string line = std::to_string(entry.Mark().line + 1);
            std::set<std::string> given;
            const auto note = [&given](const char *key) { given.insert(key); };
            yamlParseMap(entry, file, "snapshots",
                         {{"name",
                           [&](const YAML::Node &n) {
                               note("name");
                               s.name = yamlText(file, "name", n);
                           }},
                          {"file",
                           [&](const YAML::Node &n) {
                               note("file");
                               const fs::path f = yamlText(file, "file", n);
                               s.file = (f.is_absolute() ? f : dir / f).string();
                           }},
                          {"world", [&](const YAML::Node &) {}},  // how it was made (documentation)
                          {"seed", [&](const YAML::Node &n) { yamlInteger(file, "seed", n, ~0ULL); }},
                          {"explored",
                           [&](const YAML::Node &n) {
                               note("explored");
                               s.explored = yamlNumber(file, "explored", n);
                               if (s.explored < 0.0 || s.explored > 1.0)
                                   throw CliError(yamlWhere(file, "explored", n) + ": " + n.Scalar() +
                                                  " is not a fraction in [0, 1]");
                           }},
                          {"start",
                           [&](const YAML::Node &n) {
                               note("start");
                               s.start = yamlVector(file, "start", n, 3);
                           }},
                          {"bounds",
                           [&](const YAML::Node &n) {
                               note("bounds");
                               const Eigen::VectorXd b = yamlVector(file, "bounds", n, 6);
                               s.bounds.min = b.head<3>();
                               s.bounds.max = b.tail<3>();
                               if (!s.bounds.isValid())
                                   throw CliError(yamlWhere(file, "bounds", n) + ": max must exceed min on every axis");
                           }}},
                         {"world"});  // documentation only: it may be empty
            for (const char *key : {"name", "file", "explored", "start", "bounds"})
                require(given.count(key) == 1, file + ":" + line + ": the snapshot has no '" + key +
                                                   "' (each needs name, file, explored, start, bounds)");
            return s;
        };
        try
        {
            yamlParseMap(root, file, "",
                         {{"snapshots", [&](const YAML::Node &list) {
                               if (!list.IsSequence())
                                   throw CliError(yamlWhere(file, "snapshots", list) + ": expected a list");
                               for (const YAML::Node &entry : list)
                               {
                                   out.push_back(readSnapshot(entry));
                                   lines.push_back(std::to_string(entry.Mark().line + 1));
                               }
                           }}});
        }
        catch (const CliError &e)
        {
            throw CliError(std::string("--index: ") + e.what());
        }
        require(!out.empty(), "--index: '" + file + "' has no 'snapshots' list");
        for (std::size_t k = 0; k < out.size(); ++k)
        {
            const Snapshot &s = out[k];
            // The name is part of a file name (planning_<name>.log) and of the database's experiment names.
            const bool fileName =
                !s.name.empty() && s.name != "." && s.name != ".." &&
                std::all_of(s.name.begin(), s.name.end(), [](char c) {
                    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' || c == '.';
                });
            require(fileName, "--index: " + file + ":" + lines[k] + ": snapshot name '" + s.name +
                                  "' must be letters, digits, '_', '-' or '.' (it names its log file)");
            for (std::size_t e = 0; e < k; ++e)
                require(out[e].name != s.name,
                        "--index: " + file + ":" + lines[k] + ": snapshot name '" + s.name + "' is used twice");
        }
        return out;
    }

    /** The executable @p name on PATH, or empty. */
    std::string findOnPath(const std::string &name)
    {
        const char *path = std::getenv("PATH");
        if (path == nullptr)
            return {};
        std::stringstream dirs(path);
        std::string dir;
        while (std::getline(dirs, dir, ':'))
        {
            if (dir.empty())
                continue;
            const fs::path p = fs::path(dir) / name;
            std::error_code ec;
            if (fs::is_regular_file(p, ec) &&
                (fs::status(p, ec).permissions() & fs::perms::owner_exec) != fs::perms::none)
                return p.string();
        }
        return {};
    }

    std::string shellQuoted(const std::string &s)
    {
        std::string out = "'";
        for (const char c : s)
            out += c == '\'' ? std::string("'\\''") : std::string(1, c);
        return out + "'";
    }

    double number(const std::map<std::string, std::string> &run, const std::string &key)
    {
        const auto it = run.find(key);
        if (it == run.end() || it->second.empty() || it->second == "nan")
            return std::numeric_limits<double>::quiet_NaN();
        try
        {
            return std::stod(it->second);
        }
        catch (const std::exception &)
        {
            return std::numeric_limits<double>::quiet_NaN();
        }
    }

    /** One line per planner: solved runs, median time, length, gain and total cost. */
    void printSummary(const ompl::tools::Benchmark::CompleteExperiment &exp, std::ostream &out)
    {
        out << "  " << std::left << std::setw(22) << "planner" << std::right << std::setw(8) << "solved"
            << std::setw(11) << "time_s" << std::setw(10) << "length" << std::setw(9) << "gain" << std::setw(11)
            << "actuation" << std::setw(11) << "total"
            << "   (solved: an exact solution with a finite total cost; medians over those runs)\n";
        for (const auto &planner : exp.planners)
        {
            std::vector<double> time, length, gain, actuation, total;
            std::size_t solved = 0;
            for (const auto &run : planner.runs)
            {
                const double t = number(run, "total cost REAL");
                if (std::isnan(t))
                    continue;
                ++solved;
                time.push_back(number(run, "time REAL"));
                length.push_back(number(run, "length REAL"));
                gain.push_back(number(run, "information gain REAL"));
                actuation.push_back(number(run, "actuation REAL"));
                total.push_back(t);
            }
            out << "  " << std::left << std::setw(22) << planner.name << std::right << std::setw(8)
                << (std::to_string(solved) + "/" + std::to_string(planner.runs.size())) << std::fixed
                << std::setprecision(3) << std::setw(11) << errt::detail::median(time) << std::setprecision(2)
                << std::setw(10) << errt::detail::median(length) << std::setprecision(0) << std::setw(9)
                << errt::detail::median(gain) << std::setprecision(2) << std::setw(11)
                << errt::detail::median(actuation) << std::setw(11) << errt::detail::median(total) << "\n"
                << std::defaultfloat << std::setprecision(6);  // the stream's defaults again (the start lines)
        }
    }

    void run(const BenchPlanningArgs &args)
    {
        errt::cli::require(args.runs >= 1, "--runs must be at least 1");
        // Above about 9.2e9 s OMPL's clock overflows and the runs stop at once (with wrong answers).
        constexpr double kMaxTimeLimit = 1e6;
        errt::cli::require(std::isfinite(args.timeLimit) && args.timeLimit > 0.0 && args.timeLimit <= kMaxTimeLimit,
                           "--time-limit must be a positive number of seconds, at most 1e6");
        for (const std::string &p : args.planners)
            errt::cli::require(std::find(kPlanners.begin(), kPlanners.end(), p) != kPlanners.end(),
                               "--planners: unknown planner '" + p + "'; known: errt, rrtstar, nbvp, errt_nonmpc");
        errt::cli::require(!args.planners.empty(), "--planners: the list is empty");
        // A name given twice would run twice under one name (and a snapshot's log be written over).
        const auto requireDistinct = [](const std::vector<std::string> &names, const std::string &option) {
            for (std::size_t i = 0; i < names.size(); ++i)
                for (std::size_t j = 0; j < i; ++j)
                    errt::cli::require(names[i] != names[j], option + ": '" + names[i] + "' is given twice");
        };
        requireDistinct(args.planners, "--planners");
        requireDistinct(args.snapshots, "--snapshots");

        errt::ExplorationProblem::Parameters parameters = args.plannerOptions.parameters();
        // OMPL's global seed (the log's "random seed" line) from the run's seed; every random choice of a run is
        // seeded in the pre-run event below.
        ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(parameters.seed));
        // The planners of a benchmark are its --planners; a config that names one would be silently overridden.
        errt::cli::require(parameters.planner == errt::ExplorationPlanner::ERRT,
                           "--config: sets planner '" + std::string(errt::toString(parameters.planner)) +
                               "'; a benchmark takes its planners from --planners, so leave 'planner' out of it");
        const std::string invalid = parameters.validate();
        errt::cli::require(invalid.empty(), invalid);

        const std::string indexFile = args.index.empty() ? defaultIndex() : args.index;
        const std::vector<Snapshot> all = readIndex(indexFile);
        std::vector<Snapshot> chosen;
        if (args.snapshots.empty())
            chosen = all;
        for (const std::string &name : args.snapshots)
        {
            const auto it = std::find_if(all.begin(), all.end(), [&](const Snapshot &s) { return s.name == name; });
            if (it == all.end())
            {
                std::string known;
                for (const Snapshot &s : all)
                    known += (known.empty() ? "" : ", ") + s.name;
                throw errt::cli::CliError("--snapshots: unknown snapshot '" + name + "'; " + indexFile +
                                          " lists: " + known);
            }
            chosen.push_back(*it);
        }

        errt::ExplorationProblem problem;
        // The problem of one snapshot; a snapshot that cannot be read or holds no problem is an error.
        const auto buildSetup = [&](const Snapshot &snapshot) {
            std::shared_ptr<const octomap::OcTree> tree;
            try
            {
                tree = errt::detail::readOcTreeFile(snapshot.file).tree;
            }
            catch (const errt::Exception &e)
            {
                throw errt::cli::CliError("snapshot '" + snapshot.name + "': " + e.what());
            }
            errt::cli::require(snapshot.bounds.contains(snapshot.start),
                               "snapshot '" + snapshot.name + "': the start is outside its bounds");
            errt::ExplorationProblem::Setup setup = problem.buildSetup(
                tree, snapshot.bounds, errt::ExplorationProblem::uavState(snapshot.start), parameters);
            if (!setup.ready)
                throw errt::cli::CliError("snapshot '" + snapshot.name + "': " + setup.message);
            return setup;
        };
        // Every snapshot is checked before the first run, so that a bad one does not end the benchmark midway.
        for (const Snapshot &snapshot : chosen)
            buildSetup(snapshot);

        errt::cli::createOutputFolder(args.out);
        std::error_code ec;
        // An earlier benchmark's database must not sit next to this one's logs (--no-database, no tool, failure).
        const std::string db = (fs::path(args.out) / "planning.db").string();
        fs::remove(db, ec);
        fs::remove(fs::path(args.out) / "statistics.log", ec);  // the tool's output of that database

        std::vector<std::string> logs;
        for (const Snapshot &snapshot : chosen)
        {
            errt::ExplorationProblem::Setup setup = buildSetup(snapshot);
            const Eigen::VectorXd state = errt::ExplorationProblem::uavState(snapshot.start);
            og::SimpleSetup &ss = *setup.simpleSetup;
            const ob::SpaceInformationPtr &si = ss.getSpaceInformation();

            // The post-run evaluation: the configured weights, with actuation counted (K_a = 1) when K_a is 0.
            const auto scoring = std::make_shared<errt::ExplorationObjective>(
                si, setup.gain, setup.objective->actuationObjective().getSolver(), state, parameters.kD, parameters.kNu,
                parameters.kA > 0.0 ? parameters.kA : 1.0);

            ompl::tools::Benchmark benchmark(ss, "errt planning " + snapshot.name);
            benchmark.addExperimentParameter("snapshot", "VARCHAR(64)", snapshot.name);
            benchmark.addExperimentParameter("explored", "REAL", real(snapshot.explored));
            benchmark.addExperimentParameter("goals", "INTEGER", std::to_string(setup.goals.goals.size()));
            benchmark.addExperimentParameter("iterations", "INTEGER", std::to_string(parameters.iter));
            // Run k of each planner uses seed base_seed + k ("seed" is a column of the database already).
            benchmark.addExperimentParameter("base_seed", "INTEGER", std::to_string(parameters.seed));
            // Run k of every planner is seeded with seed + k by the pre-run event below (the space's samplers and the
            // planner's own random choices): the runs differ, and the benchmark repeats.
            const auto seed = static_cast<std::uint_fast32_t>(parameters.seed);
            for (const std::string &name : args.planners)
            {
                if (name == "errt" || name == "errt_nonmpc")
                {
                    auto planner = std::make_shared<errt::ERRT>(si);
                    errt::ExplorationProblem::Parameters p = parameters;
                    if (name == "errt")
                    {
                        planner->setExplorationParameters(p);
                        const auto evaluator = setup.evaluator;
                        // The run's time limit reaches the NMPC stage too, as in `errt plan`.
                        planner->setTerminableEvaluator(
                            [evaluator](std::vector<errt::Candidate> &candidates,
                                        const ompl::base::PlannerTerminationCondition &ptc) {
                                evaluator->evaluate(candidates, ptc);  // sets the gains it computed
                            });
                    }
                    else
                    {
                        // No NMPC: K_a = 0 and the candidates ranked by their lower bound J_d + J_e alone.
                        p.kA = 0.0;
                        planner->setExplorationParameters(p);
                        planner->setName("ERRTnoNMPC");
                        const auto objective = setup.objective;
                        planner->setCandidateEvaluator([objective](std::vector<errt::Candidate> &candidates) {
                            for (errt::Candidate &c : candidates)
                            {
                                if (!c.reached || !c.path)
                                    continue;
                                if (!errt::Candidate::moves(*c.path))  // nothing to fly, as in ERRT's evaluations
                                {
                                    c.cost = std::numeric_limits<double>::quiet_NaN();
                                    continue;
                                }
                                const auto terms = objective->boundTerms(*c.path);
                                c.informationGain = static_cast<double>(terms.gain);
                                c.cost =
                                    terms.gain == 0 ? std::numeric_limits<double>::quiet_NaN() : terms.lowerBound();
                            }
                        });
                    }
                    benchmark.addPlanner(planner);
                }
                else if (name == "rrtstar")
                {
                    auto planner = std::make_shared<IterationBoundedRRTstar>(si, parameters.iter, seed);
                    planner->setRange(parameters.range);
                    benchmark.addPlanner(planner);
                }
                else
                {
                    // Seeded here too, so that the recorded `seed` parameter is the base seed, as ERRT's is.
                    auto planner = std::make_shared<errt::NBVPlanner>(si, setup.visibility);
                    planner->setSeed(seed);
                    benchmark.addPlanner(planner);
                }
            }
            const auto region = setup.goalRegion;
            const ob::StateSpacePtr space = si->getStateSpace();
            auto runsSoFar = std::make_shared<std::map<const ob::Planner *, std::uint64_t>>();
            benchmark.setPreRunEvent([region, space, seed, runsSoFar](const ob::PlannerPtr &planner) {
                region->resetSampling();
                // Seeds stay in [1, 2^32 - 1] (NBVPlanner's range).
                const std::uint64_t run = (*runsSoFar)[planner.get()]++;
                const auto runSeed = static_cast<std::uint_fast32_t>((seed - 1 + run) % 0xffffffffULL + 1);
                errt::SeededRealVectorSampler::seedSpace(space, runSeed);
                if (auto *e = dynamic_cast<errt::ERRT *>(planner.get()))
                    e->setLocalSeed(runSeed);
                else if (auto *r = dynamic_cast<errt::SeededRRTstar *>(planner.get()))
                    r->setLocalSeed(runSeed);
                else if (auto *n = dynamic_cast<errt::NBVPlanner *>(planner.get()))
                    n->setSeed(runSeed);
            });
            const double spacing = parameters.interpolationSpacing;
            benchmark.setPostRunEvent(
                [scoring, spacing](const ob::PlannerPtr &planner, ompl::tools::Benchmark::RunProperties &run) {
                    double length = std::numeric_limits<double>::quiet_NaN(), gain = length, actuation = length,
                           total = length;
                    const ob::ProblemDefinitionPtr &pdef = planner->getProblemDefinition();
                    if (pdef->hasExactSolution())
                    {
                        const auto path = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
                        if (path && path->getStateCount() > 0)
                        {
                            // As ERRT's candidates and the RRT* baseline of `errt plan` are interpolated.
                            const og::PathGeometric points =
                                errt::TrajectoryImprover(path->getSpaceInformation(), spacing)
                                    .interpolate({path->getStates().begin(), path->getStates().end()});
                            const errt::ExplorationObjective::Terms terms = scoring->evaluatePath(points);
                            length = terms.length;
                            gain = static_cast<double>(terms.gain);
                            actuation = terms.actuation;
                            total = terms.total;
                        }
                    }
                    run["length REAL"] = real(length);
                    run["information gain REAL"] = real(gain);
                    run["actuation REAL"] = real(actuation);
                    run["total cost REAL"] = real(total);
                });

            ompl::tools::Benchmark::Request request;
            request.maxTime = args.timeLimit;
            request.maxMem = 8192.0;
            request.runCount = args.runs;
            request.displayProgress = !args.quiet;
            request.saveConsoleOutput = false;
            request.simplify = false;
            if (!args.quiet)
                std::cout << "snapshot " << snapshot.name << " (" << 100.0 * snapshot.explored << " % explored, "
                          << setup.goals.goals.size() << " goals, start " << snapshot.start.transpose() << ")"
                          << std::endl;
            benchmark.benchmark(request);
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

            const std::string log = (fs::path(args.out) / ("planning_" + snapshot.name + ".log")).string();
            {
                // Through a stream of ours: saveResultsToFile() writes elsewhere when the file cannot be opened,
                // and does not check the writes.
                std::ofstream out = errt::cli::openOutputFile(log);
                errt::cli::require(benchmark.saveResultsToStream(out), "--out: cannot write '" + log + "'");
                errt::cli::closeOutputFile(out, log);
            }
            logs.push_back(log);
            std::cout << "log " << log << "\n";
            printSummary(benchmark.getRecordedExperimentData(), std::cout);
        }

        if (args.noDatabase)
            return;
        const std::string tool = findOnPath("ompl_benchmark_statistics");
        if (tool.empty())
        {
            std::cout << "ompl_benchmark_statistics not found (Debian package ompl-demos): no database; the logs are "
                         "in "
                      << args.out << "\n";
            return;
        }
        const std::string toolLog = (fs::path(args.out) / "statistics.log").string();
        std::string command = shellQuoted(tool) + " -d " + shellQuoted(db);
        for (const std::string &log : logs)
            command += " " + shellQuoted(log);
        command += " > " + shellQuoted(toolLog) + " 2>&1";
        const int rc = std::system(command.c_str());
        errt::cli::require(rc == 0 && fs::exists(db),
                           "ompl_benchmark_statistics failed (exit " + std::to_string(rc) + "); see " + toolLog);
        std::cout << "database " << db << "\n";
    }
}  // namespace

void errt::cli::registerBenchPlanningCommand(CLI::App &bench)
{
    auto args = std::make_shared<BenchPlanningArgs>();
    CLI::App *cmd = bench.add_subcommand(
        "planning", "OMPL Benchmark of ERRT, RRT*, the NBV-style planner and ERRT without NMPC on saved snapshots");
    cmd->add_option("--runs", args->runs, "Runs per planner and snapshot")
        ->capture_default_str()
        ->transform(errt::cli::integerIn(1u, 1000000u));
    cmd->add_option("--time-limit", args->timeLimit, "Time limit of one run [s] (ERRT and RRT* stop at iter first)")
        ->capture_default_str();
    cmd->add_option("--snapshots", args->snapshots, "Snapshots by name, comma-separated (default: all in the index)")
        ->delimiter(',');
    cmd->add_option("--planners", args->planners, "Planners, comma-separated: errt, rrtstar, nbvp, errt_nonmpc")
        ->delimiter(',')
        ->capture_default_str();
    cmd->add_option("--out", args->out, "Output directory (the .log files and planning.db)")->capture_default_str();
    cmd->add_option("--index", args->index,
                    "Snapshot index (default: the shipped benchmarks/data/snapshots.yaml, or "
                    "share/errt/snapshots/snapshots.yaml when installed)");
    args->plannerOptions.add(*cmd, "iter: tree iterations of ERRT and RRT*",
                             "Seed of the goals and of the planners' RNGs (>= 1)");
    cmd->add_flag("--no-database", args->noDatabase, "Do not run ompl_benchmark_statistics");
    cmd->add_flag("--quiet", args->quiet, "No progress bar");
    cmd->callback([args] { run(*args); });
}
