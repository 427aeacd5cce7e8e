#pragma once

// Brute-force reference of the visibility rule and of the information gain, written independently of the
// library's enumeration and ray traversal: every unknown voxel of the map is tested, the field of view is the
// paper's formula written out, and the line of sight is a segment-versus-closed-box test against every occupied
// or unknown voxel.

#include "TestMaps.h"

#include <errt/map/PlanningMap.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <set>
#include <vector>

namespace errt::test
{
    /** Voxel states for buildTree(). */
    enum Cell
    {
        kFree = 0,
        kOcc = 1,
        kUnk = 2
    };

    /**
     * An octree over the voxels [0, n) with the state @p cell(x, y, z) returns for each (kUnk: left out). Every
     * voxel is written once, so no state has to be overwritten or deleted.
     */
    inline std::shared_ptr<octomap::OcTree> buildTree(double res, const Eigen::Vector3i &n,
                                                      const std::function<int(int, int, int)> &cell)
    {
        auto tree = makeTree(res);
        for (int z = 0; z < n.z(); ++z)
            for (int y = 0; y < n.y(); ++y)
                for (int x = 0; x < n.x(); ++x)
                {
                    const int c = cell(x, y, z);
                    if (c != kUnk)
                        setVoxel(*tree, x, y, z, c == kOcc);
                }
        return tree;
    }

    /** The paper's lidar rule (Section III-C-1), written out. */
    struct ReferenceLidar
    {
        double rs, thetas, ls;
        bool operator()(const Eigen::Vector3d &s, const Eigen::Vector3d &p) const
        {
            const double rho = std::hypot(s.x() - p.x(), s.y() - p.y());
            return rs >= rho && std::abs(s.z() - p.z()) <= rho * std::tan(thetas / 2) + ls / 2;
        }
    };

    using ViewRule = std::function<bool(const Eigen::Vector3d &, const Eigen::Vector3d &)>;

    /** Does the segment [a, b] touch the closed box [lo, hi]? (slab method) */
    inline bool segmentTouchesBox(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &lo,
                                  const Eigen::Vector3d &hi)
    {
        double t0 = 0.0, t1 = 1.0;
        for (int i = 0; i < 3; ++i)
        {
            const double d = b[i] - a[i];
            if (d == 0.0)
            {
                if (a[i] < lo[i] || a[i] > hi[i])
                    return false;
                continue;
            }
            double ta = (lo[i] - a[i]) / d, tb = (hi[i] - a[i]) / d;
            if (ta > tb)
                std::swap(ta, tb);
            t0 = std::max(t0, ta);
            t1 = std::min(t1, tb);
            if (t0 > t1)
                return false;
        }
        return true;
    }

    /** Line of sight from s to the centre of u: no occupied/unknown voxel except u and s's own voxel touches it. */
    inline bool referenceLineOfSight(const PlanningMap &map, const Eigen::Vector3d &s, const Eigen::Vector3i &u)
    {
        const Eigen::Vector3d c = map.centerOf(u);
        const double res = map.resolution();
        const Eigen::Vector3d o = map.origin();
        const Eigen::Vector3i own = ((s - o) / res).array().floor().cast<int>();
        // Only voxels whose box meets the segment's bounding box can touch it.
        const Eigen::Vector3d lo = s.cwiseMin(c), hi = s.cwiseMax(c);
        Eigen::Vector3i a, b;
        for (int i = 0; i < 3; ++i)
        {
            a[i] = std::max(0, static_cast<int>(std::floor((lo[i] - o[i]) / res)) - 1);
            b[i] = std::min(map.dims()[i] - 1, static_cast<int>(std::floor((hi[i] - o[i]) / res)) + 1);
        }
        for (int z = a.z(); z <= b.z(); ++z)
            for (int y = a.y(); y <= b.y(); ++y)
                for (int x = a.x(); x <= b.x(); ++x)
                {
                    const Eigen::Vector3i v(x, y, z);
                    if (v == u || v == own || map.state(v) == VoxelState::Free)
                        continue;
                    const Eigen::Vector3d bl = o + v.cast<double>() * res;
                    if (segmentTouchesBox(s, c, bl, bl + Eigen::Vector3d::Constant(res)))
                        return false;
                }
        return true;
    }

    /** Every unknown voxel of the map seen from s, as sorted linear indices. */
    inline std::vector<std::uint32_t> referenceVisible(const PlanningMap &map, const ViewRule &inView,
                                                       const Eigen::Vector3d &s)
    {
        std::vector<std::uint32_t> out;
        for (std::size_t i = 0; i < map.voxelCount(); ++i)
        {
            const Eigen::Vector3i v = map.voxelAt(i);
            if (map.state(v) != VoxelState::Unknown)
                continue;
            if (!inView(s, map.centerOf(v)))
                continue;
            if (referenceLineOfSight(map, s, v))
                out.push_back(static_cast<std::uint32_t>(i));
        }
        return out;
    }

    /** Reference gain of a path: distinct voxels (sorted) and new voxels per point. */
    inline std::size_t referenceGain(const PlanningMap &map, const ViewRule &inView,
                                     const std::vector<Eigen::Vector3d> &path, std::vector<std::uint32_t> &voxels,
                                     std::vector<std::size_t> &perPoint)
    {
        std::set<std::uint32_t> seen;
        perPoint.clear();
        for (const auto &p : path)
        {
            std::size_t added = 0;
            for (const std::uint32_t i : referenceVisible(map, inView, p))
                added += seen.insert(i).second ? 1 : 0;
            perPoint.push_back(added);
        }
        voxels.assign(seen.begin(), seen.end());
        return seen.size();
    }
}  // namespace errt::test
