#include <errt/world/VoxelCounts.h>

#include "OcTreeKeys.h"

#include <errt/Exception.h>

#include <octomap/OcTree.h>

errt::VoxelCounts errt::countVoxels(const octomap::OcTree &tree, const Bounds &bounds)
{
    if (!bounds.isValid())
        throw Exception("countVoxels: the bounds are invalid (need finite min < max on every axis)");
    const detail::KeyRange range = detail::keyRangeOf(bounds, tree.getResolution());
    VoxelCounts counts;
    if (range.empty())
        return counts;
    detail::forEachLeaf(tree, [&](const octomap::OcTreeNode &leaf, const std::array<int, 3> &base, int size) {
        const std::uint64_t v = detail::intersect(base, size, range).volume();
        if (tree.isNodeOccupied(leaf))
            counts.occupied += v;
        else
            counts.free += v;
    });
    counts.unknown = range.volume() - counts.free - counts.occupied;
    return counts;
}
