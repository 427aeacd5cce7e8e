#include <errt/map/OctoMapValidityChecker.h>

#include "common/MessageText.h"

#include <errt/Exception.h>

#include <ompl/base/SpaceInformation.h>

#include <cmath>
#include <string>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

using errt::detail::numberText;

errt::OctoMapValidityChecker::OctoMapValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                                     std::shared_ptr<const octomap::OcTree> tree, double robotRadius)
    : ompl::base::StateValidityChecker(si), position_(*si->getStateSpace())
{
    if (!(robotRadius > 0.0) || !std::isfinite(robotRadius))
        throw Exception("OctoMapValidityChecker: robot radius must be finite and > 0, got " + numberText(robotRadius));
    PlanningMap::Options options;
    options.robotRadius = robotRadius;
    map_ = std::make_shared<const PlanningMap>(std::move(tree), spaceBounds(), options);
    specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
}

errt::OctoMapValidityChecker::OctoMapValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                                     std::shared_ptr<const PlanningMap> map)
    : ompl::base::StateValidityChecker(si), position_(*si->getStateSpace()), map_(std::move(map))
{
    if (!map_)
        throw Exception("OctoMapValidityChecker: the planning map is null");
    // A map over other bounds than the space's: a state must lie inside both.
    space_ = spaceBounds();
    spaceIsNotMap_ = space_.min != map_->bounds().min || space_.max != map_->bounds().max;
    specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
}

errt::Bounds errt::OctoMapValidityChecker::spaceBounds() const
{
    const auto &space = si_->getStateSpace();
    const ompl::base::RealVectorBounds &b = position_.kind() == StatePosition::Kind::SE3
                                                ? space->as<ompl::base::SE3StateSpace>()->getBounds()
                                                : space->as<ompl::base::RealVectorStateSpace>()->getBounds();
    Bounds bounds;
    for (int i = 0; i < 3; ++i)
    {
        bounds.min[i] = b.low.at(i);
        bounds.max[i] = b.high.at(i);
    }
    return bounds;
}

bool errt::OctoMapValidityChecker::isValid(const ompl::base::State *state) const
{
    const Eigen::Vector3d p = position_.position(state);
    return (!spaceIsNotMap_ || space_.contains(p)) && map_->inBounds(p) && map_->isSphereFree(p);
}

double errt::OctoMapValidityChecker::clearance(const ompl::base::State *state) const
{
    return map_->distanceToBlocked(position_.position(state)) - map_->robotRadius();
}

void errt::OctoMapValidityChecker::rebuild(const PlanningMap::Options &options)
{
    map_ = std::make_shared<const PlanningMap>(map_->tree(), map_->bounds(), options);
}

void errt::OctoMapValidityChecker::setResolution(double resolution)
{
    PlanningMap::Options o{resolution, map_->robotRadius(), map_->unknownIsObstacle()};
    rebuild(o);
}

void errt::OctoMapValidityChecker::setRobotRadius(double radius)
{
    if (!(radius > 0.0) || !std::isfinite(radius))
        throw Exception("OctoMapValidityChecker: robot radius must be finite and > 0, got " + numberText(radius));
    PlanningMap::Options o{map_->resolution(), radius, map_->unknownIsObstacle()};
    rebuild(o);
}

void errt::OctoMapValidityChecker::setUnknownIsObstacle(bool unknownIsObstacle)
{
    PlanningMap::Options o{map_->resolution(), map_->robotRadius(), unknownIsObstacle};
    rebuild(o);
}
