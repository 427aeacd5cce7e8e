#pragma once

#include <errt/map/VoxelState.h>

#include <Eigen/Core>

#include <cstddef>

namespace errt
{
    /** @brief Result of PlanningMap::castRay(). */
    struct RayHit
    {
        bool blocked{false};                                   ///< a blocking voxel lies on the segment
        Eigen::Vector3i voxel{Eigen::Vector3i::Constant(-1)};  ///< first blocking voxel (valid when blocked)
        VoxelState state{VoxelState::Unknown};                 ///< state of that voxel
        /// voxels traversed, side voxels of exact ties included; with unknown voxels not blocking, only those of the
        /// segment's part in the grid grown by one voxel
        std::size_t cellsVisited{0};
    };
}  // namespace errt
