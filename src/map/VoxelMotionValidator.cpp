#include <errt/map/VoxelMotionValidator.h>

#include <errt/Exception.h>
#include <errt/map/OctoMapValidityChecker.h>

#include <ompl/base/SpaceInformation.h>

namespace
{
    std::shared_ptr<const errt::PlanningMap> mapOf(const ompl::base::SpaceInformationPtr &si)
    {
        const auto *checker = dynamic_cast<const errt::OctoMapValidityChecker *>(si->getStateValidityChecker().get());
        if (checker == nullptr)
            throw errt::Exception(
                "VoxelMotionValidator: the state validity checker is not an OctoMapValidityChecker; "
                "pass the planning map explicitly");
        return checker->getMap();
    }
}  // namespace

errt::VoxelMotionValidator::VoxelMotionValidator(const ompl::base::SpaceInformationPtr &si)
    : VoxelMotionValidator(si, mapOf(si))
{
}

errt::VoxelMotionValidator::VoxelMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                 std::shared_ptr<const PlanningMap> map)
    : ompl::base::MotionValidator(si), position_(*si->getStateSpace()), map_(std::move(map))
{
    if (!map_)
        throw Exception("VoxelMotionValidator: the planning map is null");
}

bool errt::VoxelMotionValidator::segmentValid(const Eigen::Vector3d &a, const Eigen::Vector3d &b) const
{
    return map_->inBounds(b) && map_->isSegmentFree(a, b);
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
