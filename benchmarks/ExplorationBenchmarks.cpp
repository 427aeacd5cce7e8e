// Micro-benchmarks of goal generation (Algorithm 1) and information gain (Algorithm 2) on the paper's cave
// (27 x 27 x 4 m at 1 m, r_s = 6 m) and on the large world (100 x 100 x 20 m at 0.5 m, r_s = 10 m), both about
// 30 % explored: the known part is a flood fill from the start (bench::paperCaveExplored(30),
// bench::largeWorldExplored(30)).
//
// Candidate paths are built like ERRT's: an RRT grown from the start in known free space, 40 of its vertices
// taken as goals, the root-to-goal branches interpolated every 0.75 m per segment (as
// InformationGainObjective::pathPoints does), so that they share prefixes exactly as tree branches do.
#include "BenchmarkStatistics.h"
#include "BenchmarkWorlds.h"

#include <errt/exploration/GoalGenerator.h>
#include <errt/exploration/InformationGain.h>
#include <errt/map/PlanningMap.h>
#include <errt/nmpc/UavModel.h>
#include <errt/planners/ExplorationEvaluator.h>
#include <errt/planners/ExplorationProblem.h>
#include <errt/sensor/LidarModel.h>
#include <errt/sensor/SensorVisibility.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <random>
#include <set>
#include <tuple>
#include <vector>

namespace
{
    using errt::bench::median;

    constexpr double kRobotRadius = 0.4;
    constexpr int kExploredPercent = 30;
    constexpr double kSpacing = 0.75;
    constexpr std::size_t kCandidates = 40;
    constexpr std::size_t kPointsWanted = 30;

    /** Everything one benchmark world needs, built once. */
    struct Scene
    {
        std::shared_ptr<const errt::PlanningMap> map;
        std::shared_ptr<const errt::LidarModel> lidar;
        std::shared_ptr<const errt::SensorVisibility> visibility;
        Eigen::Vector3d start;  // the world's start
        Eigen::Vector3d robot;  // where the planner is called
        std::vector<std::vector<Eigen::Vector3d>> candidates;
        std::size_t distinctPoints{0};
        std::size_t goalBranches{0};  // candidates that end at a generated goal
    };

    /** Points of the branch root -> node, interpolated every kSpacing per segment. */
    std::vector<Eigen::Vector3d> branchPoints(const std::vector<Eigen::Vector3d> &nodes, const std::vector<int> &parent,
                                              int node)
    {
        std::vector<int> chain;
        for (int n = node; n >= 0; n = parent[n])
            chain.push_back(n);
        std::reverse(chain.begin(), chain.end());
        std::vector<Eigen::Vector3d> pts;
        for (std::size_t i = 0; i + 1 < chain.size(); ++i)
        {
            const Eigen::Vector3d a = nodes[chain[i]], d = nodes[chain[i + 1]] - a;
            const auto pieces =
                std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(d.norm() / kSpacing - 1e-9)));
            for (std::size_t k = 0; k < pieces; ++k)
                pts.push_back(a + (static_cast<double>(k) / static_cast<double>(pieces)) * d);
        }
        pts.push_back(nodes[chain.back()]);
        return pts;
    }

    /**
     * Candidate branches like ERRT's: 40 goals from the GoalGenerator (in a local box around the robot), an RRT
     * grown from @p robot in known free space with goal biasing, and the branches to the goals it reached (topped
     * up with branches of about kPointsWanted points when fewer than 40 goals were reached).
     */
    std::vector<std::vector<Eigen::Vector3d>> candidatePaths(const std::shared_ptr<const errt::SensorVisibility> &vis,
                                                             const Eigen::Vector3d &robot, double localBox,
                                                             double minDistance, std::size_t &goalBranches)
    {
        const errt::PlanningMap &map = vis->map();
        errt::GoalGenerator::Options go;
        go.goalCount = kCandidates;
        go.minRobotDistance = minDistance;
        go.minGoalSpacing = 1.0;
        go.useLocalBox = true;
        go.localBoxHalfExtent = Eigen::Vector3d::Constant(localBox);
        const auto goals = errt::GoalGenerator(vis, go).generate(robot, 7).goals;

        std::mt19937 rng(42);
        std::uniform_real_distribution<double> u(-0.5, 0.5), u01(0.0, 1.0);
        std::vector<Eigen::Vector3d> nodes{robot};
        std::vector<int> parent{-1};
        std::vector<int> goalNode(goals.size(), -1);
        // Samples in the known free voxels of the local box (unknown space blocks the robot).
        std::vector<std::size_t> freeVoxels;
        for (std::size_t i = 0; i < map.voxelCount(); ++i)
            if (map.states()[i] == static_cast<std::uint8_t>(errt::VoxelState::Free) &&
                (map.centerOf(map.voxelAt(i)) - robot).cwiseAbs().maxCoeff() <= localBox)
                freeVoxels.push_back(i);
        std::size_t nextGoal = 0, reached = 0;
        for (int it = 0; it < 60000 && nodes.size() < 6000 && reached < goals.size(); ++it)
        {
            Eigen::Vector3d q;
            if (u01(rng) < 0.3 && !goals.empty())
            {
                while (goalNode[nextGoal % goals.size()] >= 0)
                    ++nextGoal;
                q = goals[nextGoal++ % goals.size()];
            }
            else
                q = map.centerOf(map.voxelAt(freeVoxels[rng() % freeVoxels.size()])) +
                    map.resolution() * Eigen::Vector3d(u(rng), u(rng), u(rng));
            std::size_t best = 0;
            for (std::size_t i = 1; i < nodes.size(); ++i)
                if ((nodes[i] - q).squaredNorm() < (nodes[best] - q).squaredNorm())
                    best = i;
            Eigen::Vector3d d = q - nodes[best];
            if (d.norm() > 1.5)
                d *= 1.5 / d.norm();
            const Eigen::Vector3d p = nodes[best] + d;
            if (d.norm() < 1e-6 || !map.isSphereFree(p) || !map.isSegmentFree(nodes[best], p))
                continue;
            nodes.push_back(p);
            parent.push_back(static_cast<int>(best));
            for (std::size_t g = 0; g < goals.size(); ++g)
                if (goalNode[g] < 0 && (goals[g] - p).norm() <= 1.5 && map.isSegmentFree(p, goals[g]))
                {
                    nodes.push_back(goals[g]);
                    parent.push_back(static_cast<int>(nodes.size()) - 2);
                    goalNode[g] = static_cast<int>(nodes.size()) - 1;
                    ++reached;
                }
        }
        std::vector<std::vector<Eigen::Vector3d>> out;
        for (const int n : goalNode)
            if (n >= 0)
                out.push_back(branchPoints(nodes, parent, n));
        goalBranches = out.size();
        // Top up with branches of about kPointsWanted points, in a random order.
        std::vector<std::pair<std::size_t, int>> byPoints;
        for (std::size_t i = 1; i < nodes.size(); ++i)
        {
            const std::size_t n = branchPoints(nodes, parent, static_cast<int>(i)).size();
            const std::size_t off = n > kPointsWanted ? n - kPointsWanted : kPointsWanted - n;
            byPoints.push_back({off * 1000000 + (rng() % 1000000), static_cast<int>(i)});
        }
        std::sort(byPoints.begin(), byPoints.end());
        for (std::size_t i = 0; i < byPoints.size() && out.size() < kCandidates; ++i)
            out.push_back(branchPoints(nodes, parent, byPoints[i].second));
        return out;
    }

    const Scene &sceneFor(int which)
    {
        static std::unique_ptr<Scene> scenes[2];
        if (!scenes[which])
        {
            const errt::World &w = which == 0 ? errt::bench::paperCaveWorld() : errt::bench::largeWorld();
            const auto &explored = which == 0 ? errt::bench::paperCaveExplored(kExploredPercent)
                                              : errt::bench::largeWorldExplored(kExploredPercent);
            auto s = std::make_unique<Scene>();
            s->start = *w.start();
            errt::PlanningMap::Options o;
            o.robotRadius = kRobotRadius;
            s->map = std::make_shared<const errt::PlanningMap>(explored, w.bounds(), o);
            s->lidar = std::make_shared<const errt::LidarModel>(which == 0 ? 6.0 : 10.0);
            s->visibility = std::make_shared<const errt::SensorVisibility>(s->map, s->lidar);
            // The robot stands at a viewpoint (as after reaching a goal): the first goal generated from the start.
            errt::GoalGenerator::Options one;
            one.goalCount = 1;
            s->robot = errt::GoalGenerator(s->visibility, one).generate(s->start, 1).goals.at(0);
            // Goals 2 to 12 m (cave, r_s = 6 m) or 6 to 20 m (large world, r_s = 10 m) from the robot.
            s->candidates = which == 0 ? candidatePaths(s->visibility, s->robot, 12.0, 2.0, s->goalBranches)
                                       : candidatePaths(s->visibility, s->robot, 20.0, 6.0, s->goalBranches);
            std::set<std::tuple<double, double, double>> distinct;
            for (const auto &path : s->candidates)
                for (const auto &p : path)
                    distinct.insert({p.x(), p.y(), p.z()});
            s->distinctPoints = distinct.size();
            scenes[which] = std::move(s);
        }
        return *scenes[which];
    }

    void addSceneCounters(benchmark::State &state, const Scene &s)
    {
        std::size_t points = 0;
        for (const auto &p : s.candidates)
            points += p.size();
        state.counters["paths"] = static_cast<double>(s.candidates.size());
        state.counters["toGoals"] = static_cast<double>(s.goalBranches);
        state.counters["points/path"] = static_cast<double>(points) / std::max<std::size_t>(1, s.candidates.size());
        state.counters["distinctPoints"] = static_cast<double>(s.distinctPoints);
        state.counters["frontier"] = static_cast<double>(s.visibility->frontierCount());
        state.counters["unknown%"] = 100.0 * s.map->count(errt::VoxelState::Unknown) / s.map->voxelCount();
    }

    /**
     * n_goal = 40 goals (robot sphere clear, seeing unknown space, >= 1 m from the robot, >= 0.2 m apart), a new
     * seed per iteration; second argument 1: sampling in a 12 m local box first.
     */
    void BM_GoalGeneration(benchmark::State &state)
    {
        const Scene &s = sceneFor(static_cast<int>(state.range(0)));
        errt::GoalGenerator::Options o;
        o.goalCount = 40;
        o.minRobotDistance = 1.0;
        o.minGoalSpacing = 0.2;
        o.useLocalBox = state.range(1) != 0;
        o.localBoxHalfExtent = Eigen::Vector3d(12.0, 12.0, 12.0);
        const errt::GoalGenerator gen(s.visibility, o);
        std::uint64_t seed = 1;
        std::size_t attempts = 0, goals = 0, calls = 0;
        for (auto _ : state)
        {
            const auto r = gen.generate(s.robot, seed++);
            attempts += r.attempts;
            goals += r.goals.size();
            ++calls;
            benchmark::DoNotOptimize(r.goals.data());
        }
        state.counters["attempts"] = static_cast<double>(attempts) / calls;
        state.counters["goals"] = static_cast<double>(goals) / calls;
    }
    BENCHMARK(BM_GoalGeneration)->Args({0, 0})->Args({0, 1})->Args({1, 0})->Args({1, 1})->Unit(benchmark::kMillisecond);

    /** Frontier index of a map snapshot (SensorVisibility construction), once per planner call. */
    void BM_FrontierIndex(benchmark::State &state)
    {
        const Scene &s = sceneFor(static_cast<int>(state.range(0)));
        for (auto _ : state)
        {
            errt::SensorVisibility v(s.map, s.lidar);
            benchmark::DoNotOptimize(v.frontierCount());
        }
    }
    BENCHMARK(BM_FrontierIndex)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

    /** GoalGenerator construction (list of the free voxels in bounds), once per planner call. */
    void BM_GoalGeneratorSetup(benchmark::State &state)
    {
        const Scene &s = sceneFor(static_cast<int>(state.range(0)));
        for (auto _ : state)
        {
            errt::GoalGenerator gen(s.visibility);
            benchmark::DoNotOptimize(&gen);
        }
    }
    BENCHMARK(BM_GoalGeneratorSetup)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

    /**
     * Gain of the 40 candidates from a cold cache: what one planner call pays (a new InformationGain per map
     * snapshot). Also reports the ray traversal rate during the gain (cells/s).
     */
    void BM_CandidateGains(benchmark::State &state)
    {
        const Scene &s = sceneFor(static_cast<int>(state.range(0)));
        std::size_t rays = 0, cells = 0, computed = 0, total = 0;
        for (auto _ : state)
        {
            errt::InformationGain gain(s.visibility);
            const auto g = gain.gains(s.candidates);
            benchmark::DoNotOptimize(g.data());
            const auto st = gain.stats();
            rays += st.rays;
            cells += st.cells;
            computed += st.pointsComputed;
            total += std::accumulate(g.begin(), g.end(), std::size_t{0});
        }
        const double n = static_cast<double>(state.iterations());
        addSceneCounters(state, s);
        state.counters["rays"] = rays / n;
        state.counters["cells/ray"] = static_cast<double>(cells) / std::max<std::size_t>(1, rays);
        state.counters["pointsRayCast"] = computed / n;
        state.counters["meanGain"] = total / n / std::max<std::size_t>(1, s.candidates.size());
        state.counters["cells/s"] = benchmark::Counter(static_cast<double>(cells), benchmark::Counter::kIsRate);
        state.counters["rays/s"] = benchmark::Counter(static_cast<double>(rays), benchmark::Counter::kIsRate);
    }
    BENCHMARK(BM_CandidateGains)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

    /** The same 40 candidates with a warm cache: only the de-duplicating unions (voxel sets included). */
    void BM_CandidateGainsWarm(benchmark::State &state)
    {
        const Scene &s = sceneFor(static_cast<int>(state.range(0)));
        errt::InformationGain gain(s.visibility);
        gain.gains(s.candidates);
        for (auto _ : state)
        {
            const auto r = gain.evaluateAll(s.candidates);
            benchmark::DoNotOptimize(r.data());
        }
    }
    BENCHMARK(BM_CandidateGainsWarm)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

    /** The 40 candidates without any sharing (cache off): every point of every path is ray-cast. */
    void BM_CandidateGainsNoCache(benchmark::State &state)
    {
        const Scene &s = sceneFor(static_cast<int>(state.range(0)));
        errt::InformationGain::Options o;
        o.cacheCapacity = 0;
        errt::InformationGain gain(s.visibility, o);
        for (auto _ : state)
        {
            const auto g = gain.gains(s.candidates);
            benchmark::DoNotOptimize(g.data());
        }
    }
    BENCHMARK(BM_CandidateGainsNoCache)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
    /**
     * Ray traversal alone, on exactly the rays the candidates' gain casts (every distinct point to every frontier
     * voxel centre in view): PlanningMap::castRay throughput in cells/s.
     */
    void BM_GainRays(benchmark::State &state)
    {
        const Scene &s = sceneFor(static_cast<int>(state.range(0)));
        const errt::PlanningMap &map = *s.map;
        std::set<std::tuple<double, double, double>> seen;
        std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> rays;
        for (const auto &path : s.candidates)
            for (const auto &p : path)
            {
                if (!seen.insert({p.x(), p.y(), p.z()}).second)
                    continue;
                const errt::Bounds b = s.lidar->viewBounds(p);
                const Eigen::Vector3d h = Eigen::Vector3d::Constant(map.resolution());
                map.forEachUnknownInBox(b.min - h, b.max + h, [&](const Eigen::Vector3i &v) {
                    if (s.visibility->isFrontier(v) && s.lidar->inView(p, map.centerOf(v)))
                        rays.push_back({p, map.centerOf(v)});
                });
            }
        std::size_t cells = 0, blocked = 0;
        for (auto _ : state)
            for (const auto &r : rays)
            {
                const errt::RayHit hit = map.castRay(r.first, r.second, true, false);
                cells += hit.cellsVisited;
                blocked += hit.blocked;
            }
        benchmark::DoNotOptimize(blocked);
        state.counters["rays"] = static_cast<double>(rays.size());
        state.counters["cells/ray"] =
            static_cast<double>(cells) / std::max<double>(1.0, static_cast<double>(rays.size()) * state.iterations());
        state.counters["cells/s"] = benchmark::Counter(static_cast<double>(cells), benchmark::Counter::kIsRate);
        state.counters["rays/s"] =
            benchmark::Counter(static_cast<double>(rays.size()) * state.iterations(), benchmark::Counter::kIsRate);
    }
    BENCHMARK(BM_GainRays)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

    /**
     * For comparison: the visible sets of the candidates' distinct points computed the direct way, one ray to
     * every unknown voxel in view (no frontier pruning). Same result, many more rays.
     */
    void BM_DistinctPointsAllUnknownRays(benchmark::State &state)
    {
        const Scene &s = sceneFor(static_cast<int>(state.range(0)));
        const errt::PlanningMap &map = *s.map;
        std::set<std::tuple<double, double, double>> seen;
        std::vector<Eigen::Vector3d> points;
        for (const auto &path : s.candidates)
            for (const auto &p : path)
                if (seen.insert({p.x(), p.y(), p.z()}).second)
                    points.push_back(p);
        std::size_t rays = 0, visible = 0;
        for (auto _ : state)
            for (const auto &p : points)
            {
                const errt::Bounds b = s.lidar->viewBounds(p);
                map.forEachUnknownInCylinder(p, s.lidar->range(), b.min.z(), b.max.z(), [&](const Eigen::Vector3i &v) {
                    if (!s.lidar->inView(p, map.centerOf(v)))
                        return;
                    ++rays;
                    visible += map.hasLineOfSight(p, v);
                });
            }
        state.counters["rays"] = static_cast<double>(rays) / state.iterations();
        state.counters["visible"] = static_cast<double>(visible) / state.iterations();
    }
    BENCHMARK(BM_DistinctPointsAllUnknownRays)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

    /**
     * One exploration call (errt::ExplorationProblem::solve, ERRT) at the paper's configuration: 1500 iterations,
     * 40 goals, n_p = 50, r_s = 6 m, on the paper cave 30 % explored, the robot at rest at the cave's start; seeds
     * 1..10 in turn, default NMPC options (frontal solver, 2 threads). Counters: medians over the calls of the whole
     * call and of its NMPC stage [ms], NMPC solves per call.
     */
    void BM_ExplorationCall(benchmark::State &state)
    {
        const errt::World &world = errt::bench::paperCaveWorld();
        const auto &known = errt::bench::paperCaveExplored(30);
        const Eigen::VectorXd x0 = errt::ExplorationProblem::uavState(*world.start());
        errt::ExplorationProblem problem;
        errt::ExplorationProblem::Parameters parameters;
        std::vector<double> totals, nmpc;
        double solves = 0.0;
        std::uint64_t seed = 0;
        for (auto _ : state)
        {
            parameters.seed = 1 + seed++ % 10;
            const errt::ExplorationProblem::Result r = problem.solve(known, world.bounds(), x0, parameters);
            benchmark::DoNotOptimize(r.selected);
            totals.push_back(r.times.total);
            nmpc.push_back(r.times.nmpc);
            solves += static_cast<double>(r.nmpcSolves);
        }
        state.counters["call_median_ms"] = 1e3 * median(totals);
        state.counters["nmpc_median_ms"] = 1e3 * median(nmpc);
        state.counters["solves_per_call"] = totals.empty() ? 0.0 : solves / static_cast<double>(totals.size());
    }
    BENCHMARK(BM_ExplorationCall)->Iterations(20)->Unit(benchmark::kMillisecond);

    /**
     * The NMPC stage of the calls of BM_ExplorationCall (their candidates, seeds 1..10), evaluated again by an
     * errt::ExplorationEvaluator with the paper's weights, for an A/B of the NMPC options in one run. Args: NMPC
     * threads, linear solver (0 frontal, 1 MUMPS), pruning (0/1). Counters: median NMPC stage per call [ms], NMPC
     * solves per call.
     */
    void BM_ExplorationNmpcStage(benchmark::State &state)
    {
        const errt::World &world = errt::bench::paperCaveWorld();
        const auto &known = errt::bench::paperCaveExplored(30);
        const Eigen::VectorXd x0 = errt::ExplorationProblem::uavState(*world.start());
        static std::vector<std::vector<errt::Candidate>> calls;
        if (calls.empty())
        {
            errt::ExplorationProblem problem;
            errt::ExplorationProblem::Parameters parameters;
            for (std::uint64_t seed = 1; seed <= 10; ++seed)
            {
                parameters.seed = seed;
                calls.push_back(problem.solve(known, world.bounds(), x0, parameters).candidates);
            }
        }
        errt::PlanningMap::Options mapOptions;
        mapOptions.robotRadius = kRobotRadius;
        const auto map = std::make_shared<const errt::PlanningMap>(known, world.bounds(), mapOptions);
        const auto gain = std::make_shared<const errt::InformationGain>(
            std::make_shared<const errt::SensorVisibility>(map, std::make_shared<const errt::LidarModel>(6.0)));
        errt::NmpcOptions options;
        options.threads = static_cast<unsigned int>(state.range(0));
        options.linearSolver =
            state.range(1) == 0 ? errt::NmpcOptions::LinearSolver::Frontal : errt::NmpcOptions::LinearSolver::Mumps;
        auto solver = std::make_shared<errt::NmpcSolver>(std::make_shared<const errt::UavModel>(), options);
        errt::ExplorationEvaluator::Options evaluatorOptions;
        evaluatorOptions.pruning = state.range(2) != 0;
        errt::ExplorationEvaluator evaluator(gain, solver, x0, evaluatorOptions);
        std::vector<double> times;
        double solves = 0.0;
        std::size_t k = 0;
        for (auto _ : state)
        {
            std::vector<errt::Candidate> candidates = calls[k++ % calls.size()];
            evaluator.evaluate(candidates);
            benchmark::DoNotOptimize(evaluator.getSelected());
            times.push_back(evaluator.getStageTimes().nmpc);
            solves += static_cast<double>(evaluator.getSolveCount());
        }
        state.counters["nmpc_median_ms"] = 1e3 * median(times);
        state.counters["solves_per_call"] = times.empty() ? 0.0 : solves / static_cast<double>(times.size());
        state.SetLabel(std::to_string(state.range(0)) + " thread(s), " + (state.range(1) == 0 ? "frontal" : "mumps") +
                       (state.range(2) != 0 ? ", pruning" : ", full"));
    }
    BENCHMARK(BM_ExplorationNmpcStage)
        ->ArgNames({"threads", "solver", "pruning"})
        ->Args({2, 0, 1})
        ->Args({1, 0, 1})
        ->Args({1, 1, 1})
        ->Args({2, 0, 0})
        ->Args({1, 1, 0})
        ->Iterations(20)
        ->Unit(benchmark::kMillisecond);
}  // namespace
