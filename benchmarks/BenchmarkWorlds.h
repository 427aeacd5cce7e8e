#pragma once
// Standard worlds for the micro-benchmarks: the paper's cave and the large 100 x 100 x 20 m cave, each generated
// once per process, and deterministic partly explored snapshots of them.

#include <errt/world/CaveGenerator.h>
#include <errt/world/CaveOptions.h>
#include <errt/world/World.h>

#include <octomap/OcTree.h>

#include <array>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>

namespace errt::bench
{
    /** @brief The paper's evaluation cave: 27 x 27 x 4 m at 1 m, seed 1. */
    inline const errt::World &paperCaveWorld()
    {
        static const errt::World world = errt::CaveGenerator(errt::CaveOptions::paperCave(1)).generate();
        return world;
    }

    /** @brief The large benchmark cave: 100 x 100 x 20 m at 0.5 m, seed 1. */
    inline const errt::World &largeWorld()
    {
        static const errt::World world = errt::CaveGenerator(errt::CaveOptions::largeBenchmark(1)).generate();
        return world;
    }

    /**
     * @brief A partly explored copy of @p world: about @p fraction of its free voxels known (flood fill from the
     * start, plus the walls next to them), the rest unknown. See errt::World::partiallyKnown().
     */
    inline std::shared_ptr<const octomap::OcTree> partlyExplored(const errt::World &world, double fraction)
    {
        return world.partiallyKnown(fraction);
    }

    /** @brief Index of a standard explored percentage (10, 30 or 60). */
    inline std::size_t exploredIndex(int percent)
    {
        switch (percent)
        {
            case 10:
                return 0;
            case 30:
                return 1;
            case 60:
                return 2;
            default:
                throw std::invalid_argument("explored percentage " + std::to_string(percent) +
                                            " is not one of 10, 30, 60");
        }
    }

    /** @brief The paper cave with 10, 30 or 60 % of its free space explored (computed once). */
    inline const std::shared_ptr<const octomap::OcTree> &paperCaveExplored(int percent)
    {
        static const std::array<std::shared_ptr<const octomap::OcTree>, 3> snapshots = {
            partlyExplored(paperCaveWorld(), 0.1), partlyExplored(paperCaveWorld(), 0.3),
            partlyExplored(paperCaveWorld(), 0.6)};
        return snapshots[exploredIndex(percent)];
    }

    /** @brief The large cave with 10, 30 or 60 % of its free space explored (computed once). */
    inline const std::shared_ptr<const octomap::OcTree> &largeWorldExplored(int percent)
    {
        static const std::array<std::shared_ptr<const octomap::OcTree>, 3> snapshots = {
            partlyExplored(largeWorld(), 0.1), partlyExplored(largeWorld(), 0.3), partlyExplored(largeWorld(), 0.6)};
        return snapshots[exploredIndex(percent)];
    }
}  // namespace errt::bench
