#include <errt/mission/WorldIndex.h>

#include <errt/world/World.h>

#include <cmath>

errt::WorldIndex::WorldIndex(const World &world) : resolution_(world.resolution()), dims_(world.dims())
{
    // The first voxel whose centre lies in the closed bounds, on each axis (as World and VoxelGrid count them).
    constexpr double eps = 1e-9;
    for (int a = 0; a < 3; ++a)
        origin_[a] = std::ceil(world.bounds().min[a] / resolution_ - 0.5 - eps) * resolution_;
}
