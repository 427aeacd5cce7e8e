// Micro-benchmarks of the planning map: validity checks, motion checks, ray traversal (against OctoMap's own
// castRay) and snapshot construction, on the paper's cave and on the large 100 x 100 x 20 m world.
#include "BenchmarkWorlds.h"

#include <errt/map/OctoMapValidityChecker.h>
#include <errt/map/PlanningMap.h>
#include <errt/map/VoxelMotionValidator.h>

#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <random>
#include <vector>

namespace
{
    constexpr double kRobotRadius = 0.4;

    const errt::World &worldFor(int which)
    {
        return which == 0 ? errt::bench::paperCaveWorld() : errt::bench::largeWorld();
    }

    const char *nameFor(int which)
    {
        return which == 0 ? "cave" : "large";
    }

    std::shared_ptr<const errt::PlanningMap> mapFor(int which)
    {
        static std::shared_ptr<const errt::PlanningMap> maps[2];
        if (!maps[which])
        {
            const errt::World &w = worldFor(which);
            errt::PlanningMap::Options o;
            o.robotRadius = kRobotRadius;
            maps[which] = std::make_shared<const errt::PlanningMap>(w.tree(), w.bounds(), o);
        }
        return maps[which];
    }

    std::vector<Eigen::Vector3d> randomPoints(const errt::Bounds &b, std::size_t n, std::uint32_t seed)
    {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        std::vector<Eigen::Vector3d> pts(n);
        for (auto &p : pts)
            p = b.min + Eigen::Vector3d(u(rng), u(rng), u(rng)).cwiseProduct(b.size());
        return pts;
    }

    /** Random free points (robot sphere clear) of the map. */
    std::vector<Eigen::Vector3d> freePoints(const errt::PlanningMap &map, std::size_t n, std::uint32_t seed)
    {
        std::vector<Eigen::Vector3d> out;
        for (const auto &p : randomPoints(map.bounds(), 50 * n, seed))
            if (map.isSphereFree(p) && out.size() < n)
                out.push_back(p);
        return out;
    }

    void BM_ValidityCheck(benchmark::State &state)
    {
        const int which = static_cast<int>(state.range(0));
        const errt::World &w = worldFor(which);
        auto space = std::make_shared<ompl::base::RealVectorStateSpace>(3);
        ompl::base::RealVectorBounds rb(3);
        for (int i = 0; i < 3; ++i)
        {
            rb.setLow(i, w.bounds().min[i]);
            rb.setHigh(i, w.bounds().max[i]);
        }
        space->setBounds(rb);
        auto si = std::make_shared<ompl::base::SpaceInformation>(space);
        errt::OctoMapValidityChecker checker(si, mapFor(which));
        const auto pts = randomPoints(w.bounds(), 1 << 16, 1);
        std::vector<ompl::base::State *> states(pts.size());
        for (std::size_t i = 0; i < pts.size(); ++i)
        {
            states[i] = space->allocState();
            auto *v = states[i]->as<ompl::base::RealVectorStateSpace::StateType>()->values;
            v[0] = pts[i].x();
            v[1] = pts[i].y();
            v[2] = pts[i].z();
        }
        std::size_t i = 0, valid = 0;
        for (auto _ : state)
        {
            valid += checker.isValid(states[i]);
            i = (i + 1) & (states.size() - 1);
        }
        benchmark::DoNotOptimize(valid);
        state.SetItemsProcessed(state.iterations());
        state.SetLabel(nameFor(which));
        for (auto *s : states)
            space->freeState(s);
    }
    BENCHMARK(BM_ValidityCheck)->Arg(0)->Arg(1);

    void BM_MotionCheck(benchmark::State &state)
    {
        const int which = static_cast<int>(state.range(0));
        const double length = static_cast<double>(state.range(1)) / 10.0;
        auto map = mapFor(which);
        const auto starts = freePoints(*map, 4096, 2);
        std::mt19937 rng(3);
        std::normal_distribution<double> n(0.0, 1.0);
        std::vector<Eigen::Vector3d> ends(starts.size());
        for (std::size_t i = 0; i < starts.size(); ++i)
            ends[i] = starts[i] + Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized() * length;
        std::size_t i = 0, valid = 0;
        for (auto _ : state)
        {
            valid += map->isSegmentFree(starts[i], ends[i]);
            i = (i + 1) % starts.size();
        }
        benchmark::DoNotOptimize(valid);
        state.SetItemsProcessed(state.iterations());
        state.SetLabel(std::string(nameFor(which)) + " valid " +
                       std::to_string(static_cast<int>(100.0 * valid / std::max<std::size_t>(1, state.iterations()))) +
                       "%");
    }
    BENCHMARK(BM_MotionCheck)->Args({0, 10})->Args({0, 30})->Args({1, 10})->Args({1, 30});

    struct Rays
    {
        std::vector<Eigen::Vector3d> from, to;
    };

    /** Rays from free points to random points within @p range (the sensor's reach). */
    Rays sensorRays(const errt::PlanningMap &map, double range)
    {
        Rays r;
        r.from = freePoints(map, 4096, 4);
        std::mt19937 rng(5);
        std::normal_distribution<double> n(0.0, 1.0);
        std::uniform_real_distribution<double> len(0.5 * range, range);
        for (const auto &p : r.from)
            r.to.push_back(p + Eigen::Vector3d(n(rng), n(rng), 0.25 * n(rng)).normalized() * len(rng));
        return r;
    }

    void BM_RayTraversal(benchmark::State &state)
    {
        const int which = static_cast<int>(state.range(0));
        auto map = mapFor(which);
        const Rays rays = sensorRays(*map, which == 0 ? 6.0 : 10.0);
        std::size_t i = 0, cells = 0;
        for (auto _ : state)
        {
            // Occupied voxels only, so that rays run their full length through known and unknown space.
            const errt::RayHit hit = map->castRay(rays.from[i], rays.to[i], false, true);
            cells += hit.cellsVisited;
            i = (i + 1) % rays.from.size();
        }
        state.counters["cells/s"] = benchmark::Counter(static_cast<double>(cells), benchmark::Counter::kIsRate);
        state.counters["cells/ray"] = static_cast<double>(cells) / state.iterations();
        state.SetItemsProcessed(state.iterations());
        state.SetLabel(nameFor(which));
    }
    BENCHMARK(BM_RayTraversal)->Arg(0)->Arg(1);

    /**
     * Per-voxel throughput on long rays: the large world 30 % explored, rays of 10-30 m from known free points,
     * unknown voxels not blocking (occupied ones still do), so rays run far through unknown space.
     */
    void BM_RayTraversalLong(benchmark::State &state)
    {
        errt::PlanningMap::Options o;
        o.robotRadius = kRobotRadius;
        const errt::PlanningMap map(errt::bench::largeWorldExplored(30), errt::bench::largeWorld().bounds(), o);
        Rays rays = sensorRays(map, 30.0);
        for (std::size_t i = 0; i < rays.to.size(); ++i)
            rays.to[i] = rays.to[i].cwiseMax(map.bounds().min).cwiseMin(map.bounds().max);
        std::size_t i = 0, cells = 0;
        for (auto _ : state)
        {
            const errt::RayHit hit = map.castRay(rays.from[i], rays.to[i], false, true);
            cells += hit.cellsVisited;
            i = (i + 1) % rays.from.size();
        }
        state.counters["cells/s"] = benchmark::Counter(static_cast<double>(cells), benchmark::Counter::kIsRate);
        state.counters["cells/ray"] = static_cast<double>(cells) / state.iterations();
        state.SetItemsProcessed(state.iterations());
    }
    BENCHMARK(BM_RayTraversalLong);

    void BM_OctoMapCastRay(benchmark::State &state)
    {
        const int which = static_cast<int>(state.range(0));
        auto map = mapFor(which);
        const auto &tree = *worldFor(which).tree();
        const Rays rays = sensorRays(*map, which == 0 ? 6.0 : 10.0);
        std::size_t i = 0, hits = 0;
        octomap::point3d end;
        for (auto _ : state)
        {
            const Eigen::Vector3d d = rays.to[i] - rays.from[i];
            hits += tree.castRay(octomap::point3d(rays.from[i].x(), rays.from[i].y(), rays.from[i].z()),
                                 octomap::point3d(d.x(), d.y(), d.z()), end, true, d.norm());
            i = (i + 1) % rays.from.size();
        }
        benchmark::DoNotOptimize(hits);
        state.SetItemsProcessed(state.iterations());
        state.SetLabel(nameFor(which));
    }
    BENCHMARK(BM_OctoMapCastRay)->Arg(0)->Arg(1);

    void BM_SnapshotBuild(benchmark::State &state)
    {
        const int which = static_cast<int>(state.range(0));
        const errt::World &w = worldFor(which);
        errt::PlanningMap::Options o;
        o.robotRadius = kRobotRadius;
        for (auto _ : state)
        {
            errt::PlanningMap map(w.tree(), w.bounds(), o);
            benchmark::DoNotOptimize(map.voxelCount());
        }
        state.SetLabel(std::string(nameFor(which)) + " " + std::to_string(mapFor(which)->voxelCount()) + " voxels");
        state.SetItemsProcessed(state.iterations());
    }
    BENCHMARK(BM_SnapshotBuild)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
}  // namespace
