#include <errt/mission/DiscoverableSpace.h>

#include "common/MessageText.h"
#include "../sensor/WindowAny.h"

#include <errt/Exception.h>
#include <errt/map/GridIndex.h>
#include <errt/map/PlanningMap.h>
#include <errt/sensor/SensorModel.h>
#include <errt/world/World.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>

using errt::detail::numberText;

using errt::detail::pointText;

namespace
{
    /**
     * Offsets d = q(target) - q(position) in lattice units of @p h that may be in view (checked with a margin of
     * 1e-9 m, so rounding never drops one), split by where a ray from such a position enters the target voxel:
     * `inside` holds the positions within the target voxel (its half-open box), `face[f]` those whose ray enters
     * through face f (-x, +x, -y, +y, -z, +z; a ray through an edge or corner is in every face list it touches).
     * Each list is ordered nearest first (fixed tie order).
     */
    struct ViewOffsets
    {
        std::vector<Eigen::Vector3i> inside;
        std::array<std::vector<Eigen::Vector3i>, 6> face;
        Eigen::Vector3i lo{Eigen::Vector3i::Zero()}, hi{Eigen::Vector3i::Zero()};  // bounding box of all offsets
    };

    ViewOffsets viewOffsets(const errt::SensorModel &sensor, double h, int subdivision)
    {
        ViewOffsets out;
        const errt::Bounds e = sensor.viewExtent();
        for (int a = 0; a < 3; ++a)
        {
            out.lo[a] = static_cast<int>(std::floor(e.min[a] / h)) - 1;
            out.hi[a] = static_cast<int>(std::ceil(e.max[a] / h)) + 1;
        }
        constexpr double margin = 1e-9;
        auto mayBeInView = [&](const Eigen::Vector3d &offset) {
            for (int c = 0; c < 27; ++c)
            {
                const Eigen::Vector3d jitter(margin * (c % 3 - 1), margin * ((c / 3) % 3 - 1), margin * (c / 9 - 1));
                if (sensor.inView(Eigen::Vector3d::Zero(), offset + jitter))
                    return true;
            }
            return false;
        };
        for (int z = out.lo.z(); z <= out.hi.z(); ++z)
            for (int y = out.lo.y(); y <= out.hi.y(); ++y)
                for (int x = out.lo.x(); x <= out.hi.x(); ++x)
                {
                    const Eigen::Vector3i d(x, y, z);
                    if (!mayBeInView(d.cast<double>() * h))
                        continue;
                    // The position's coordinate relative to the target voxel's lower corner, in lattice units: the
                    // target's centre is at subdivision / 2 (k = 2) or 0 (k = 1, lattice at centres).
                    bool inside = true;
                    for (int a = 0; a < 3; ++a)
                        inside = inside && (subdivision == 2 ? (d[a] == 0 || d[a] == 1) : d[a] == 0);
                    if (inside)
                    {
                        out.inside.push_back(d);
                        continue;
                    }
                    const Eigen::Vector3i w = -d;  // from the target towards the position
                    const int m = w.cwiseAbs().maxCoeff();
                    for (int a = 0; a < 3; ++a)
                        if (std::abs(w[a]) == m)
                            out.face[static_cast<std::size_t>(2 * a + (w[a] > 0 ? 1 : 0))].push_back(d);
                }
        auto nearestFirst = [](std::vector<Eigen::Vector3i> &v) {
            std::stable_sort(v.begin(), v.end(), [](const Eigen::Vector3i &a, const Eigen::Vector3i &b) {
                return a.squaredNorm() < b.squaredNorm();
            });
        };
        nearestFirst(out.inside);
        for (auto &f : out.face)
            nearestFirst(f);
        return out;
    }
}  // namespace

errt::DiscoverableSpace::DiscoverableSpace(const World &world, const SensorModel &sensor, const Eigen::Vector3d &start,
                                           double robotRadius)
    : index_(world), start_(start), robotRadius_(robotRadius)
{
    if (!std::isfinite(robotRadius) || !(robotRadius > 0.0))
        throw Exception("DiscoverableSpace: robotRadius " + numberText(robotRadius) + " must be finite and > 0");
    if (!start.allFinite())
        throw Exception("DiscoverableSpace: the start must be a finite point");
    if (!world.bounds().contains(start))
        throw Exception("DiscoverableSpace: the start " + pointText(start) + " lies outside the world bounds " +
                        pointText(world.bounds().min) + " - " + pointText(world.bounds().max));

    PlanningMap::Options options;
    options.robotRadius = robotRadius;
    options.unknownIsObstacle = true;  // outside the world is solid
    const PlanningMap truth(world.tree(), world.bounds(), options);
    if (!truth.isSphereFree(start))
        throw Exception("DiscoverableSpace: the robot sphere of radius " + numberText(robotRadius) + " at the start " +
                        pointText(start) + " is not free in the ground truth");

    const Eigen::Vector3i &dims = index_.dims();
    const std::size_t n = index_.size();
    // World voxel v is truth voxel v + offset (the map's grid may start earlier when the bounds are not aligned).
    const Eigen::Vector3i offset = truth.indexOf(index_.centerOf(Eigen::Vector3i::Zero()));
    auto isFree = [&](const Eigen::Vector3i &v) { return truth.state(v + offset) == VoxelState::Free; };

    // The lattice of positions: voxel centres, or the half-voxel lattice when the robot is wider than a voxel's
    // half-width (passages of two voxels then have their centre line on the lattice).
    subdivision_ = world.resolution() >= 2.0 * robotRadius ? 1 : 2;
    const int k = subdivision_;
    const int centreShift = k == 2 ? 1 : 0;  // lattice coordinate of voxel v's centre: k v + centreShift
    latticeDims_ = k * dims + Eigen::Vector3i::Constant(centreShift);
    const std::size_t latticeSize = static_cast<std::size_t>(latticeDims_.x()) *
                                    static_cast<std::size_t>(latticeDims_.y()) *
                                    static_cast<std::size_t>(latticeDims_.z());
    auto latticeInside = [&](const Eigen::Vector3i &q) {
        return q.x() >= 0 && q.y() >= 0 && q.z() >= 0 && q.x() < latticeDims_.x() && q.y() < latticeDims_.y() &&
               q.z() < latticeDims_.z();
    };
    auto latticeAt = [&](std::size_t i) {
        const std::size_t lx = static_cast<std::size_t>(latticeDims_.x()),
                          ly = static_cast<std::size_t>(latticeDims_.y());
        return Eigen::Vector3i(static_cast<int>(i % lx), static_cast<int>((i / lx) % ly),
                               static_cast<int>(i / (lx * ly)));
    };

    // Reachable positions: breadth-first, 6-connected, by free swept segments between neighbouring points.
    static const std::array<Eigen::Vector3i, 6> kFaces{
        {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}}};
    reachable_.assign(latticeSize, 0);
    std::vector<std::size_t> queue;
    auto push = [&](const Eigen::Vector3i &q) {
        const std::size_t i = latticeIndex(q);
        if (!reachable_[i])
        {
            reachable_[i] = 1;
            queue.push_back(i);
        }
    };
    const double h = positionSpacing();
    const Eigen::Vector3d u = (start - index_.origin()) / h - Eigen::Vector3d::Constant(k == 1 ? 0.5 : 0.0);
    const Eigen::Vector3i cell(errt::gridFloor(u.x()), errt::gridFloor(u.y()), errt::gridFloor(u.z()));
    for (int c = 0; c < 8; ++c)
    {
        const Eigen::Vector3i q = cell + Eigen::Vector3i(c & 1, (c >> 1) & 1, (c >> 2) & 1);
        if (latticeInside(q) && truth.isSphereFree(latticePoint(q)) && truth.isSegmentFree(start, latticePoint(q)))
            push(q);
    }
    for (std::size_t head = 0; head < queue.size(); ++head)
    {
        const Eigen::Vector3i q = latticeAt(queue[head]);
        const Eigen::Vector3d pq = latticePoint(q);
        for (const Eigen::Vector3i &f : kFaces)
        {
            const Eigen::Vector3i r = q + f;
            if (!latticeInside(r) || reachable_[latticeIndex(r)])
                continue;
            const Eigen::Vector3d pr = latticePoint(r);
            if (truth.isSphereFree(pr) && truth.isSegmentFree(pq, pr))
                push(r);
        }
    }
    reachableCount_ = queue.size();

    // Voxels with a reachable position within the view extent (a superset of those any position may see).
    const ViewOffsets offsets = viewOffsets(sensor, h, k);
    std::vector<std::uint8_t> near = reachable_, scratch(latticeSize, 0);
    for (int a = 0; a < 3; ++a)
    {
        // position = target - d with d in [lo, hi]: a target is near when some position in [q - hi, q - lo] is.
        detail::windowAny(near, scratch, latticeDims_, a, -offsets.hi[a], -offsets.lo[a]);
        near.swap(scratch);
    }

    // Discoverable voxels: each voxel is decided once, trying the nearest reachable positions first. A ray from a
    // position outside the target voxel enters it through a face, edge or corner; the voxels it crosses there
    // must be free, so only the offset lists of faces with a free neighbour are tried (a reachable position's own
    // voxel and every voxel touching it are free, so this never rejects a visible pair).
    static const std::array<Eigen::Vector3i, 6> kFaceNeighbours{
        {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}}};
    discoverable_.assign(n, 0);
    auto seenFrom = [&](const Eigen::Vector3d &sensorPosition, const Eigen::Vector3d &target) {
        return sensor.inView(sensorPosition, target) && !truth.castRay(sensorPosition, target, true, false).blocked;
    };
    for (std::size_t i = 0; i < n; ++i)
    {
        const Eigen::Vector3i v = index_.voxelAt(i);
        const Eigen::Vector3i qc = k * v + Eigen::Vector3i::Constant(centreShift);
        const Eigen::Vector3d c = index_.centerOf(v);
        bool seen = seenFrom(start, c);
        if (!seen && !near[latticeIndex(qc)])
            continue;
        auto tryList = [&](const std::vector<Eigen::Vector3i> &list) {
            for (std::size_t j = 0; j < list.size() && !seen; ++j)
            {
                const Eigen::Vector3i q = qc - list[j];
                if (latticeInside(q) && reachable_[latticeIndex(q)])
                    seen = seenFrom(latticePoint(q), c);
            }
        };
        const bool free = isFree(v);
        if (free && !seen)
            tryList(offsets.inside);
        for (std::size_t f = 0; f < 6 && !seen; ++f)
        {
            const Eigen::Vector3i w = v + kFaceNeighbours[f];
            if (index_.isInside(w) && isFree(w))
                tryList(offsets.face[f]);
        }
        if (seen)
        {
            discoverable_[i] = 1;
            ++size_;
            if (free)
                ++freeCount_;
        }
    }
}

Eigen::Vector3d errt::DiscoverableSpace::latticePoint(const Eigen::Vector3i &q) const
{
    const double h = positionSpacing();
    const double shift = subdivision_ == 1 ? 0.5 : 0.0;
    return index_.origin() + (q.cast<double>().array() + shift).matrix() * h;
}

bool errt::DiscoverableSpace::isReachable(std::size_t linearIndex) const
{
    if (linearIndex >= index_.size())
        return false;
    const Eigen::Vector3i q =
        subdivision_ * index_.voxelAt(linearIndex) + Eigen::Vector3i::Constant(subdivision_ == 2 ? 1 : 0);
    return reachable_[latticeIndex(q)] != 0;
}

std::vector<Eigen::Vector3d> errt::DiscoverableSpace::reachablePositions() const
{
    std::vector<Eigen::Vector3d> out;
    out.reserve(reachableCount_);
    const std::size_t lx = static_cast<std::size_t>(latticeDims_.x()), ly = static_cast<std::size_t>(latticeDims_.y());
    for (std::size_t i = 0; i < reachable_.size(); ++i)
        if (reachable_[i])
            out.push_back(latticePoint(Eigen::Vector3i(static_cast<int>(i % lx), static_cast<int>((i / lx) % ly),
                                                       static_cast<int>(i / (lx * ly)))));
    return out;
}
