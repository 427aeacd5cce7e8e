#include <errt/map/OctoMapValidityChecker.h>

#include "common/MessageText.h"

#include <errt/Exception.h>

#include <ompl/base/SpaceInformation.h>

#include <algorithm>
#include <cmath>
#include <limits>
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
    map_ =
        std::make_shared<const PlanningMap>(std::move(tree), position_.positionBounds(*si_->getStateSpace()), options);
    specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
}

errt::OctoMapValidityChecker::OctoMapValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                                     std::shared_ptr<const PlanningMap> map)
    : ompl::base::StateValidityChecker(si), position_(*si->getStateSpace()), map_(std::move(map))
{
    if (!map_)
        throw Exception("OctoMapValidityChecker: the planning map is null");
    // A map over other bounds than the space's: a state must lie inside both.
    space_ = position_.positionBounds(*si_->getStateSpace());
    spaceIsNotMap_ = space_.min != map_->bounds().min || space_.max != map_->bounds().max;
    specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
}

bool errt::OctoMapValidityChecker::isValid(const ompl::base::State *state) const
{
    const Eigen::Vector3d p = position_.position(state);
    return (!spaceIsNotMap_ || space_.contains(p)) && map_->inBounds(p) && map_->isSphereFree(p);
}

double errt::OctoMapValidityChecker::clearance(const ompl::base::State *state) const
{
    const Eigen::Vector3d p = position_.position(state);
    // Outside the bounds the state is invalid: minus its distance to them, whatever the voxels around it (at least
    // the least normal double, for a point so close that the distance's square underflows).
    if (!p.allFinite())
        return -std::numeric_limits<double>::infinity();
    const bool inside = map_->inBounds(p) && (!spaceIsNotMap_ || space_.contains(p));
    if (!inside)
    {
        double outside = map_->bounds().distanceOutside(p);
        if (spaceIsNotMap_)
            outside = std::max(outside, space_.distanceOutside(p));
        return -std::max(outside, std::numeric_limits<double>::min());
    }
    return map_->distanceToBlocked(p) - map_->robotRadius();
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
