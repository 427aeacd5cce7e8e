#pragma once

#include <errt/world/World.h>

#include <Eigen/Core>

#include <optional>
#include <string>

namespace errt::cli
{
    /**
     * @brief The ground-truth world named by @p source: "cave" (the built-in paper cave, seed 1), an OctoMap file
     * (.bt/.ot) or a mesh (.stl/.obj/.dae/.ply, voxelised with a flood fill from @p start).
     *
     * @p resolution > 0 sets the grid: the cave is generated at it, an OctoMap world is pooled to it (a coarse
     * voxel is occupied when any of its fine voxels is), a mesh is voxelised at it; 0 keeps the world's own
     * (1 m for the cave and meshes). @p flag names the option in the message for an unknown kind of source.
     * @throws CliError naming the file and the problem.
     */
    World loadWorld(const std::string &source, double resolution, const std::optional<Eigen::Vector3d> &start,
                    const std::string &flag = "--world");
}  // namespace errt::cli
