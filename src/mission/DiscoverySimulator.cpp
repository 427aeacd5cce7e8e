#include <errt/mission/DiscoverySimulator.h>

#include "common/MessageText.h"

#include <errt/Exception.h>
#include <errt/map/PlanningMap.h>
#include <errt/mission/DiscoverableSpace.h>
#include <errt/sensor/SensorModel.h>
#include <errt/world/World.h>

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <string>

using errt::detail::numberText;

errt::DiscoverySimulator::DiscoverySimulator(const World &world, std::shared_ptr<const SensorModel> sensor,
                                             std::shared_ptr<const DiscoverableSpace> discoverable)
    : index_(world), sensor_(std::move(sensor)), discoverable_(std::move(discoverable))
{
    if (!sensor_)
        throw Exception("DiscoverySimulator: the sensor is null");
    if (discoverable_ &&
        (discoverable_->voxelCount() != index_.size() || discoverable_->index().dims() != index_.dims()))
        throw Exception("DiscoverySimulator: the discoverable set has " + std::to_string(discoverable_->voxelCount()) +
                        " voxels, the world " + std::to_string(index_.size()) + " (built for another world?)");
    PlanningMap::Options options;
    options.robotRadius = 0.0;
    options.unknownIsObstacle = true;
    truth_ = std::make_unique<PlanningMap>(world.tree(), world.bounds(), options);
    truthOffset_ = truth_->indexOf(index_.centerOf(Eigen::Vector3i::Zero()));
    knownMask_.assign(index_.size(), 0);
    known_ = std::make_shared<octomap::OcTree>(world.resolution());
}

errt::DiscoverySimulator::~DiscoverySimulator() = default;

double errt::DiscoverySimulator::coverage() const
{
    if (!discoverable_ || discoverable_->size() == 0)
        return 0.0;
    return static_cast<double>(discoveredCount_) / static_cast<double>(discoverable_->size());
}

void errt::DiscoverySimulator::reveal(const Eigen::Vector3i &v, std::size_t i)
{
    knownMask_[i] = 1;
    ++knownCount_;
    if (discoverable_ && discoverable_->contains(i))
        ++discoveredCount_;
    const bool occupied = truth_->state(v + truthOffset_) != VoxelState::Free;
    const Eigen::Vector3d c = index_.centerOf(v);
    const octomap::OcTreeKey key = known_->coordToKey(c.x(), c.y(), c.z());
    known_->setNodeValue(key, occupied ? known_->getClampingThresMaxLog() : known_->getClampingThresMinLog());
}

std::size_t errt::DiscoverySimulator::revealAround(const Eigen::Vector3d &centre, double radius)
{
    if (!centre.allFinite())
        throw Exception("DiscoverySimulator::revealAround: the centre must be a finite point");
    if (!std::isfinite(radius) || !(radius >= 0.0))
        throw Exception("DiscoverySimulator::revealAround: radius " + numberText(radius) + " must be finite and >= 0");
    const Eigen::Vector3i last = index_.dims() - Eigen::Vector3i::Ones();
    const Eigen::Vector3i lo = index_.voxelOf(centre - Eigen::Vector3d::Constant(radius)).cwiseMax(0);
    const Eigen::Vector3i hi = index_.voxelOf(centre + Eigen::Vector3d::Constant(radius)).cwiseMin(last);
    const double r2 = radius * radius;
    const std::size_t before = knownCount_;
    for (int z = lo.z(); z <= hi.z(); ++z)
        for (int y = lo.y(); y <= hi.y(); ++y)
            for (int x = lo.x(); x <= hi.x(); ++x)
            {
                const Eigen::Vector3i v(x, y, z);
                const std::size_t i = index_.linearIndex(v);
                if (!knownMask_[i] && (index_.centerOf(v) - centre).squaredNorm() <= r2)
                    reveal(v, i);
            }
    return knownCount_ - before;
}

std::size_t errt::DiscoverySimulator::observe(const Eigen::Vector3d &sensorPosition)
{
    if (!sensorPosition.allFinite())
        throw Exception("DiscoverySimulator::observe: the sensor position must be a finite point");
    const Bounds view = sensor_->viewBounds(sensorPosition);
    const double res = index_.resolution();
    const Eigen::Vector3d &origin = index_.origin();
    const Eigen::Vector3i last = index_.dims() - Eigen::Vector3i::Ones();
    // Voxels whose centres may lie in the view box (one voxel of slack; inView() decides).
    const Eigen::Vector3i lo = index_.voxelOf(view.min).cwiseMax(0);
    const Eigen::Vector3i hi = index_.voxelOf(view.max).cwiseMin(last);
    const std::size_t before = knownCount_;
    for (int y = lo.y(); y <= hi.y(); ++y)
        for (int x = lo.x(); x <= hi.x(); ++x)
        {
            const double cx = origin.x() + (x + 0.5) * res, cy = origin.y() + (y + 0.5) * res;
            double zMin = 0.0, zMax = 0.0;
            if (!sensor_->viewSpan(cx - sensorPosition.x(), cy - sensorPosition.y(), zMin, zMax))
                continue;
            const int z0 = std::max(lo.z(), index_.voxelOf(Eigen::Vector3d(cx, cy, sensorPosition.z() + zMin)).z());
            const int z1 = std::min(hi.z(), index_.voxelOf(Eigen::Vector3d(cx, cy, sensorPosition.z() + zMax)).z());
            for (int z = z0; z <= z1; ++z)
            {
                const Eigen::Vector3i v(x, y, z);
                const std::size_t i = index_.linearIndex(v);
                if (knownMask_[i])
                    continue;
                const Eigen::Vector3d c = index_.centerOf(v);
                if (sensor_->inView(sensorPosition, c) && !truth_->castRay(sensorPosition, c, true, false).blocked)
                    reveal(v, i);
            }
        }
    return knownCount_ - before;
}
