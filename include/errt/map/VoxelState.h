#pragma once

#include <cstdint>

namespace errt
{
    /** @brief State of one voxel of the planning grid (the paper's G). */
    enum class VoxelState : std::uint8_t
    {
        Free = 0,      ///< known free space
        Occupied = 1,  ///< known occupied space
        Unknown = 2    ///< never observed (absent from the octree)
    };

    /** @brief Lower-case name of a voxel state ("free", "occupied", "unknown"). */
    inline const char *toString(VoxelState state)
    {
        switch (state)
        {
            case VoxelState::Free:
                return "free";
            case VoxelState::Occupied:
                return "occupied";
            default:
                return "unknown";
        }
    }
}  // namespace errt
