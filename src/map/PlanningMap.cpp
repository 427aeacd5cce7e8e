#include <errt/map/PlanningMap.h>

#include "common/MessageText.h"

#include <errt/Exception.h>

#include <octomap/OcTree.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

using errt::detail::numberText;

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
        for (int i = 1; i < n; ++i)  // insertion sort of at most 8 values
            for (int j = i; j > 0 && breaks[j - 1] > breaks[j]; --j)
                std::swap(breaks[j - 1], breaks[j]);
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
    /** Depth-first walk of an octree that calls leaf(a, b, occupied) for every leaf overlapping [fineLo, fineHi),
     * with its clipped fine world-index range [a, b). */
    template <typename Leaf>
    struct OctreeWalker
    {
        const octomap::OcTree &tree;
        const Eigen::Vector3i &fineLo, &fineHi;
        int centerKey;
        Leaf &leaf;
        void operator()(const octomap::OcTreeNode *node, int span, const Eigen::Vector3i &keyMin) const
        {
            Eigen::Vector3i a, b;  // fine world-index range covered by the node, clipped, exclusive end
            for (int i = 0; i < 3; ++i)
            {
                const int start = keyMin[i] - centerKey;
                a[i] = std::max(start, fineLo[i]);
                b[i] = std::min(start + span, fineHi[i]);
                if (a[i] >= b[i])
                    return;
            }
            if (!tree.nodeHasChildren(node))
            {
                leaf(a, b, tree.isNodeOccupied(node));
                return;
            }
            const int half = span / 2;
            for (unsigned c = 0; c < 8; ++c)
                if (tree.nodeChildExists(node, c))
                    (*this)(tree.getNodeChild(node, c), half,
                            keyMin + Eigen::Vector3i((c & 1) ? half : 0, (c & 2) ? half : 0, (c & 4) ? half : 0));
        }
    };
}  // namespace

int errt::PlanningMap::poolFactor(double resolution, double treeResolution)
{
    const double factor = resolution / treeResolution;
    if (!(factor >= 0.5 && factor < 1e6))  // also NaN; keeps lround in range
        return 0;
    const long n = std::lround(factor);
    return std::abs(factor - static_cast<double>(n)) > 1e-6 * factor ? 0 : static_cast<int>(n);
}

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
    if (!std::isfinite(options.robotRadius) || options.robotRadius < 0.0)
        throw Exception("PlanningMap: robot radius must be finite and >= 0, got " + numberText(options.robotRadius));
    const double treeRes = tree_->getResolution();
    if (!std::isfinite(options.resolution) || options.resolution < 0.0)
        throw Exception("PlanningMap: grid resolution must be finite and >= 0 (0 = the octree's), got " +
                        numberText(options.resolution));
    resolution_ = options.resolution == 0.0 ? treeRes : options.resolution;
    poolFactor_ = poolFactor(resolution_, treeRes);
    if (poolFactor_ == 0)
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

    // Grid extent in double first: bounds far larger than the map must not overflow the int indices.
    Eigen::Vector3d lo, hi;
    for (int i = 0; i < 3; ++i)
    {
        lo[i] = std::floor(bounds_.min[i] * inverseResolution_ + kEps);
        hi[i] = std::ceil(bounds_.max[i] * inverseResolution_ - kEps);
    }
    const Eigen::Vector3d extent = (hi - lo).cwiseMax(1.0);
    const double cells = extent.prod();
    const double indexLimit = static_cast<double>(std::numeric_limits<int>::max());
    if (!(cells <= static_cast<double>(kMaxVoxels)) || !(lo.cwiseAbs().maxCoeff() < indexLimit) ||
        !(hi.cwiseAbs().maxCoeff() < indexLimit))
    {
        std::ostringstream s;
        s << "PlanningMap: bounds min (" << bounds_.min.transpose() << ") max (" << bounds_.max.transpose()
          << ") at resolution " << resolution_ << " would make a grid of " << cells << " voxels (at most " << kMaxVoxels
          << "); use a coarser resolution or smaller bounds";
        throw Exception(s.str());
    }
    for (int i = 0; i < 3; ++i)
    {
        originIndex_[i] = static_cast<int>(lo[i]);
        dims_[i] = static_cast<int>(extent[i]);
    }
    origin_ = originIndex_.cast<double>() * resolution_;

    // Offsets of the cells whose box is closer than the robot radius to some point of the centre cell.
    const int w = static_cast<int>(std::ceil(robotRadius_ * inverseResolution_));
    neighbourReach_ = w;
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
    if (count(VoxelState::Unknown) == states_.size())
    {
        std::ostringstream s;
        s << "PlanningMap: bounds min (" << bounds_.min.transpose() << ") max (" << bounds_.max.transpose()
          << ") hold no known voxel of the map";
        throw Exception(s.str());
    }
    buildClearanceFlags();
}

void errt::PlanningMap::buildSnapshot()
{
    const std::size_t n = static_cast<std::size_t>(dims_.x()) * dims_.y() * dims_.z();
    states_.assign(n, static_cast<std::uint8_t>(VoxelState::Unknown));
    const int f = poolFactor_;
    const bool pooled = f > 1;
    // Pooling: per coarse voxel, whether a fine voxel is occupied and how many fine voxels are free.
    std::vector<std::uint32_t> freeCount(pooled ? n : 0, 0);
    std::vector<std::uint8_t> occupied(pooled ? n : 0, 0);
    const std::uint32_t children = static_cast<std::uint32_t>(f) * f * f;

    // Fine-voxel index range (world indices, voxel w covers [w, w + 1) * treeRes) covered by the grid.
    const Eigen::Vector3i fineLo = originIndex_ * f;
    const Eigen::Vector3i fineHi = (originIndex_ + dims_) * f;       // exclusive
    const int centerKey = static_cast<int>(tree_->coordToKey(0.0));  // key of the voxel [0, res)

    auto applyLeaf = [&](const Eigen::Vector3i &a, const Eigen::Vector3i &b, bool occ) {
        if (!pooled)
        {
            // Grid voxels are the octree's voxels: write the leaf's block row by row.
            const std::uint8_t value = static_cast<std::uint8_t>(occ ? VoxelState::Occupied : VoxelState::Free);
            const Eigen::Vector3i ga = a - originIndex_, gb = b - originIndex_;
            for (int z = ga.z(); z < gb.z(); ++z)
                for (int y = ga.y(); y < gb.y(); ++y)
                {
                    const std::size_t row = linearIndex(Eigen::Vector3i(ga.x(), y, z));
                    std::fill_n(states_.begin() + static_cast<std::ptrdiff_t>(row), gb.x() - ga.x(), value);
                }
            return;
        }
        // Coarse voxels touched, with the number of the leaf's fine voxels in each.
        Eigen::Vector3i ca, cb;
        for (int i = 0; i < 3; ++i)
        {
            ca[i] = floorDiv(a[i], f) - originIndex_[i];
            cb[i] = floorDiv(b[i] - 1, f) - originIndex_[i];
        }
        auto overlap = [&](int axis, int c) {
            const int lo = (c + originIndex_[axis]) * f;
            return std::min(b[axis], lo + f) - std::max(a[axis], lo);
        };
        for (int z = ca.z(); z <= cb.z(); ++z)
        {
            const int oz = overlap(2, z);
            for (int y = ca.y(); y <= cb.y(); ++y)
            {
                const int oyz = oz * overlap(1, y);
                std::size_t idx = linearIndex(Eigen::Vector3i(ca.x(), y, z));
                for (int x = ca.x(); x <= cb.x(); ++x, ++idx)
                {
                    if (occ)
                        occupied[idx] = 1;
                    else
                        freeCount[idx] += static_cast<std::uint32_t>(oyz * overlap(0, x));
                }
            }
        }
    };
    // Depth-first walk of the octree, skipping subtrees outside the grid; each leaf fills its block.
    const OctreeWalker<decltype(applyLeaf)> walk{*tree_, fineLo, fineHi, centerKey, applyLeaf};
    walk(tree_->getRoot(), 1 << tree_->getTreeDepth(), Eigen::Vector3i::Zero());
    if (pooled)
        for (std::size_t i = 0; i < n; ++i)
        {
            if (occupied[i])
                states_[i] = static_cast<std::uint8_t>(VoxelState::Occupied);
            else if (freeCount[i] >= children)
                states_[i] = static_cast<std::uint8_t>(VoxelState::Free);
        }
}

void errt::PlanningMap::dilateBlocked(std::vector<std::uint8_t> &mask) const
{
    // Separable 3 x 3 x 3 dilation; cells outside the grid count as set exactly when unknown space blocks.
    const std::uint8_t outside = unknownIsObstacle_ ? 1 : 0;
    const int nx = dims_.x(), ny = dims_.y(), nz = dims_.z();
    const std::size_t rowLen = static_cast<std::size_t>(nx), sliceLen = rowLen * ny;
    std::vector<std::uint8_t> tmp(mask.size());
    // Along x, within each row.
    for (std::size_t row = 0; row < mask.size(); row += rowLen)
    {
        const std::uint8_t *m = mask.data() + row;
        std::uint8_t *t = tmp.data() + row;
        if (nx == 1)
        {
            t[0] = m[0] | outside;
            continue;
        }
        t[0] = m[0] | m[1] | outside;
        for (int x = 1; x + 1 < nx; ++x)
            t[x] = m[x - 1] | m[x] | m[x + 1];
        t[nx - 1] = m[nx - 2] | m[nx - 1] | outside;
    }
    // Along y (rows of a slice) and z (whole slices): OR each contiguous run of `stride` cells with its
    // neighbouring runs.
    auto orRuns = [outside](const std::uint8_t *src, std::uint8_t *dst, std::size_t stride, int len) {
        for (int c = 0; c < len; ++c)
        {
            const std::uint8_t *m = src + static_cast<std::size_t>(c) * stride;
            std::uint8_t *d = dst + static_cast<std::size_t>(c) * stride;
            const std::uint8_t *lo = c > 0 ? m - stride : nullptr;
            const std::uint8_t *hi = c + 1 < len ? m + stride : nullptr;
            if (lo && hi)
                for (std::size_t x = 0; x < stride; ++x)
                    d[x] = lo[x] | m[x] | hi[x];
            else if (lo || hi)
            {
                const std::uint8_t *o = lo ? lo : hi;
                for (std::size_t x = 0; x < stride; ++x)
                    d[x] = o[x] | m[x] | outside;
            }
            else
                for (std::size_t x = 0; x < stride; ++x)
                    d[x] = m[x] | outside;
        }
    };
    for (int z = 0; z < nz; ++z)
        orRuns(tmp.data() + z * sliceLen, mask.data() + z * sliceLen, rowLen, ny);
    orRuns(mask.data(), tmp.data(), sliceLen, nz);
    mask.swap(tmp);
}

void errt::PlanningMap::buildClearanceFlags()
{
    const std::size_t n = states_.size();
    flags_.assign(n, 0);
    std::vector<std::uint8_t> near(n);
    const std::uint8_t unknownBlocked = unknownIsObstacle_ ? 1 : 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const std::uint8_t st = states_[i];
        near[i] = static_cast<std::uint8_t>((st == static_cast<std::uint8_t>(VoxelState::Occupied)) |
                                            ((st == static_cast<std::uint8_t>(VoxelState::Unknown)) & unknownBlocked));
        flags_[i] = near[i];  // kBlocked == 1
    }
    if (robotRadius_ == 0.0)
    {
        for (std::size_t i = 0; i < n; ++i)
            if (!(flags_[i] & kBlocked))
                flags_[i] |= kSafe;
        return;
    }
    // The gap (box-to-box distance, in voxels) from a cell to the nearest blocked cell is the Euclidean
    // distance between centres after dilating the blocked set by one voxel in every direction: per axis, an
    // offset of |d| voxels between boxes leaves a gap of max(|d| - 1, 0). A cell is safe when its gap is at
    // least the robot radius. Gaps are 0, 1, sqrt(2), ... voxels, so for a radius up to one voxel the safe
    // cells are exactly those outside the dilated set.
    dilateBlocked(near);
    if (robotRadius_ <= resolution_)
    {
        for (std::size_t i = 0; i < n; ++i)
            flags_[i] |= static_cast<std::uint8_t>((near[i] ^ 1) << 1);  // kSafe == 2
        return;
    }
    // Larger radii: squared Euclidean distance transform of the dilated set (Felzenszwalb and Huttenlocher),
    // on a grid padded by one cell that stands for the outside.
    const int X = dims_.x() + 2, Y = dims_.y() + 2, Z = dims_.z() + 2;
    auto pidx = [&](int x, int y, int z) {
        return static_cast<std::size_t>(x) + static_cast<std::size_t>(X) * (y + static_cast<std::size_t>(Y) * z);
    };
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> dist(static_cast<std::size_t>(X) * Y * Z, unknownIsObstacle_ ? 0.0 : inf);
    for (int z = 0; z < dims_.z(); ++z)
        for (int y = 0; y < dims_.y(); ++y)
            for (int x = 0; x < dims_.x(); ++x)
                dist[pidx(x + 1, y + 1, z + 1)] = near[linearIndex(Eigen::Vector3i(x, y, z))] ? 0.0 : inf;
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
    // Only the voxels that the sphere's bounding box overlaps can be closer than the radius.
    const double r = robotRadius_, r2 = r * r;
    int lo[3], hi[3];
    for (int i = 0; i < 3; ++i)
    {
        const double below = p[i] - (origin_[i] + cell[i] * resolution_);  // distance to the cell's lower face
        const double above = resolution_ - below;
        lo[i] = below < r ? -static_cast<int>(std::ceil((r - below) * inverseResolution_)) : 0;
        hi[i] = above < r ? static_cast<int>(std::ceil((r - above) * inverseResolution_)) : 0;
    }
    for (int z = lo[2]; z <= hi[2]; ++z)
        for (int y = lo[1]; y <= hi[1]; ++y)
            for (int x = lo[0]; x <= hi[0]; ++x)
            {
                const Eigen::Vector3i v = cell + Eigen::Vector3i(x, y, z);
                if (!blockedOrOutside(v))
                    continue;
                const Eigen::Vector3d b = boxMin(v);
                if (pointBoxDistanceSquared(p, b, b + Eigen::Vector3d::Constant(resolution_)) < r2)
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
    else if (!isNearGrid(c, neighbourReach_ + 1))
        return true;  // no voxel of the grid is within the radius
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

template <typename Visit>
bool errt::PlanningMap::traverse(const Eigen::Vector3d &u0, const Eigen::Vector3d &u1, const Eigen::Vector3i &v0,
                                 const Eigen::Vector3i &v1, Visit &&visit) const
{
    // Amanatides-Woo traversal in grid units, on scalars (the hot loop keeps everything in registers).
    // visit(x, y, z, inside, linearIndex): `inside` says whether the voxel is in the grid (the index is
    // meaningful only then).
    int x = v0.x(), y = v0.y(), z = v0.z();
    const int lx = v1.x(), ly = v1.y(), lz = v1.z();
    const int nx = dims_.x(), ny = dims_.y(), nz = dims_.z();
    const long long sy = nx, sz = static_cast<long long>(nx) * ny;
    auto inside = [&](int vx, int vy, int vz) {
        return vx >= 0 && vy >= 0 && vz >= 0 && vx < nx && vy < ny && vz < nz;
    };
    auto linear = [&](int vx, int vy, int vz) { return static_cast<std::size_t>(vx + sy * vy + sz * vz); };
    auto call = [&](int vx, int vy, int vz) {
        const bool in = inside(vx, vy, vz);
        return visit(vx, vy, vz, in, in ? linear(vx, vy, vz) : std::size_t{0});
    };
    // A grid is a box: when both ends are inside, every voxel of the segment is (side voxels of ties too), and
    // the linear index can be carried along.
    const bool allInside = inside(x, y, z) && inside(lx, ly, lz);
    if (call(x, y, z))
        return true;
    if (x == lx && y == ly && z == lz)
        return false;
    const double inf = std::numeric_limits<double>::infinity();
    const Eigen::Vector3d d = u1 - u0;
    auto setup = [&](double di, double ui, int ci, int &stepI, double &tMaxI, double &tDeltaI) {
        if (di > 0)
        {
            stepI = 1;
            tDeltaI = 1.0 / di;
            tMaxI = (ci + 1 - ui) / di;
        }
        else if (di < 0)
        {
            stepI = -1;
            tDeltaI = -1.0 / di;
            tMaxI = (ci - ui) / di;
        }
        else
        {
            stepI = 0;
            tDeltaI = tMaxI = inf;
        }
    };
    int stx, sty, stz;
    double tx, ty, tz, dx, dy, dz;
    setup(d.x(), u0.x(), x, stx, tx, dx);
    setup(d.y(), u0.y(), y, sty, ty, dy);
    setup(d.z(), u0.z(), z, stz, tz, dz);
    const long long ix = stx, iy = sty * sy, iz = stz * sz;
    long long idx = allInside ? static_cast<long long>(linear(x, y, z)) : 0;
    // Steps needed without ties: the traversal ends after at most this many voxels.
    // (The callers keep the ends within 2^28 voxels of the grid, whose sides sum to at most 2^28 + 2: at most 7 *
    // 2^28.)
    int remaining = std::abs(lx - x) + std::abs(ly - y) + std::abs(lz - z);
    // Crossings closer than kTieTolerance (a fraction of the segment) count as one edge or corner crossing: the
    // crossing times are sums of rounded steps, so an exact tie could come out a few ulp apart (0.5 / 7 + 3 / 7 =
    // 0.49999999999999994) and its side voxels be missed in one direction of the segment but not the other.
    constexpr double kTieTolerance = 1e-9;
    while (remaining > 0)
    {
        const double t = std::min({tx, ty, tz});
        if (t > 1.0)
            break;
        // Never past the segment's end: an axis crossing just after it would step out of the end voxel (and, with
        // both ends inside, out of the grid).
        const double tie = std::min(t + kTieTolerance, 1.0);
        const bool bx = tx <= tie, by = ty <= tie, bz = tz <= tie;
        const int tied = bx + by + bz;
        if (tied == 1)
        {
            if (bx)
            {
                x += stx;
                idx += ix;
                tx += dx;
            }
            else if (by)
            {
                y += sty;
                idx += iy;
                ty += dy;
            }
            else
            {
                z += stz;
                idx += iz;
                tz += dz;
            }
            --remaining;
        }
        else
        {
            // The segment passes exactly through an edge or corner: visit the voxels sharing it, then step
            // every tied axis.
            const int px = bx ? x + stx : x, py = by ? y + sty : y, pz = bz ? z + stz : z;
            if ((bx && call(px, y, z)) || (by && call(x, py, z)) || (bz && call(x, y, pz)))
                return true;
            if (tied == 3 && (call(x, py, pz) || call(px, y, pz) || call(px, py, z)))
                return true;
            if (bx)
                tx += dx;
            if (by)
                ty += dy;
            if (bz)
                tz += dz;
            x = px;
            y = py;
            z = pz;
            // With both ends inside, only a tie at the end on the grid's lower face steps out (at t = 1): its side
            // voxels are visited, and nothing is left.
            if (allInside && !inside(x, y, z))
                return false;
            idx = allInside ? static_cast<long long>(linear(x, y, z)) : 0;
            remaining -= tied;
        }
        if (allInside ? visit(x, y, z, true, static_cast<std::size_t>(idx)) : call(x, y, z))
            return true;
    }
    return false;
}

bool errt::PlanningMap::clipToGrid(Eigen::Vector3d &u0, Eigen::Vector3d &u1, double margin, bool &startMoved,
                                   bool &endMoved) const
{
    startMoved = endMoved = false;
    const Eigen::Vector3d d = u1 - u0;
    double t0 = 0.0, t1 = 1.0;
    for (int i = 0; i < 3; ++i)
    {
        const double lo = -margin, hi = dims_[i] + margin;
        if (d[i] == 0.0)
        {
            if (u0[i] < lo || u0[i] > hi)
                return false;
            continue;
        }
        double ta = (lo - u0[i]) / d[i], tb = (hi - u0[i]) / d[i];
        if (ta > tb)
            std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1)
            return false;
    }
    // Ends inside the box stay bit for bit as given.
    const Eigen::Vector3d start = u0;
    startMoved = t0 > 0.0;
    endMoved = t1 < 1.0;
    if (startMoved)
        u0 = start + t0 * d;
    if (endMoved)
        u1 = start + t1 * d;
    return true;
}

bool errt::PlanningMap::isSegmentFree(const Eigen::Vector3d &a, const Eigen::Vector3d &b) const
{
    if (!a.allFinite() || !b.allFinite())
        return false;
    const Eigen::Vector3d u0 = (a - origin_) * inverseResolution_, u1 = (b - origin_) * inverseResolution_;
    const Eigen::Vector3i v0 = voxelOfGridUnits(u0), v1 = voxelOfGridUnits(u1);
    if (unknownIsObstacle_)
    {
        // Everything outside the grid is unknown, so blocked: an end outside is a collision.
        return isInside(v0) && isInside(v1) && !sweepHits(a, b, u0, u1, v0, v1);
    }
    // Only voxels within the robot's reach of the grid can meet a blocked box: the rest of the segment is free.
    const int reach = neighbourReach_ + 1;
    if (isNearGrid(v0, reach) && isNearGrid(v1, reach))
        return !sweepHits(a, b, u0, u1, v0, v1);
    if (!u0.allFinite() || !u1.allFinite() || !(u1 - u0).allFinite())
        return false;
    Eigen::Vector3d c0 = u0, c1 = u1;
    bool startMoved = false, endMoved = false;
    if (!clipToGrid(c0, c1, reach, startMoved, endMoved))
        return true;
    return !sweepHits(startMoved ? Eigen::Vector3d(origin_ + c0 * resolution_) : a,
                      endMoved ? Eigen::Vector3d(origin_ + c1 * resolution_) : b, c0, c1, voxelOfGridUnits(c0),
                      voxelOfGridUnits(c1));
}

bool errt::PlanningMap::sweepHits(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &u0,
                                  const Eigen::Vector3d &u1, const Eigen::Vector3i &v0, const Eigen::Vector3i &v1) const
{
    // Every point of the segment lies in a voxel visited by the traversal (ties visit the side voxels too).
    // A blocked box closer than the radius to the segment is closer than the radius to some visited voxel,
    // which is then not safe and has that box among its neighbours.
    return traverse(u0, u1, v0, v1, [&](int cx, int cy, int cz, bool inside, std::size_t idx) {
        if (inside)
        {
            const std::uint8_t fl = flags_[idx];
            if (fl & kSafe)
                return false;
            if (fl & kBlocked)
                return true;
        }
        else if (unknownIsObstacle_)
            return true;
        return segmentHitsNeighbours(a, b, Eigen::Vector3i(cx, cy, cz));
    });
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
    // The shells that meet the grid, measured from c (which may lie outside it): from its distance to the grid box
    // to the farthest grid voxel.
    int minK = 0, maxK = 0;
    for (int i = 0; i < 3; ++i)
    {
        minK = std::max({minK, -c[i], c[i] - (dims_[i] - 1)});
        maxK = std::max({maxK, c[i], dims_[i] - 1 - c[i]});
    }
    for (int k = minK; k <= maxK; ++k)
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
        hit.blocked = true;  // at no voxel: (-1, -1, -1), Unknown
        return hit;
    }
    Eigen::Vector3d u0 = (from - origin_) * inverseResolution_, u1 = (to - origin_) * inverseResolution_;
    const Eigen::Vector3i first = voxelOfGridUnits(u0);
    Eigen::Vector3i last = voxelOfGridUnits(u1);
    Eigen::Vector3i v0 = first, v1 = last;  // the voxels the traversal starts and ends in
    if (!(isInside(first) && isInside(last)))
    {
        const ClippedRay c = clipRay(u0, u1, first, last, unknownBlocks);
        if (c.outcome != ClippedRay::Traverse)
        {
            hit.blocked = c.outcome == ClippedRay::Blocked;
            return hit;
        }
        u0 = c.u0;
        u1 = c.u1;
        v0 = voxelOfGridUnits(u0);  // a moved end's voxel (an unmoved one's is unchanged)
        v1 = voxelOfGridUnits(u1);
        last = c.last;
    }
    const std::uint8_t unknown = static_cast<std::uint8_t>(VoxelState::Unknown);
    const std::uint8_t occupied = static_cast<std::uint8_t>(VoxelState::Occupied);
    traverse(u0, u1, v0, v1, [&](int cx, int cy, int cz, bool inside, std::size_t idx) {
        ++hit.cellsVisited;
        const std::uint8_t st = inside ? states_[idx] : unknown;
        if (st == occupied || (st == unknown && unknownBlocks))
        {
            const Eigen::Vector3i v(cx, cy, cz);
            if (v == first || (v == last && !endVoxelBlocks))
                return false;
            hit.blocked = true;
            hit.voxel = v;
            hit.state = static_cast<VoxelState>(st);
            return true;
        }
        return false;
    });
    return hit;
}

errt::PlanningMap::ClippedRay errt::PlanningMap::clipRay(const Eigen::Vector3d &u0, const Eigen::Vector3d &u1,
                                                         const Eigen::Vector3i &first, const Eigen::Vector3i &last,
                                                         bool unknownBlocks) const
{
    ClippedRay c;
    c.u0 = u0;
    c.u1 = u1;
    c.last = last;
    if (!u0.allFinite() || !u1.allFinite() || !(u1 - u0).allFinite())
    {
        c.outcome = ClippedRay::Blocked;
        return c;
    }
    // Voxels outside the grid are unknown. A ray starting in the grid or the two rings of voxels around it, and
    // leaving the rings, is stopped in the third ring at the latest: the part beyond it never matters.
    constexpr int kRing = 2;
    bool startMoved = false, endMoved = false;
    if (!unknownBlocks)
    {
        // Nothing outside the grid blocks: only the part of the segment in the grid matters. The margin of one voxel
        // keeps a tie on the grid's face inside the traversed part, and puts a moved end outside the grid.
        if (!clipToGrid(c.u0, c.u1, 1.0, startMoved, endMoved))
            c.outcome = ClippedRay::Free;
    }
    else if (isNearGrid(first, kRing))
    {
        if (!isNearGrid(last, kRing) && !clipToGrid(c.u0, c.u1, kRing + 1.0, startMoved, endMoved))
            c.outcome = ClippedRay::Free;
    }
    else if (!isNearGrid(first, kGridIndexLimit / 2) || !isNearGrid(last, kGridIndexLimit / 2))
    {
        // Starting outside the rings, the ray is stopped by the first voxel after its own, unless that is its end
        // voxel; beyond 2^28 voxels from the grid it counts as stopped, as for a non-finite end.
        c.outcome = ClippedRay::Blocked;
    }
    if (endMoved)
        c.last =
            Eigen::Vector3i::Constant(kGridIndexLimit + 1);  // the moved end's voxel is not the segment's end voxel
    return c;
}

bool errt::PlanningMap::clipCenters(const Eigen::Vector3d &lo, const Eigen::Vector3d &hi, Eigen::Vector3i &a,
                                    Eigen::Vector3i &b) const
{
    if (!lo.allFinite() || !hi.allFinite())
        return false;
    for (int i = 0; i < 3; ++i)
    {
        // Voxel v has its centre at origin + (v + 0.5) res: include it when lo <= centre <= hi.
        a[i] = std::max(0, gridCeil((lo[i] - origin_[i]) * inverseResolution_ - 0.5));
        b[i] = std::min(dims_[i] - 1, gridFloor((hi[i] - origin_[i]) * inverseResolution_ - 0.5));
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
