// Micro-benchmarks of one call of each exploration baseline on the paper's cave (27 x 27 x 4 m at 1 m, r_s = 6 m),
// about 30 % explored (bench::paperCaveExplored(30)), from the world's start, robot radius 0.4 m:
//  - BM_NbvPlannerCall: one errt::NBVPlanner::solve() with the default parameters (step 1 m, lambda 0.25, N = 15,
//    N_tot = 200), a fresh planner with a new seed per iteration;
//  - BM_FrontierPlanCall: one errt::FrontierSelector::plan() (rank 40 goals by gain / (d + 1 m), then stock RRT*
//    for 1500 iterations, range 1.5 m, to the best reachable one), the goals generated once beforehand.
// The map snapshot, its visibility index and the space information are built once, outside the timing (they are
// shared with the rest of the planning call; see BM_GoalGeneration and friends for their cost).
#include "BenchmarkWorlds.h"

#include <errt/exploration/GoalGenerator.h>
#include <errt/map/OctoMapValidityChecker.h>
#include <errt/map/PlanningMap.h>
#include <errt/map/VoxelMotionValidator.h>
#include <errt/planners/FrontierSelector.h>
#include <errt/planners/SeededRealVectorSampler.h>
#include <errt/planners/NBVPlanner.h>
#include <errt/sensor/LidarModel.h>
#include <errt/sensor/SensorVisibility.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>

#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

namespace ob = ompl::base;

namespace
{
    struct BaselineScene
    {
        std::shared_ptr<const errt::PlanningMap> map;
        std::shared_ptr<const errt::SensorVisibility> visibility;
        ob::SpaceInformationPtr si;
        Eigen::Vector3d start;
        std::vector<Eigen::Vector3d> goals;
    };

    const BaselineScene &scene()
    {
        static const BaselineScene s = [] {
            BaselineScene out;
            const errt::World &world = errt::bench::paperCaveWorld();
            errt::PlanningMap::Options o;
            o.robotRadius = 0.4;
            o.unknownIsObstacle = true;
            out.map = std::make_shared<const errt::PlanningMap>(errt::bench::paperCaveExplored(30), world.bounds(), o);
            out.visibility =
                std::make_shared<const errt::SensorVisibility>(out.map, std::make_shared<const errt::LidarModel>());
            auto space = std::make_shared<ob::RealVectorStateSpace>(3);
            ob::RealVectorBounds b(3);
            for (unsigned int i = 0; i < 3; ++i)
            {
                b.setLow(i, world.bounds().min[i]);
                b.setHigh(i, world.bounds().max[i]);
            }
            space->setBounds(b);
            out.si = std::make_shared<ob::SpaceInformation>(space);
            out.si->setStateValidityChecker(std::make_shared<errt::OctoMapValidityChecker>(out.si, out.map));
            out.si->setMotionValidator(std::make_shared<errt::VoxelMotionValidator>(out.si, out.map));
            out.si->setup();
            out.start = *world.start();
            errt::GoalGenerator::Options g;
            g.goalCount = 40;
            out.goals = errt::GoalGenerator(out.visibility, g).generate(out.start, 1).goals;
            return out;
        }();
        return s;
    }

    void BM_NbvPlannerCall(benchmark::State &state)
    {
        const BaselineScene &s = scene();
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        std::uint64_t seed = 1;
        double nodes = 0.0, samples = 0.0, edges = 0.0, selected = 0.0, runs = 0.0;
        for (auto _ : state)
        {
            auto pdef = std::make_shared<ob::ProblemDefinition>(s.si);
            ob::ScopedState<ob::RealVectorStateSpace> start(s.si);
            for (unsigned int i = 0; i < 3; ++i)
                start[i] = s.start[i];
            pdef->addStartState(start);
            errt::NBVPlanner planner(s.si, s.visibility);
            planner.setSeed(seed++);
            planner.setProblemDefinition(pdef);
            const ob::PlannerStatus status = planner.solve(ob::plannerNonTerminatingCondition());
            benchmark::DoNotOptimize(status);
            nodes += static_cast<double>(planner.getTree().size() - 1);
            samples += static_cast<double>(planner.getIterationCount());
            edges += static_cast<double>(planner.getBestBranch().size()) - 1.0;
            selected += planner.getOutcome() == errt::NBVPlanner::Outcome::Selected ? 1.0 : 0.0;
            runs += 1.0;
        }
        state.counters["nodes"] = nodes / runs;
        state.counters["samples"] = samples / runs;
        state.counters["branchEdges"] = edges / runs;
        state.counters["selected"] = selected / runs;
    }
    BENCHMARK(BM_NbvPlannerCall)->Unit(benchmark::kMillisecond);

    void BM_FrontierPlanCall(benchmark::State &state)
    {
        const BaselineScene &s = scene();
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        double tries = 0.0, reached = 0.0, length = 0.0, runs = 0.0;
        std::uint64_t k = 0;
        for (auto _ : state)
        {
            // Seeds 1-5 in turn: RRT*'s own choices and the space's samples, so the figures repeat run to run.
            errt::FrontierSelector::Options options;
            options.seed = 1 + k++ % 5;
            errt::SeededRealVectorSampler::seedSpace(s.si->getStateSpace(),
                                                     static_cast<std::uint_fast32_t>(options.seed));
            const errt::FrontierSelector selector(s.visibility, options);
            const errt::FrontierSelector::Result r = selector.plan(s.si, s.start, s.goals);
            benchmark::DoNotOptimize(r.path.data());
            tries += static_cast<double>(r.tries);
            reached += r.status == errt::FrontierSelector::Status::Reached ? 1.0 : 0.0;
            length += r.length;
            runs += 1.0;
        }
        state.counters["goals"] = static_cast<double>(s.goals.size());
        state.counters["tries"] = tries / runs;
        state.counters["reached"] = reached / runs;
        state.counters["pathLength"] = length / runs;
    }
    BENCHMARK(BM_FrontierPlanCall)->Unit(benchmark::kMillisecond);
}  // namespace
