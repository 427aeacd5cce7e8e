#pragma once

// Helpers for tests: hand-built octrees with known voxels.

#include <octomap/OcTree.h>

#include <Eigen/Core>

#include <memory>
#include <random>

namespace errt::test
{
    /** An octree of resolution @p res. */
    inline std::shared_ptr<octomap::OcTree> makeTree(double res)
    {
        return std::make_shared<octomap::OcTree>(res);
    }

    /** Set the voxel whose centre is (i + 0.5) * res on each axis. */
    inline void setVoxel(octomap::OcTree &tree, int x, int y, int z, bool occupied)
    {
        const double r = tree.getResolution();
        const octomap::OcTreeKey key = tree.coordToKey((x + 0.5) * r, (y + 0.5) * r, (z + 0.5) * r);
        tree.setNodeValue(key, occupied ? tree.getClampingThresMaxLog() : tree.getClampingThresMinLog());
    }

    /** Fill the voxel box [lo, hi) (voxel indices) with one state. */
    inline void fillBox(octomap::OcTree &tree, const Eigen::Vector3i &lo, const Eigen::Vector3i &hi, bool occupied)
    {
        for (int z = lo.z(); z < hi.z(); ++z)
            for (int y = lo.y(); y < hi.y(); ++y)
                for (int x = lo.x(); x < hi.x(); ++x)
                    setVoxel(tree, x, y, z, occupied);
    }

    /** Random map over [0, n)^3 voxels: each voxel free, occupied or unknown with the given probabilities. */
    inline std::shared_ptr<octomap::OcTree> randomTree(double res, const Eigen::Vector3i &n, double pOccupied,
                                                       double pUnknown, std::uint32_t seed)
    {
        auto tree = makeTree(res);
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (int z = 0; z < n.z(); ++z)
            for (int y = 0; y < n.y(); ++y)
                for (int x = 0; x < n.x(); ++x)
                {
                    const double r = u(rng);
                    if (r < pUnknown)
                        continue;
                    setVoxel(*tree, x, y, z, r < pUnknown + pOccupied);
                }
        return tree;
    }
}  // namespace errt::test
