#include <errt/exploration/GoalGenerator.h>

#include <errt/Exception.h>
#include <errt/map/GridIndex.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

namespace
{
    /** Uniform double in [0, 1) from 53 random bits (the same on every platform, unlike std distributions). */
    double uniform01(std::mt19937_64 &rng)
    {
        return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
    }

    /** Uniform integer in [0, n), n > 0, without modulo bias. */
    std::size_t uniformIndex(std::mt19937_64 &rng, std::size_t n)
    {
        const std::uint64_t m = static_cast<std::uint64_t>(n);
        const std::uint64_t limit =
            std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % m;
        std::uint64_t x;
        do
            x = rng();
        while (x >= limit);
        return static_cast<std::size_t>(x % m);
    }

    /** Free voxels whose box has an intersection of positive volume with @p region. */
    std::vector<std::uint32_t> freeVoxelsMeeting(const errt::PlanningMap &m, const errt::Bounds &region)
    {
        std::vector<std::uint32_t> out;
        const double inv = 1.0 / m.resolution();
        Eigen::Vector3i a, b;
        for (int i = 0; i < 3; ++i)
        {
            // voxel v meets the region when origin + v res < max and origin + (v + 1) res > min
            a[i] = std::max(0, errt::gridFloor((region.min[i] - m.origin()[i]) * inv));
            b[i] = std::min(m.dims()[i] - 1, errt::gridCeil((region.max[i] - m.origin()[i]) * inv) - 1);
            if (a[i] > b[i])
                return out;
        }
        const auto freeState = static_cast<std::uint8_t>(errt::VoxelState::Free);
        const std::vector<std::uint8_t> &s = m.states();
        for (int z = a.z(); z <= b.z(); ++z)
            for (int y = a.y(); y <= b.y(); ++y)
                for (int x = a.x(); x <= b.x(); ++x)
                {
                    const Eigen::Vector3i v(x, y, z);
                    const std::size_t i = m.linearIndex(v);
                    if (s[i] != freeState)
                        continue;
                    const Eigen::Vector3d lo = m.centerOf(v) - Eigen::Vector3d::Constant(0.5 * m.resolution());
                    const Eigen::Vector3d hi = lo + Eigen::Vector3d::Constant(m.resolution());
                    if ((lo.array() < region.max.array()).all() && (hi.array() > region.min.array()).all())
                        out.push_back(static_cast<std::uint32_t>(i));
                }
        return out;
    }
}  // namespace

std::string errt::GoalGenerator::Options::validate() const
{
    std::ostringstream s;
    if (goalCount < 1)
        s << "GoalGenerator: goalCount (n_goal) must be >= 1, got " << goalCount;
    else if (!std::isfinite(minRobotDistance) || minRobotDistance < 0.0)
        s << "GoalGenerator: minRobotDistance must be finite and >= 0 metres, got " << minRobotDistance;
    else if (!std::isfinite(minGoalSpacing) || minGoalSpacing < 0.0)
        s << "GoalGenerator: minGoalSpacing must be finite and >= 0 metres, got " << minGoalSpacing;
    else if (useLocalBox && (!localBoxHalfExtent.allFinite() || (localBoxHalfExtent.array() <= 0.0).any()))
        s << "GoalGenerator: localBoxHalfExtent must be finite and > 0 on every axis, got ("
          << localBoxHalfExtent.transpose() << ")";
    else if (maxAttempts < 1)
        s << "GoalGenerator: maxAttempts must be >= 1, got " << maxAttempts;
    return s.str();
}

errt::GoalGenerator::GoalGenerator(std::shared_ptr<const SensorVisibility> visibility, const Options &options)
    : visibility_(std::move(visibility)), options_(options)
{
    if (!visibility_)
        throw Exception("GoalGenerator: the sensor visibility is null");
    const std::string error = options_.validate();
    if (!error.empty())
        throw Exception(error);
    if (visibility_->map().voxelCount() > std::numeric_limits<std::uint32_t>::max())
        throw Exception("GoalGenerator: the map has more voxels than 32-bit indices address");
    freeVoxels_ = freeVoxelsMeeting(visibility_->map(), visibility_->map().bounds());
}

errt::GoalGenerator::GoalGenerator(std::shared_ptr<const PlanningMap> map, std::shared_ptr<const SensorModel> sensor,
                                   const Options &options)
    : GoalGenerator(std::make_shared<const SensorVisibility>(std::move(map), std::move(sensor)), options)
{
}

errt::GoalGenerator::GoalGenerator(std::shared_ptr<const SensorVisibility> visibility)
    : GoalGenerator(std::move(visibility), Options())
{
}

errt::GoalGenerator::GoalGenerator(std::shared_ptr<const PlanningMap> map, std::shared_ptr<const SensorModel> sensor)
    : GoalGenerator(std::move(map), std::move(sensor), Options())
{
}

bool errt::GoalGenerator::isViewpoint(const Eigen::Vector3d &p) const
{
    const PlanningMap &m = visibility_->map();
    return p.allFinite() && m.inBounds(p) && m.stateAt(p) == VoxelState::Free && m.isSphereFree(p) &&
           visibility_->seesAnyUnknown(p);
}

errt::GoalGenerator::Result errt::GoalGenerator::generate(const Eigen::Vector3d &robot, std::uint64_t seed) const
{
    if (!robot.allFinite())
        throw Exception("GoalGenerator: the robot position must be finite");
    Result r;
    if (visibility_->frontierCount() == 0)
    {
        r.status = Status::NoGoalExists;
        return r;
    }
    const PlanningMap &m = visibility_->map();
    const std::size_t wanted = options_.goalCount;
    const double minRobot2 = options_.minRobotDistance * options_.minRobotDistance;
    const double minSpacing2 = options_.minGoalSpacing * options_.minGoalSpacing;
    std::mt19937_64 rng(seed);
    std::vector<std::uint8_t> candidateMask;  // computed on the first exhaustive scan

    // A viewpoint becomes a goal when it respects the distance rules.
    auto spaced = [&](const Eigen::Vector3d &p) {
        if ((p - robot).squaredNorm() < minRobot2)
            return false;
        for (const auto &g : r.goals)
            if ((p - g).squaredNorm() < minSpacing2)
                return false;
        return true;
    };

    // Random search in one region; returns true when some viewpoint was met.
    auto sample = [&](const Bounds &region, const std::vector<std::uint32_t> &pool) {
        bool sawViewpoint = false;
        const double res = m.resolution();
        std::size_t attempts = 0;
        while (r.goals.size() < wanted && attempts < options_.maxAttempts && !pool.empty())
        {
            ++attempts;
            const Eigen::Vector3i v = m.voxelAt(pool[uniformIndex(rng, pool.size())]);
            const Eigen::Vector3d lo = m.centerOf(v) - Eigen::Vector3d::Constant(0.5 * res);
            Eigen::Vector3d p;
            for (int i = 0; i < 3; ++i)
            {
                const double a = std::max(lo[i], region.min[i]), b = std::min(lo[i] + res, region.max[i]);
                p[i] = a + uniform01(rng) * (b - a);
            }
            // The distance rules cost nothing next to ray casting; once some viewpoint has been met (which
            // settles the no-goal decision), a sample that breaks them is not ray-cast.
            const bool ok = spaced(p);
            if (!ok && sawViewpoint)
                continue;
            if (!isViewpoint(p))
                continue;
            sawViewpoint = true;
            if (ok)
                r.goals.push_back(p);
        }
        r.attempts += attempts;
        return sawViewpoint;
    };

    // Exhaustive scan of the voxel centres of a region, in a seeded random order.
    auto scan = [&](const Bounds &region, const std::vector<std::uint32_t> &pool) {
        r.exhaustive = true;
        if (candidateMask.empty())
            candidateMask = visibility_->viewpointCandidateMask();
        std::vector<std::uint32_t> order;
        for (const std::uint32_t i : pool)
            if (candidateMask[i])
                order.push_back(i);
        for (std::size_t k = order.size(); k > 1; --k)  // Fisher-Yates
            std::swap(order[k - 1], order[uniformIndex(rng, k)]);
        bool sawViewpoint = false;
        for (const std::uint32_t i : order)
        {
            const Eigen::Vector3d c = m.centerOf(m.voxelAt(i));
            if (!region.contains(c))
                continue;
            ++r.centresScanned;
            const bool ok = spaced(c);
            if (!ok && sawViewpoint)
                continue;
            if (!isViewpoint(c))
                continue;
            sawViewpoint = true;
            if (!ok)
                continue;
            r.goals.push_back(c);
            if (r.goals.size() >= wanted)
                break;
        }
        return sawViewpoint;
    };

    bool searchWholeMap = true;
    if (options_.useLocalBox)
    {
        Bounds box;
        box.min = (robot - options_.localBoxHalfExtent).cwiseMax(m.bounds().min);
        box.max = (robot + options_.localBoxHalfExtent).cwiseMin(m.bounds().max);
        if ((box.max.array() > box.min.array()).all())
        {
            const std::vector<std::uint32_t> pool = freeVoxelsMeeting(m, box);
            sample(box, pool);
            if (r.goals.empty())
                scan(box, pool);
        }
        searchWholeMap = r.goals.empty();
        r.usedFallback = searchWholeMap;
    }
    bool sawViewpoint = true;
    if (searchWholeMap)
    {
        sawViewpoint = sample(m.bounds(), freeVoxels_);
        if (r.goals.empty())
            sawViewpoint = scan(m.bounds(), freeVoxels_) || sawViewpoint;
    }
    if (r.goals.size() >= wanted)
        r.status = Status::Ok;
    else if (!r.goals.empty() || sawViewpoint)
        r.status = Status::Partial;
    else
        r.status = Status::NoGoalExists;
    return r;
}

const char *errt::toString(GoalGenerator::Status status)
{
    switch (status)
    {
        case GoalGenerator::Status::Ok:
            return "ok";
        case GoalGenerator::Status::Partial:
            return "partial";
        default:
            return "no_goal_exists";
    }
}
