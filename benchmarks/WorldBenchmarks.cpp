// Micro-benchmarks of the world layer: cave generation, .bt input/output, voxel counting, snapshots.

#include "BenchmarkWorlds.h"

#include <errt/world/VoxelCounts.h>
#include <errt/world/VoxelGrid.h>

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

namespace
{
    std::string benchmarkFile(const std::string &name)
    {
        return (std::filesystem::temp_directory_path() / ("errt_bench_" + name)).string();
    }

    void BM_GeneratePaperCave(benchmark::State &state)
    {
        std::uint64_t seed = 1;
        for (auto _ : state)
            benchmark::DoNotOptimize(errt::CaveGenerator(errt::CaveOptions::paperCave(seed++)).generate());
    }
    BENCHMARK(BM_GeneratePaperCave)->Unit(benchmark::kMicrosecond);

    void BM_GenerateLargeWorld(benchmark::State &state)
    {
        for (auto _ : state)
            benchmark::DoNotOptimize(errt::CaveGenerator(errt::CaveOptions::largeBenchmark(1)).generate());
        state.counters["voxels"] = 200.0 * 200.0 * 40.0;
    }
    BENCHMARK(BM_GenerateLargeWorld)->Unit(benchmark::kMillisecond);

    void BM_LoadBt(benchmark::State &state)
    {
        const errt::World &world = state.range(0) == 0 ? errt::bench::paperCaveWorld() : errt::bench::largeWorld();
        const std::string path = benchmarkFile(state.range(0) == 0 ? "paper.bt" : "large.bt");
        world.save(path);
        for (auto _ : state)
            benchmark::DoNotOptimize(errt::World::load(path));
        state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
        std::filesystem::remove(path);
    }
    BENCHMARK(BM_LoadBt)->Arg(0)->Arg(1)->ArgNames({"large"})->Unit(benchmark::kMillisecond);

    void BM_CountVoxelsLarge(benchmark::State &state)
    {
        const errt::World &world = errt::bench::largeWorld();
        const auto &tree = errt::bench::largeWorldExplored(30);
        for (auto _ : state)
            benchmark::DoNotOptimize(errt::countVoxels(*tree, world.bounds()));
    }
    BENCHMARK(BM_CountVoxelsLarge)->Unit(benchmark::kMicrosecond);

    void BM_WorldToGridLarge(benchmark::State &state)
    {
        const errt::World &world = errt::bench::largeWorld();
        for (auto _ : state)
            benchmark::DoNotOptimize(world.toGrid());
    }
    BENCHMARK(BM_WorldToGridLarge)->Unit(benchmark::kMillisecond);

    void BM_PartiallyKnownLarge(benchmark::State &state)
    {
        const errt::World &world = errt::bench::largeWorld();
        const double fraction = static_cast<double>(state.range(0)) / 100.0;
        for (auto _ : state)
            benchmark::DoNotOptimize(world.partiallyKnown(fraction));
    }
    BENCHMARK(BM_PartiallyKnownLarge)->Arg(10)->Arg(30)->Arg(60)->ArgNames({"percent"})->Unit(benchmark::kMillisecond);
}  // namespace
