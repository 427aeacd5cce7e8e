// ERRT against OMPL's RRTstar in the same process, on the same map, checker and goals, and ERRT's scaling
// (docs/performance.md, "ERRT call"). The problem is built by errt::ExplorationProblem::buildSetup(), exactly as one
// exploration call builds it: paper cave 30 % explored (bench::paperCaveExplored(30)), the robot at rest at the cave's
// start, the paper's configuration (1500 iterations, 40 goals, r_s = 6 m, n_p = 50, the octree's 1 m grid); the
// large world (100 x 100 x 20 m at 0.5 m, 30 % explored) with the same parameters and local_box (see scene()).
//
// Every benchmark runs a fixed number of calls over seeds 1..10 and reports medians as counters (ms); the Google
// Benchmark time column is the mean of all the work of one iteration and is not the figure to read. The weights are
// ExplorationParameters' defaults (K_d = K_nu = K_a = 1) or those of a shipped preset (planners/config).
#include "BenchmarkStatistics.h"
#include "BenchmarkWorlds.h"

#include <errt/exploration/GoalGenerator.h>
#include <errt/map/PlanningMap.h>
#include <errt/planners/ERRT.h>
#include <errt/planners/ExplorationProblem.h>
#include <errt/planners/MultiGoalRegion.h>
#include <errt/planners/SeededRRTstar.h>
#include <errt/sensor/LidarModel.h>
#include <errt/sensor/SensorVisibility.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/Time.h>

#include <benchmark/benchmark.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    constexpr std::uint64_t kSeeds = 10;

    using errt::bench::median;

    double secondsSince(const ompl::time::point &start)
    {
        return ompl::time::seconds(ompl::time::now() - start);
    }

    /**
     * The weights of @p tuning: 0 the defaults, 1 the greedy preset, 2 the conservative one (K_d, K_nu and K_a read
     * from planners/config/<name>.yaml; its other keys, such as n_goal, are left out so that the rows compare
     * at the same goals and iterations).
     */
    void applyTuning(int tuning, errt::ExplorationProblem::Parameters &parameters)
    {
        if (tuning == 0)
            return;
        const YAML::Node preset =
            YAML::LoadFile(std::string(ERRT_PRESET_DIR) + (tuning == 1 ? "/greedy.yaml" : "/conservative.yaml"));
        parameters.kD = preset["K_d"].as<double>();
        parameters.kNu = preset["K_nu"].as<double>();
        parameters.kA = preset["K_a"].as<double>();
    }

    /** The world, its snapshot and the start of a scene: 0 the paper cave, 1 the 100 x 100 x 20 m cave. */
    struct Scene
    {
        const errt::World *world;
        std::shared_ptr<const octomap::OcTree> known;
        Eigen::VectorXd state;
    };

    /**
     * Paper cave: the robot at rest at the cave's start (as BM_ExplorationCall). Large world: at 30 % explored the
     * frontier lies some 30 m and more from the start, out of reach of a tree of a few thousand 1.5 m extensions, so
     * the robot stands at a viewpoint (the first goal generated from the start, as after reaching a goal; as in
     * ExplorationBenchmarks.cpp) and goals are sampled in a 15 m local box first (local_box).
     */
    Scene scene(int which)
    {
        if (which == 0)
        {
            const errt::World &world = errt::bench::paperCaveWorld();
            return {&world, errt::bench::paperCaveExplored(30), errt::ExplorationProblem::uavState(*world.start())};
        }
        static const Eigen::Vector3d robot = [] {
            errt::PlanningMap::Options o;
            o.robotRadius = 0.4;
            const auto map = std::make_shared<const errt::PlanningMap>(errt::bench::largeWorldExplored(30),
                                                                       errt::bench::largeWorld().bounds(), o);
            const auto visibility =
                std::make_shared<const errt::SensorVisibility>(map, std::make_shared<const errt::LidarModel>(6.0));
            errt::GoalGenerator::Options one;
            one.goalCount = 1;
            return errt::GoalGenerator(visibility, one).generate(*errt::bench::largeWorld().start(), 1).goals.at(0);
        }();
        return {&errt::bench::largeWorld(), errt::bench::largeWorldExplored(30),
                errt::ExplorationProblem::uavState(robot)};
    }

    /**
     * OMPL's RRTstar for @p iterations iterations on the setup's space information, problem definition (start, the
     * MultiGoalRegion, the ExplorationObjective: the tree runs on K_d * length and never meets the threshold, so it
     * grows the full budget, as ERRT's tree does). Returns the seconds of solve() alone; @p reached gets whether
     * a goal was reached.
     */
    double rrtStarRun(const errt::ExplorationProblem::Setup &setup, unsigned int iterations, bool &reached)
    {
        const ob::ProblemDefinitionPtr &pdef = setup.simpleSetup->getProblemDefinition();
        pdef->clearSolutionPaths();
        setup.goalRegion->resetSampling();
        // Its goal bias seeded as ERRT's is, so that every run repeats.
        auto planner = std::make_shared<errt::SeededRRTstar>(setup.simpleSetup->getSpaceInformation(),
                                                             static_cast<std::uint_fast32_t>(setup.parameters.seed));
        planner->setRange(setup.parameters.range);
        planner->setProblemDefinition(pdef);
        planner->setup();
        const og::RRTstar *p = planner.get();
        const ompl::time::point start = ompl::time::now();
        const ob::PlannerStatus status = planner->solve(
            ob::PlannerTerminationCondition([p, iterations] { return p->numIterations() >= iterations; }));
        const double seconds = secondsSince(start);
        reached = status == ob::PlannerStatus::EXACT_SOLUTION;
        pdef->clearSolutionPaths();
        return seconds;
    }

    /**
     * One ERRT call (ExplorationProblem::solve, the whole call) against OMPL's RRTstar for the same iterations on
     * the same setup, in the same process; args: iterations, goals, scene. Counters (medians over the calls, ms):
     * errt_call (whole ERRT call: goals, tree, improvement, gain, NMPC), errt_tree (its tree stage), errt_nmpc,
     * errt_call_no_nmpc (the call less its NMPC stage),
     * rrtstar (RRTstar's solve() alone), rrtstar_call (ExplorationProblem::solve with the RRTstar baseline: goals,
     * tree, one candidate's gain and NMPC), ratio = errt_call / rrtstar, ratio_no_nmpc = errt_call_no_nmpc / rrtstar;
     * goals_reached per ERRT call, rrtstar_reached
     * (fraction of RRTstar runs that reached a goal).
     */
    void BM_ERRTCallVsRRTstar(benchmark::State &state)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        const auto iterations = static_cast<unsigned int>(state.range(0));
        const auto goals = static_cast<std::size_t>(state.range(1));
        const Scene s = scene(static_cast<int>(state.range(2)));
        errt::ExplorationProblem problem;
        errt::ExplorationProblem::Parameters parameters;
        parameters.iter = iterations;
        parameters.nGoal = goals;
        parameters.localBox = state.range(2) == 1;
        applyTuning(static_cast<int>(state.range(3)), parameters);
        std::vector<double> call, tree, nmpc, withoutNmpc, rrt, rrtCall;
        double reachedGoals = 0.0, rrtReached = 0.0, solves = 0.0;
        std::uint64_t k = 0;
        for (auto _ : state)
        {
            parameters.seed = 1 + k++ % kSeeds;
            parameters.planner = errt::ExplorationPlanner::ERRT;
            const auto r = problem.solve(s.known, s.world->bounds(), s.state, parameters);
            benchmark::DoNotOptimize(r.selected);
            call.push_back(r.times.total);
            tree.push_back(r.times.tree);
            nmpc.push_back(r.times.nmpc);
            withoutNmpc.push_back(r.times.total - r.times.nmpc);
            solves += static_cast<double>(r.nmpcSolves);
            for (const errt::Candidate &c : r.candidates)
                reachedGoals += c.reached ? 1.0 : 0.0;

            const errt::ExplorationProblem::Setup setup =
                problem.buildSetup(s.known, s.world->bounds(), s.state, parameters);
            bool reached = false;
            rrt.push_back(rrtStarRun(setup, iterations, reached));
            rrtReached += reached ? 1.0 : 0.0;

            parameters.planner = errt::ExplorationPlanner::RRTstar;
            const auto b = problem.solve(s.known, s.world->bounds(), s.state, parameters);
            benchmark::DoNotOptimize(b.selected);
            rrtCall.push_back(b.times.total);
        }
        const double n = static_cast<double>(call.size());
        state.counters["errt_call"] = 1e3 * median(call);
        state.counters["errt_tree"] = 1e3 * median(tree);
        state.counters["errt_nmpc"] = 1e3 * median(nmpc);
        state.counters["rrtstar"] = 1e3 * median(rrt);
        state.counters["rrtstar_call"] = 1e3 * median(rrtCall);
        state.counters["errt_call_no_nmpc"] = 1e3 * median(withoutNmpc);
        state.counters["ratio"] = median(call) / median(rrt);
        state.counters["ratio_no_nmpc"] = median(withoutNmpc) / median(rrt);
        state.counters["goals_reached"] = reachedGoals / n;
        state.counters["rrtstar_reached"] = rrtReached / n;
        state.counters["nmpc_solves"] = solves / n;
    }
    // The paper configuration, then the scaling tables: iterations (40 goals), goals (1500 iterations), large world.
    // Arg tuning: 0 default weights, 1 greedy, 2 conservative (applyTuning()).
    BENCHMARK(BM_ERRTCallVsRRTstar)
        ->ArgNames({"iter", "goals", "world", "tuning"})
        ->Args({1500, 40, 0, 0})
        ->Args({1500, 40, 0, 1})
        ->Args({1500, 40, 0, 2})
        ->Args({500, 40, 0, 0})
        ->Args({1000, 40, 0, 0})
        ->Args({2000, 40, 0, 0})
        ->Args({4000, 40, 0, 0})
        ->Args({8000, 40, 0, 0})
        ->Args({1500, 10, 0, 0})
        ->Args({1500, 20, 0, 0})
        ->Args({1500, 80, 0, 0})
        ->Args({1500, 160, 0, 0})
        ->Args({1500, 40, 1, 0})
        ->Args({4000, 40, 1, 0})
        ->Args({1500, 10, 1, 0})
        ->Args({1500, 160, 1, 0})
        ->Iterations(20)
        ->Unit(benchmark::kMillisecond);

    /**
     * Reaching 40 goals: one ERRT tree (solve() on the setup of one call; candidates ranked by length, no NMPC, so
     * that both sides only plan paths) against 40 separate RRTstar runs on the same space information, each toward
     * one goal's ball with the path-length objective. Arg 0: each RRTstar run grows the same 1500 iterations (best
     * path to its goal, as ERRT's tree gives for every goal); arg 1: each stops at its first solution (infinite cost
     * threshold, at most 1500 iterations; the least RRT* can do to reach a goal). Counters (medians per set of 40
     * goals, ms): errt, rrtstar_x40, speedup = rrtstar_x40 / errt; errt_reached and rrtstar_reached (goals of 40).
     */
    void BM_FortyGoals(benchmark::State &state)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        const bool firstSolution = state.range(0) != 0;
        const Scene s = scene(0);
        errt::ExplorationProblem problem;
        errt::ExplorationProblem::Parameters parameters;
        std::vector<double> errtTimes, rrtTimes;
        double errtReached = 0.0, rrtReached = 0.0;
        std::uint64_t k = 0;
        for (auto _ : state)
        {
            parameters.seed = 1 + k++ % kSeeds;
            const errt::ExplorationProblem::Setup setup =
                problem.buildSetup(s.known, s.world->bounds(), s.state, parameters);
            const ob::SpaceInformationPtr si = setup.simpleSetup->getSpaceInformation();

            auto planner = std::make_shared<errt::ERRT>(si);
            planner->setExplorationParameters(parameters);
            planner->setLocalSeed(static_cast<std::uint_fast32_t>(parameters.seed));
            planner->setCandidateEvaluator([](std::vector<errt::Candidate> &candidates) {
                for (errt::Candidate &c : candidates)
                    if (c.reached && c.path)
                        c.cost = c.length;
            });
            planner->setProblemDefinition(setup.simpleSetup->getProblemDefinition());
            planner->setup();
            ompl::time::point start = ompl::time::now();
            planner->solve(ob::plannerNonTerminatingCondition());
            errtTimes.push_back(secondsSince(start));
            errtReached += planner->getGoalsReached();

            start = ompl::time::now();
            std::size_t reached = 0;
            for (std::size_t g = 0; g < setup.goalRegion->getGoalCount(); ++g)
            {
                auto pdef = std::make_shared<ob::ProblemDefinition>(si);
                pdef->addStartState(setup.simpleSetup->getProblemDefinition()->getStartState(0));
                auto goal = std::make_shared<errt::MultiGoalRegion>(si);
                goal->addGoal(setup.goalRegion->getGoal(g), setup.goalRegion->getGoalRadius(g));
                pdef->setGoal(goal);
                auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
                objective->setCostThreshold(firstSolution ? ob::Cost(std::numeric_limits<double>::infinity())
                                                          : ob::Cost(0.0));
                pdef->setOptimizationObjective(objective);
                auto rrt = std::make_shared<errt::SeededRRTstar>(si, static_cast<std::uint_fast32_t>(parameters.seed));
                rrt->setRange(parameters.range);
                rrt->setProblemDefinition(pdef);
                rrt->setup();
                const og::RRTstar *p = rrt.get();
                const unsigned int iterations = parameters.iter;
                if (rrt->solve(ob::PlannerTerminationCondition([p, iterations] {
                        return p->numIterations() >= iterations;
                    })) == ob::PlannerStatus::EXACT_SOLUTION)
                    ++reached;
            }
            rrtTimes.push_back(secondsSince(start));
            rrtReached += static_cast<double>(reached);
        }
        const double n = static_cast<double>(errtTimes.size());
        state.counters["errt"] = 1e3 * median(errtTimes);
        state.counters["rrtstar_x40"] = 1e3 * median(rrtTimes);
        state.counters["speedup"] = median(rrtTimes) / median(errtTimes);
        state.counters["errt_reached"] = errtReached / n;
        state.counters["rrtstar_reached"] = rrtReached / n;
        state.SetLabel(firstSolution ? "RRT* stops at its first solution" : "RRT* 1500 iterations per goal");
    }
    BENCHMARK(BM_FortyGoals)->Arg(0)->Arg(1)->Iterations(10)->Unit(benchmark::kMillisecond);
}  // namespace
