#include <errt/map/VoxelMotionValidator.h>

#include <errt/Exception.h>
#include <errt/map/OctoMapValidityChecker.h>

#include <ompl/base/SpaceInformation.h>

errt::VoxelMotionValidator::VoxelMotionValidator(const ompl::base::SpaceInformationPtr &si)
    : ompl::base::MotionValidator(si),
      position_(*si->getStateSpace()),
      space_(position_.positionBounds(*si->getStateSpace())),
      checker_(std::dynamic_pointer_cast<const OctoMapValidityChecker>(si->getStateValidityChecker()))
{
    if (!checker_)
        throw Exception(
            "VoxelMotionValidator: the state validity checker is not an OctoMapValidityChecker; "
            "pass the planning map explicitly");
}

errt::VoxelMotionValidator::VoxelMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                 std::shared_ptr<const PlanningMap> map)
    : ompl::base::MotionValidator(si),
      position_(*si->getStateSpace()),
      space_(position_.positionBounds(*si->getStateSpace())),
      map_(std::move(map))
{
    if (!map_)
        throw Exception("VoxelMotionValidator: the planning map is null");
}

const std::shared_ptr<const errt::PlanningMap> &errt::VoxelMotionValidator::getMap() const
{
    return checker_ ? checker_->getMap() : map_;
}

bool errt::VoxelMotionValidator::segmentValid(const Eigen::Vector3d &a, const Eigen::Vector3d &b) const
{
    const PlanningMap &map = *getMap();
    return space_.contains(b) && map.inBounds(b) && map.isSegmentFree(a, b);
}

bool errt::VoxelMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
{
    const bool ok = segmentValid(position_.position(s1), position_.position(s2));
    if (ok)
        ++valid_;
    else
        ++invalid_;
    return ok;
}

bool errt::VoxelMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                             std::pair<ompl::base::State *, double> &lastValid) const
{
    const Eigen::Vector3d a = position_.position(s1), b = position_.position(s2);
    if (segmentValid(a, b))
    {
        ++valid_;
        return true;
    }
    ++invalid_;
    // Bisection on the prefix [0, t]: lo is always a valid prefix, hi an invalid one.
    double lo = 0.0, hi = 1.0;
    while (hi - lo > 1e-6)
    {
        const double mid = 0.5 * (lo + hi);
        if (segmentValid(a, a + mid * (b - a)))
            lo = mid;
        else
            hi = mid;
    }
    if (lastValid.first != nullptr)
        si_->getStateSpace()->interpolate(s1, s2, lo, lastValid.first);
    lastValid.second = lo;
    return false;
}
