#include <errt/map/PlanningMap.h>

#include <errt/Exception.h>

#include <octomap/OcTree.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace
{
    constexpr double kEps = 1e-9;

    /** Integer floor division (b > 0). */
    int floorDiv(long long a, long long b)
    {
        long long q = a / b;
        if ((a % b != 0) && (a < 0))
            --q;
        return static_cast<int>(q);
    }

    /** Squared distance from point p to the closed box [lo, hi]. */
    double pointBoxDistanceSquared(const Eigen::Vector3d &p, const Eigen::Vector3d &lo, const Eigen::Vector3d &hi)
    {
        double d2 = 0.0;
        for (int i = 0; i < 3; ++i)
        {
            const double e = std::max({lo[i] - p[i], 0.0, p[i] - hi[i]});
            d2 += e * e;
        }
        return d2;
    }

    /**
     * Squared distance between segment a + t (b - a), t in [0, 1], and the closed box [lo, hi].
     * The squared distance is a convex piecewise quadratic in t whose pieces change where the point crosses a
     * slab plane; it is minimised exactly on each piece.
     */
    double segmentBoxDistanceSquared(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &lo,
                                     const Eigen::Vector3d &hi)
    {
        const Eigen::Vector3d d = b - a;
        std::array<double, 8> breaks;
        int n = 0;
        breaks[n++] = 0.0;
        for (int i = 0; i < 3; ++i)
        {
            if (d[i] == 0.0)
                continue;
            for (const double plane : {lo[i], hi[i]})
            {
                const double t = (plane - a[i]) / d[i];
                if (t > 0.0 && t < 1.0)
                    breaks[n++] = t;
            }
        }
        breaks[n++] = 1.0;
        std::sort(breaks.begin(), breaks.begin() + n);
        double best = std::numeric_limits<double>::infinity();
        for (int k = 0; k + 1 < n; ++k)
        {
            const double t0 = breaks[k], t1 = breaks[k + 1];
            const double tm = 0.5 * (t0 + t1);
            // On this piece each axis is either below lo, inside, or above hi: f(t) = A t^2 + B t + C.
            double A = 0.0, B = 0.0;
            for (int i = 0; i < 3; ++i)
            {
                const double x = a[i] + tm * d[i];
                double c;
                if (x < lo[i])
                    c = lo[i];
                else if (x > hi[i])
                    c = hi[i];
                else
                    continue;
                A += d[i] * d[i];
                B += 2.0 * d[i] * (a[i] - c);
            }
            double t = t0;
            if (A > 0.0)
                t = std::clamp(-B / (2.0 * A), t0, t1);
            else if (B < 0.0)
                t = t1;
            best = std::min(best, pointBoxDistanceSquared(a + t * d, lo, hi));
            if (best == 0.0)
                break;
        }
        return best;
    }

    /** One pass of Felzenszwalb and Huttenlocher's 1D squared distance transform, in place, with stride. */
    void distanceTransform1d(std::vector<double> &f, std::size_t offset, std::size_t stride, int n,
                             std::vector<double> &line, std::vector<double> &out, std::vector<int> &v,
                             std::vector<double> &z)
    {
        for (int q = 0; q < n; ++q)
            line[q] = f[offset + q * stride];
        int k = 0;
        v[0] = 0;
        z[0] = -std::numeric_limits<double>::infinity();
        z[1] = std::numeric_limits<double>::infinity();
        for (int q = 1; q < n; ++q)
        {
            if (!std::isfinite(line[q]))
                continue;
            if (!std::isfinite(line[v[k]]))
            {
                v[k] = q;
                continue;
            }
            double s;
            while (true)
            {
                s = ((line[q] + q * q) - (line[v[k]] + v[k] * v[k])) / (2.0 * (q - v[k]));
                if (s <= z[k] && k > 0)
                    --k;
                else
                    break;
            }
            if (s <= z[k])
            {
                v[k] = q;
                continue;
            }
            ++k;
            v[k] = q;
            z[k] = s;
            z[k + 1] = std::numeric_limits<double>::infinity();
        }
        if (!std::isfinite(line[v[0]]) && k == 0)
        {
            for (int q = 0; q < n; ++q)
                out[q] = std::numeric_limits<double>::infinity();
        }
        else
        {
            k = 0;
            for (int q = 0; q < n; ++q)
            {
                while (z[k + 1] < q)
                    ++k;
                const double dq = q - v[k];
                out[q] = dq * dq + line[v[k]];
            }
        }
        for (int q = 0; q < n; ++q)
            f[offset + q * stride] = out[q];
    }
}  // namespace

errt::PlanningMap::PlanningMap(std::shared_ptr<const octomap::OcTree> tree, const Bounds &bounds,
                               const Options &options)
  : tree_(std::move(tree)), bounds_(bounds)
{
    if (!tree_)
        throw Exception("PlanningMap: the octree is null");
    if (tree_->size() == 0 || tree_->getRoot() == nullptr)
        throw Exception("PlanningMap: the octree is empty (it holds no voxel)");
    if (!bounds_.isValid())
    {
        std::ostringstream s;
        s << "PlanningMap: bounds must be finite with max > min on every axis, got min (" << bounds_.min.transpose()
          << ") max (" << bounds_.max.transpose() << ")";
        throw Exception(s.str());
    }
    Eigen::Vector3d treeMin, treeMax;
    tree_->getMetricMin(treeMin.x(), treeMin.y(), treeMin.z());
    tree_->getMetricMax(treeMax.x(), treeMax.y(), treeMax.z());
    if ((bounds_.min.array() >= treeMax.array()).any() || (bounds_.max.array() <= treeMin.array()).any())
    {
        std::ostringstream s;
        s << "PlanningMap: bounds min (" << bounds_.min.transpose() << ") max (" << bounds_.max.transpose()
          << ") do not overlap the map, which spans (" << treeMin.transpose() << ") to (" << treeMax.transpose()
          << ")";
        throw Exception(s.str());
    }
    if (!std::isfinite(options.robotRadius) || options.robotRadius < 0.0)
        throw Exception("PlanningMap: robot radius must be finite and >= 0, got " +
                        std::to_string(options.robotRadius));
    const double treeRes = tree_->getResolution();
    if (!std::isfinite(options.resolution) || options.resolution < 0.0)
        throw Exception("PlanningMap: grid resolution must be finite and >= 0 (0 = the octree's), got " +
                        std::to_string(options.resolution));
    resolution_ = options.resolution == 0.0 ? treeRes : options.resolution;
    const double factor = resolution_ / treeRes;
    poolFactor_ = static_cast<int>(std::lround(factor));
    if (poolFactor_ < 1 || std::abs(factor - poolFactor_) > 1e-6 * factor)
    {
        std::ostringstream s;
        s << "PlanningMap: grid resolution " << resolution_ << " must be a positive integer multiple of the octree's "
          << treeRes;
        throw Exception(s.str());
    }
    resolution_ = poolFactor_ * treeRes;
    inverseResolution_ = 1.0 / resolution_;
    robotRadius_ = options.robotRadius;
    unknownIsObstacle_ = options.unknownIsObstacle;

    for (int i = 0; i < 3; ++i)
    {
        const int lo = static_cast<int>(std::floor(bounds_.min[i] * inverseResolution_ + kEps));
        const int hi = static_cast<int>(std::ceil(bounds_.max[i] * inverseResolution_ - kEps));
        originIndex_[i] = lo;
        dims_[i] = std::max(1, hi - lo);
    }
    origin_ = originIndex_.cast<double>() * resolution_;
    const double cells = static_cast<double>(dims_.x()) * dims_.y() * dims_.z();
    if (cells > 2e9)
        throw Exception("PlanningMap: the grid would have " + std::to_string(cells) +
                        " voxels; use a coarser resolution or smaller bounds");

    // Offsets of the cells whose box is closer than the robot radius to some point of the centre cell.
    const int w = static_cast<int>(std::ceil(robotRadius_ * inverseResolution_));
    for (int z = -w; z <= w; ++z)
        for (int y = -w; y <= w; ++y)
            for (int x = -w; x <= w; ++x)
            {
                const Eigen::Vector3i o(x, y, z);
                const Eigen::Vector3d gap = (o.cwiseAbs().array() - 1).max(0).cast<double>() * resolution_;
                if (gap.squaredNorm() < robotRadius_ * robotRadius_ || (x == 0 && y == 0 && z == 0))
                    neighbourOffsets_.push_back(o);
            }

    buildSnapshot();
    buildClearanceFlags();
}

void errt::PlanningMap::buildSnapshot()
{
    const std::size_t n = static_cast<std::size_t>(dims_.x()) * dims_.y() * dims_.z();
    states_.assign(n, static_cast<std::uint8_t>(VoxelState::Unknown));
    std::vector<std::uint32_t> freeCount(n, 0);
    std::vector<std::uint8_t> occupied(n, 0);
    const std::uint32_t children = static_cast<std::uint32_t>(poolFactor_) * poolFactor_ * poolFactor_;

    // Fine-voxel index range (world indices, voxel w covers [w, w + 1) * treeRes) covered by the grid.
    const int f = poolFactor_;
    const Eigen::Vector3i fineLo = originIndex_ * f;
    const Eigen::Vector3i fineHi = (originIndex_ + dims_) * f;  // exclusive
    const int centerKey = static_cast<int>(tree_->coordToKey(0.0));  // key of the voxel [0, res)
    const unsigned maxDepth = tree_->getTreeDepth();

    octomap::OcTreeKey minKey, maxKey;
    for (int i = 0; i < 3; ++i)
    {
        const long long lo = static_cast<long long>(fineLo[i]) + centerKey;
        const long long hi = static_cast<long long>(fineHi[i]) - 1 + centerKey;
        minKey[i] = static_cast<octomap::key_type>(std::clamp<long long>(lo, 0, 65535));
        maxKey[i] = static_cast<octomap::key_type>(std::clamp<long long>(hi, 0, 65535));
    }

    for (auto it = tree_->begin_leafs_bbx(minKey, maxKey), end = tree_->end_leafs_bbx(); it != end; ++it)
    {
        const unsigned depth = it.getDepth();
        const int span = 1 << (maxDepth - depth);  // fine voxels per axis covered by this leaf
        const octomap::OcTreeKey key = it.getIndexKey();  // smallest key covered by the leaf
        Eigen::Vector3i a, b;                              // fine world-index range, clipped, exclusive end
        bool empty = false;
        for (int i = 0; i < 3; ++i)
        {
            const int start = static_cast<int>(key[i]) - centerKey;
            a[i] = std::max(start, fineLo[i]);
            b[i] = std::min(start + span, fineHi[i]);
            empty |= a[i] >= b[i];
        }
        if (empty)
            continue;
        const bool occ = tree_->isNodeOccupied(*it);
        // Coarse cells touched, with the number of fine voxels of the leaf in each, per axis.
        Eigen::Vector3i ca, cb;
        for (int i = 0; i < 3; ++i)
        {
            ca[i] = floorDiv(a[i], f) - originIndex_[i];
            cb[i] = floorDiv(b[i] - 1, f) - originIndex_[i];
        }
        for (int z = ca.z(); z <= cb.z(); ++z)
        {
            const int z0 = std::max(a.z(), (z + originIndex_.z()) * f), z1 = std::min(b.z(), (z + 1 + originIndex_.z()) * f);
            for (int y = ca.y(); y <= cb.y(); ++y)
            {
                const int y0 = std::max(a.y(), (y + originIndex_.y()) * f),
                          y1 = std::min(b.y(), (y + 1 + originIndex_.y()) * f);
                std::size_t idx = linearIndex(Eigen::Vector3i(ca.x(), y, z));
                for (int x = ca.x(); x <= cb.x(); ++x, ++idx)
                {
                    if (occ)
                    {
                        occupied[idx] = 1;
                        continue;
                    }
                    const int x0 = std::max(a.x(), (x + originIndex_.x()) * f),
                              x1 = std::min(b.x(), (x + 1 + originIndex_.x()) * f);
                    freeCount[idx] += static_cast<std::uint32_t>((x1 - x0) * (y1 - y0) * (z1 - z0));
                }
            }
        }
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        if (occupied[i])
            states_[i] = static_cast<std::uint8_t>(VoxelState::Occupied);
        else if (freeCount[i] >= children)
            states_[i] = static_cast<std::uint8_t>(VoxelState::Free);
    }
}

void errt::PlanningMap::buildClearanceFlags()
{
    const std::size_t n = states_.size();
    flags_.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i)
        if (isBlockedState(static_cast<VoxelState>(states_[i])))
            flags_[i] = kBlocked;

    // Box-to-box distance (in voxels) from each cell to the nearest blocked cell equals the Euclidean distance
    // between centres after dilating the blocked set by one voxel in every direction (26-neighbourhood):
    // per axis, an offset of |d| voxels between boxes leaves a gap of max(|d| - 1, 0). Cells outside the grid
    // are blocked exactly when unknown space is. A cell is safe when that distance is at least the radius.
    if (robotRadius_ == 0.0)
    {
        for (std::size_t i = 0; i < n; ++i)
            if (!(flags_[i] & kBlocked))
                flags_[i] |= kSafe;
        return;
    }
    const int X = dims_.x() + 2, Y = dims_.y() + 2, Z = dims_.z() + 2;  // padded by one cell
    const std::size_t pn = static_cast<std::size_t>(X) * Y * Z;
    auto pidx = [&](int x, int y, int z) { return static_cast<std::size_t>(x) + static_cast<std::size_t>(X) * (y + static_cast<std::size_t>(Y) * z); };
    std::vector<std::uint8_t> seed(pn, unknownIsObstacle_ ? 1 : 0);
    for (int z = 0; z < dims_.z(); ++z)
        for (int y = 0; y < dims_.y(); ++y)
            for (int x = 0; x < dims_.x(); ++x)
                seed[pidx(x + 1, y + 1, z + 1)] = flags_[linearIndex(Eigen::Vector3i(x, y, z))] & kBlocked;
    // Separable 3x3x3 dilation.
    std::vector<std::uint8_t> tmp(pn, 0);
    auto dilate = [&](std::vector<std::uint8_t> &src, std::vector<std::uint8_t> &dst, std::size_t stride, int len,
                      int axis) {
        for (int z = 0; z < Z; ++z)
            for (int y = 0; y < Y; ++y)
                for (int x = 0; x < X; ++x)
                {
                    const int c = axis == 0 ? x : (axis == 1 ? y : z);
                    const std::size_t i = pidx(x, y, z);
                    std::uint8_t v = src[i];
                    if (c > 0)
                        v |= src[i - stride];
                    if (c + 1 < len)
                        v |= src[i + stride];
                    dst[i] = v;
                }
    };
    dilate(seed, tmp, 1, X, 0);
    dilate(tmp, seed, static_cast<std::size_t>(X), Y, 1);
    dilate(seed, tmp, static_cast<std::size_t>(X) * Y, Z, 2);

    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> dist(pn);
    for (std::size_t i = 0; i < pn; ++i)
        dist[i] = tmp[i] ? 0.0 : inf;
    const int longest = std::max({X, Y, Z});
    std::vector<double> line(longest), out(longest), zs(longest + 1);
    std::vector<int> v(longest);
    for (int z = 0; z < Z; ++z)
        for (int y = 0; y < Y; ++y)
            distanceTransform1d(dist, pidx(0, y, z), 1, X, line, out, v, zs);
    for (int z = 0; z < Z; ++z)
        for (int x = 0; x < X; ++x)
            distanceTransform1d(dist, pidx(x, 0, z), static_cast<std::size_t>(X), Y, line, out, v, zs);
    for (int y = 0; y < Y; ++y)
        for (int x = 0; x < X; ++x)
            distanceTransform1d(dist, pidx(x, y, 0), static_cast<std::size_t>(X) * Y, Z, line, out, v, zs);

    const double r2 = (robotRadius_ * inverseResolution_) * (robotRadius_ * inverseResolution_);
    for (int z = 0; z < dims_.z(); ++z)
        for (int y = 0; y < dims_.y(); ++y)
            for (int x = 0; x < dims_.x(); ++x)
            {
                const std::size_t i = linearIndex(Eigen::Vector3i(x, y, z));
                if (!(flags_[i] & kBlocked) && dist[pidx(x + 1, y + 1, z + 1)] >= r2)
                    flags_[i] |= kSafe;
            }
}

Eigen::Vector3i errt::PlanningMap::voxelAt(std::size_t i) const
{
    const std::size_t nx = dims_.x(), ny = dims_.y();
    return Eigen::Vector3i(static_cast<int>(i % nx), static_cast<int>((i / nx) % ny), static_cast<int>(i / (nx * ny)));
}

std::size_t errt::PlanningMap::count(VoxelState s) const
{
    return static_cast<std::size_t>(std::count(states_.begin(), states_.end(), static_cast<std::uint8_t>(s)));
}

bool errt::PlanningMap::sphereHitsNeighbours(const Eigen::Vector3d &p, const Eigen::Vector3i &cell) const
{
    const double r2 = robotRadius_ * robotRadius_;
    for (const auto &o : neighbourOffsets_)
    {
        const Eigen::Vector3i v = cell + o;
        if (!blockedOrOutside(v))
            continue;
        const Eigen::Vector3d lo = boxMin(v);
        if (pointBoxDistanceSquared(p, lo, lo + Eigen::Vector3d::Constant(resolution_)) < r2)
            return true;
    }
    return false;
}

bool errt::PlanningMap::isSphereFree(const Eigen::Vector3d &p) const
{
    if (!p.allFinite())
        return false;
    const Eigen::Vector3i c = indexOf(p);
    if (isInside(c))
    {
        const std::uint8_t fl = flags_[linearIndex(c)];
        if (fl & kSafe)
            return true;
        if (fl & kBlocked)
            return false;
    }
    else if (unknownIsObstacle_)
        return false;
    return !sphereHitsNeighbours(p, c);
}

bool errt::PlanningMap::segmentHitsNeighbours(const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                                              const Eigen::Vector3i &cell) const
{
    const double r2 = robotRadius_ * robotRadius_;
    for (const auto &o : neighbourOffsets_)
    {
        const Eigen::Vector3i v = cell + o;
        if (!blockedOrOutside(v))
            continue;
        const Eigen::Vector3d lo = boxMin(v);
        const double d2 = segmentBoxDistanceSquared(a, b, lo, lo + Eigen::Vector3d::Constant(resolution_));
        if (robotRadius_ == 0.0 ? d2 == 0.0 : d2 < r2)
            return true;
    }
    return false;
}

bool errt::PlanningMap::isSegmentFree(const Eigen::Vector3d &a, const Eigen::Vector3d &b) const
{
    if (!a.allFinite() || !b.allFinite())
        return false;
    // Every point of the segment lies in a voxel visited by the traversal (ties visit the side voxels too).
    // A blocked box closer than the radius to the segment is closer than the radius to some visited voxel,
    // which is then not safe and has that box among its neighbours.
    const Eigen::Vector3d u0 = (a - origin_) * inverseResolution_;
    const Eigen::Vector3d u1 = (b - origin_) * inverseResolution_;
    bool hit = false;
    auto visit = [&](const Eigen::Vector3i &c) {
        if (isInside(c))
        {
            const std::uint8_t fl = flags_[linearIndex(c)];
            if (fl & kSafe)
                return false;
            if (fl & kBlocked)
                return hit = true;
        }
        else if (unknownIsObstacle_)
            return hit = true;
        return hit = segmentHitsNeighbours(a, b, c);
    };
    Eigen::Vector3i cell = u0.array().floor().cast<int>();
    const Eigen::Vector3i last = u1.array().floor().cast<int>();
    if (visit(cell))
        return false;
    const Eigen::Vector3d d = u1 - u0;
    Eigen::Vector3i step;
    Eigen::Vector3d tMax, tDelta;
    for (int i = 0; i < 3; ++i)
    {
        if (d[i] > 0)
        {
            step[i] = 1;
            tDelta[i] = 1.0 / d[i];
            tMax[i] = (cell[i] + 1 - u0[i]) / d[i];
        }
        else if (d[i] < 0)
        {
            step[i] = -1;
            tDelta[i] = -1.0 / d[i];
            tMax[i] = (cell[i] - u0[i]) / d[i];
        }
        else
        {
            step[i] = 0;
            tDelta[i] = tMax[i] = std::numeric_limits<double>::infinity();
        }
    }
    while (cell != last)
    {
        const double t = tMax.minCoeff();
        if (t > 1.0)
            break;
        // Step every axis whose boundary is crossed at t; with ties, visit the side voxels as well.
        Eigen::Vector3i next = cell;
        int tied = 0;
        for (int i = 0; i < 3; ++i)
            if (tMax[i] == t)
            {
                next[i] += step[i];
                tMax[i] += tDelta[i];
                ++tied;
            }
        if (tied > 1)
        {
            for (int i = 0; i < 3; ++i)
                if (next[i] != cell[i])
                {
                    Eigen::Vector3i side = cell;
                    side[i] = next[i];
                    if (visit(side))
                        return false;
                    Eigen::Vector3i other = next;
                    other[i] = cell[i];
                    if (tied == 3 && visit(other))
                        return false;
                }
        }
        cell = next;
        if (visit(cell))
            return false;
    }
    return !hit;
}

double errt::PlanningMap::distanceToBlocked(const Eigen::Vector3d &p) const
{
    if (!p.allFinite())
        return 0.0;
    const Eigen::Vector3i c = indexOf(p);
    if (blockedOrOutside(c))
        return 0.0;
    // Search shells of growing Chebyshev radius k; a voxel in shell k is at least (k - 1) voxels away from p.
    // Outside cells count only while unknown space blocks; they are represented by the nearest grid face.
    double best2 = std::numeric_limits<double>::infinity();
    if (unknownIsObstacle_)
    {
        for (int i = 0; i < 3; ++i)
        {
            const double lo = p[i] - origin_[i];
            const double hi = origin_[i] + dims_[i] * resolution_ - p[i];
            best2 = std::min(best2, std::max(0.0, std::min(lo, hi)) * std::max(0.0, std::min(lo, hi)));
        }
    }
    const int maxK = dims_.maxCoeff() + 1;
    for (int k = 0; k <= maxK; ++k)
    {
        const double minGap = std::max(0, k - 1) * resolution_;
        if (minGap * minGap >= best2)
            break;
        const Eigen::Vector3i lo = c.array() - k, hi = c.array() + k;
        for (int z = std::max(lo.z(), 0); z <= std::min(hi.z(), dims_.z() - 1); ++z)
            for (int y = std::max(lo.y(), 0); y <= std::min(hi.y(), dims_.y() - 1); ++y)
            {
                const bool faceZY = (z == lo.z() || z == hi.z() || y == lo.y() || y == hi.y());
                for (int x = std::max(lo.x(), 0); x <= std::min(hi.x(), dims_.x() - 1);
                     x += (faceZY || x == hi.x()) ? 1 : std::max(1, hi.x() - x))
                {
                    const Eigen::Vector3i v(x, y, z);
                    if (!(flags_[linearIndex(v)] & kBlocked))
                        continue;
                    const Eigen::Vector3d b = boxMin(v);
                    best2 = std::min(best2, pointBoxDistanceSquared(p, b, b + Eigen::Vector3d::Constant(resolution_)));
                }
            }
    }
    return std::sqrt(best2);
}

errt::RayHit errt::PlanningMap::castRay(const Eigen::Vector3d &from, const Eigen::Vector3d &to, bool unknownBlocks,
                                        bool endVoxelBlocks) const
{
    RayHit hit;
    if (!from.allFinite() || !to.allFinite())
    {
        hit.blocked = true;
        return hit;
    }
    const Eigen::Vector3d u0 = (from - origin_) * inverseResolution_;
    const Eigen::Vector3d u1 = (to - origin_) * inverseResolution_;
    Eigen::Vector3i cell = u0.array().floor().cast<int>();
    const Eigen::Vector3i first = cell;
    const Eigen::Vector3i last = u1.array().floor().cast<int>();
    auto blocks = [&](const Eigen::Vector3i &v) {
        ++hit.cellsVisited;
        if (v == first || (v == last && !endVoxelBlocks))
            return false;
        const VoxelState s =
            isInside(v) ? static_cast<VoxelState>(states_[linearIndex(v)]) : VoxelState::Unknown;
        if (s == VoxelState::Occupied || (s == VoxelState::Unknown && unknownBlocks))
        {
            hit.blocked = true;
            hit.voxel = v;
            hit.state = s;
            return true;
        }
        return false;
    };
    ++hit.cellsVisited;
    if (cell == last)
        return hit;
    const Eigen::Vector3d d = u1 - u0;
    Eigen::Vector3i step;
    Eigen::Vector3d tMax, tDelta;
    for (int i = 0; i < 3; ++i)
    {
        if (d[i] > 0)
        {
            step[i] = 1;
            tDelta[i] = 1.0 / d[i];
            tMax[i] = (cell[i] + 1 - u0[i]) / d[i];
        }
        else if (d[i] < 0)
        {
            step[i] = -1;
            tDelta[i] = -1.0 / d[i];
            tMax[i] = (cell[i] - u0[i]) / d[i];
        }
        else
        {
            step[i] = 0;
            tDelta[i] = tMax[i] = std::numeric_limits<double>::infinity();
        }
    }
    while (cell != last)
    {
        const double t = tMax.minCoeff();
        if (t > 1.0)
            break;
        Eigen::Vector3i next = cell;
        int tied = 0;
        for (int i = 0; i < 3; ++i)
            if (tMax[i] == t)
            {
                next[i] += step[i];
                tMax[i] += tDelta[i];
                ++tied;
            }
        if (tied > 1)
        {
            for (int i = 0; i < 3; ++i)
                if (next[i] != cell[i])
                {
                    Eigen::Vector3i side = cell;
                    side[i] = next[i];
                    if (blocks(side))
                        return hit;
                    Eigen::Vector3i other = next;
                    other[i] = cell[i];
                    if (tied == 3 && blocks(other))
                        return hit;
                }
        }
        cell = next;
        if (blocks(cell))
            return hit;
    }
    return hit;
}

bool errt::PlanningMap::clipCenters(const Eigen::Vector3d &lo, const Eigen::Vector3d &hi, Eigen::Vector3i &a,
                                    Eigen::Vector3i &b) const
{
    if (!lo.allFinite() || !hi.allFinite())
        return false;
    for (int i = 0; i < 3; ++i)
    {
        // Voxel v has its centre at origin + (v + 0.5) res: include it when lo <= centre <= hi.
        a[i] = std::max(0, static_cast<int>(std::ceil((lo[i] - origin_[i]) * inverseResolution_ - 0.5)));
        b[i] = std::min(dims_[i] - 1, static_cast<int>(std::floor((hi[i] - origin_[i]) * inverseResolution_ - 0.5)));
        if (a[i] > b[i])
            return false;
    }
    return true;
}

std::vector<Eigen::Vector3i> errt::PlanningMap::unknownInBox(const Eigen::Vector3d &lo, const Eigen::Vector3d &hi) const
{
    std::vector<Eigen::Vector3i> out;
    forEachUnknownInBox(lo, hi, [&](const Eigen::Vector3i &v) { out.push_back(v); });
    return out;
}
