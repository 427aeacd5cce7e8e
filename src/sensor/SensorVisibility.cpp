#include <errt/sensor/SensorVisibility.h>

#include "WindowAny.h"

#include <errt/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
    // Margin, in voxels, that keeps the index ranges derived from view bounds supersets despite rounding.
    constexpr double kIndexSlack = 1e-9;

    /** floor() for values well inside the int range (no libm call on baseline x86-64). */
    inline int floorToInt(double x)
    {
        const int i = static_cast<int>(x);
        return x < i ? i - 1 : i;
    }

    /** ceil() for values well inside the int range. */
    inline int ceilToInt(double x)
    {
        const int i = static_cast<int>(x);
        return x > i ? i + 1 : i;
    }
}  // namespace

void errt::detail::windowAny(const std::vector<std::uint8_t> &in, std::vector<std::uint8_t> &out,
                             const Eigen::Vector3i &dims, int axis, int lo, int hi)
{
    const int n = dims[axis];
    const std::size_t stride =
        axis == 0 ? 1
                  : (axis == 1 ? static_cast<std::size_t>(dims.x()) : static_cast<std::size_t>(dims.x()) * dims.y());
    const int a1 = axis == 0 ? 1 : 0, a2 = axis == 2 ? 1 : 2;
    std::vector<int> prefix(static_cast<std::size_t>(n) + 1);
    Eigen::Vector3i v(0, 0, 0);
    for (v[a2] = 0; v[a2] < dims[a2]; ++v[a2])
        for (v[a1] = 0; v[a1] < dims[a1]; ++v[a1])
        {
            v[axis] = 0;
            const std::size_t base = static_cast<std::size_t>(v.x()) +
                                     static_cast<std::size_t>(dims.x()) *
                                         (static_cast<std::size_t>(v.y()) + static_cast<std::size_t>(dims.y()) * v.z());
            prefix[0] = 0;
            for (int i = 0; i < n; ++i)
                prefix[i + 1] = prefix[i] + (in[base + i * stride] != 0);
            for (int i = 0; i < n; ++i)
            {
                const int a = std::clamp(i + lo, 0, n), b = std::clamp(i + hi + 1, 0, n);
                out[base + i * stride] = b > a && prefix[b] > prefix[a];
            }
        }
}

errt::SensorVisibility::SensorVisibility(std::shared_ptr<const PlanningMap> map,
                                         std::shared_ptr<const SensorModel> sensor)
    : map_(std::move(map)), sensor_(std::move(sensor))
{
    if (!map_)
        throw Exception("SensorVisibility: the planning map is null");
    if (!sensor_)
        throw Exception("SensorVisibility: the sensor model is null");
    extent_ = sensor_->viewExtent();

    const Eigen::Vector3i &d = map_->dims();
    const std::vector<std::uint8_t> &s = map_->states();
    const auto unknown = static_cast<std::uint8_t>(VoxelState::Unknown);
    const auto freeState = static_cast<std::uint8_t>(VoxelState::Free);
    const std::size_t sx = 1, sy = static_cast<std::size_t>(d.x()), sz = static_cast<std::size_t>(d.x()) * d.y();
    frontier_.assign(s.size(), 0);
    const std::size_t columns = static_cast<std::size_t>(d.x()) * d.y();
    std::vector<std::uint32_t> count(columns + 1, 0);
    std::size_t total = 0;
    // Each free voxel marks its unknown face neighbours (free voxels are the minority while exploring).
    for (int z = 0; z < d.z(); ++z)
        for (int y = 0; y < d.y(); ++y)
        {
            std::size_t i = map_->linearIndex(Eigen::Vector3i(0, y, z));
            for (int x = 0; x < d.x(); ++x, ++i)
            {
                if (s[i] != freeState)
                    continue;
                if (x > 0 && s[i - sx] == unknown)
                    frontier_[i - sx] = 1;
                if (x + 1 < d.x() && s[i + sx] == unknown)
                    frontier_[i + sx] = 1;
                if (y > 0 && s[i - sy] == unknown)
                    frontier_[i - sy] = 1;
                if (y + 1 < d.y() && s[i + sy] == unknown)
                    frontier_[i + sy] = 1;
                if (z > 0 && s[i - sz] == unknown)
                    frontier_[i - sz] = 1;
                if (z + 1 < d.z() && s[i + sz] == unknown)
                    frontier_[i + sz] = 1;
            }
        }
    for (int z = 0; z < d.z(); ++z)
        for (int y = 0; y < d.y(); ++y)
        {
            std::size_t i = map_->linearIndex(Eigen::Vector3i(0, y, z));
            for (int x = 0; x < d.x(); ++x, ++i)
                if (frontier_[i])
                {
                    ++count[x + sy * y + 1];
                    ++total;
                }
        }
    if (total > std::numeric_limits<std::uint32_t>::max())
        throw Exception("SensorVisibility: too many frontier voxels (" + std::to_string(total) + ")");
    columnOffsets_.assign(columns + 1, 0);
    for (std::size_t c = 0; c < columns; ++c)
        columnOffsets_[c + 1] = columnOffsets_[c] + count[c + 1];
    frontierZ_.resize(total);
    std::vector<std::uint32_t> fill(columnOffsets_.begin(), columnOffsets_.end() - 1);
    for (int z = 0; z < d.z(); ++z)  // z ascending: each column's list comes out sorted
        for (int y = 0; y < d.y(); ++y)
        {
            std::size_t i = map_->linearIndex(Eigen::Vector3i(0, y, z));
            for (int x = 0; x < d.x(); ++x, ++i)
                if (frontier_[i])
                    frontierZ_[fill[x + sy * y]++] = z;
        }
    // Rows: the x of every column holding a frontier voxel, so that empty columns are skipped.
    rowOffsets_.assign(static_cast<std::size_t>(d.y()) + 1, 0);
    for (int y = 0; y < d.y(); ++y)
    {
        for (int x = 0; x < d.x(); ++x)
            if (count[x + sy * y + 1] > 0)
                rowColumns_.push_back(x);
        rowOffsets_[y + 1] = static_cast<std::uint32_t>(rowColumns_.size());
    }
}

template <typename F>
bool errt::SensorVisibility::forEachCandidate(const Eigen::Vector3d &p, F &&f) const
{
    const PlanningMap &m = *map_;
    const double res = m.resolution(), inv = 1.0 / res;
    const Eigen::Vector3d &o = m.origin();
    const Eigen::Vector3i &d = m.dims();
    const Eigen::Vector3i own = m.indexOf(p);

    // The sensor's own voxel and its face neighbours: seen without being frontier voxels when the sensor sits in
    // unknown or occupied space.
    static const int kNear[7][3] = {{0, 0, 0}, {-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
    for (const auto &k : kNear)
    {
        const Eigen::Vector3i v = own + Eigen::Vector3i(k[0], k[1], k[2]);
        if (m.isInside(v) && m.state(v) == VoxelState::Unknown && sensor_->inView(p, m.centerOf(v)) && f(v))
            return true;
    }

    // Frontier voxels whose centre lies in the view: columns inside the horizontal view bounds, z from viewSpan.
    // Values are clamped to the grid before conversion, so the conversions stay inside the int range.
    auto first = [&](double lo, int axis) {
        const double u = std::clamp((lo - o[axis]) * inv - 0.5 - kIndexSlack, -1.0, static_cast<double>(d[axis]));
        return std::max(0, ceilToInt(u));
    };
    auto last = [&](double hi, int axis) {
        const double u = std::clamp((hi - o[axis]) * inv - 0.5 + kIndexSlack, -1.0, static_cast<double>(d[axis]));
        return std::min(d[axis] - 1, floorToInt(u));
    };
    const int x0 = first(p.x() + extent_.min.x(), 0), x1 = last(p.x() + extent_.max.x(), 0);
    const int y0 = first(p.y() + extent_.min.y(), 1), y1 = last(p.y() + extent_.max.y(), 1);
    for (int y = y0; y <= y1; ++y)
    {
        const double dy = (o.y() + (y + 0.5) * res) - p.y();
        const std::size_t row = static_cast<std::size_t>(d.x()) * y;
        const auto rowEnd = rowColumns_.begin() + rowOffsets_[y + 1];
        for (auto it = std::lower_bound(rowColumns_.begin() + rowOffsets_[y], rowEnd, x0); it != rowEnd && *it <= x1;
             ++it)
        {
            const int x = *it;
            const std::uint32_t b = columnOffsets_[row + x], e = columnOffsets_[row + x + 1];
            const double dx = (o.x() + (x + 0.5) * res) - p.x();
            double zLo, zHi;
            if (!sensor_->viewSpan(dx, dy, zLo, zHi))
                continue;
            const int z0 = first(p.z() + zLo, 2), z1 = last(p.z() + zHi, 2);
            if (z0 > z1)
                continue;
            const bool nearColumn = std::abs(x - own.x()) + std::abs(y - own.y()) <= 1;
            for (std::uint32_t k = b; k < e; ++k)
            {
                const int z = frontierZ_[k];
                if (z < z0)
                    continue;
                if (z > z1)
                    break;
                const Eigen::Vector3i v(x, y, z);
                if (nearColumn && (v - own).cwiseAbs().sum() <= 1)
                    continue;  // handled above
                if (sensor_->inView(p, m.centerOf(v)) && f(v))
                    return true;
            }
        }
    }
    return false;
}

bool errt::SensorVisibility::sees(const Eigen::Vector3d &sensor, const Eigen::Vector3i &voxel) const
{
    return sensor.allFinite() && map_->isInside(voxel) && map_->state(voxel) == VoxelState::Unknown &&
           sensor_->inView(sensor, map_->centerOf(voxel)) && map_->hasLineOfSight(sensor, voxel);
}

std::size_t errt::SensorVisibility::visibleFrom(const Eigen::Vector3d &sensor, std::vector<std::uint32_t> &out,
                                                Stats *stats) const
{
    if (!sensor.allFinite())
        return 0;
    const std::size_t before = out.size();
    std::size_t rays = 0, cells = 0;
    forEachCandidate(sensor, [&](const Eigen::Vector3i &v) {
        const RayHit hit = map_->castRay(sensor, map_->centerOf(v), true, false);
        ++rays;
        cells += hit.cellsVisited;
        if (!hit.blocked)
            out.push_back(static_cast<std::uint32_t>(map_->linearIndex(v)));
        return false;
    });
    if (stats)
    {
        stats->candidates += rays;
        stats->rays += rays;
        stats->cells += cells;
    }
    return out.size() - before;
}

bool errt::SensorVisibility::seesAnyUnknown(const Eigen::Vector3d &sensor, Stats *stats) const
{
    if (!sensor.allFinite())
        return false;
    std::size_t rays = 0, cells = 0;
    const bool found = forEachCandidate(sensor, [&](const Eigen::Vector3i &v) {
        const RayHit hit = map_->castRay(sensor, map_->centerOf(v), true, false);
        ++rays;
        cells += hit.cellsVisited;
        return !hit.blocked;
    });
    if (stats)
    {
        stats->candidates += rays;
        stats->rays += rays;
        stats->cells += cells;
    }
    return found;
}

std::vector<std::uint8_t> errt::SensorVisibility::viewpointCandidateMask() const
{
    const PlanningMap &m = *map_;
    const double inv = 1.0 / m.resolution();
    // Voxel offsets k (target - viewpoint, both centres) that can lie in the view extent; no offset reaches
    // further than the grid, so a longer range is clamped to it before the conversion to int (a range of 1e10 m
    // overflowed it, and the mask came out empty).
    const double reach = static_cast<double>(m.dims().maxCoeff());
    Eigen::Vector3i lo, hi;
    for (int i = 0; i < 3; ++i)
    {
        lo[i] = static_cast<int>(std::ceil(std::max(extent_.min[i] * inv - kIndexSlack, -reach)));
        hi[i] = static_cast<int>(std::floor(std::min(extent_.max[i] * inv + kIndexSlack, reach)));
    }
    std::vector<std::uint8_t> a(frontier_), b(frontier_.size());
    detail::windowAny(a, b, m.dims(), 0, lo.x(), hi.x());
    detail::windowAny(b, a, m.dims(), 1, lo.y(), hi.y());
    detail::windowAny(a, b, m.dims(), 2, lo.z(), hi.z());
    const std::vector<std::uint8_t> &s = m.states();
    const auto freeState = static_cast<std::uint8_t>(VoxelState::Free);
    for (std::size_t i = 0; i < b.size(); ++i)
        b[i] = b[i] && s[i] == freeState;
    return b;
}
