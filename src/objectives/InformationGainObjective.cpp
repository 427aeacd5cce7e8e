#include <errt/objectives/InformationGainObjective.h>

#include <errt/Exception.h>
#include <errt/objectives/ExplorationObjective.h>

#include <ompl/base/SpaceInformation.h>

#include <cmath>
#include <sstream>

namespace
{
    const ompl::base::StateSpace &spaceOf(const ompl::base::SpaceInformationPtr &si)
    {
        if (!si || !si->getStateSpace())
            throw errt::Exception("InformationGainObjective: the space information is null");
        return *si->getStateSpace();
    }
}  // namespace

errt::InformationGainObjective::InformationGainObjective(const ompl::base::SpaceInformationPtr &si,
                                                         std::shared_ptr<const InformationGain> gain, double spacing,
                                                         double weight)
    : ompl::base::OptimizationObjective(si),
      gain_(std::move(gain)),
      position_(spaceOf(si)),
      spacing_(spacing),
      weight_(weight)
{
    if (!gain_)
        throw Exception("InformationGainObjective: the information gain evaluator is null");
    if (!std::isfinite(spacing) || spacing < 0.0)
    {
        std::ostringstream s;
        s << "InformationGainObjective: interpolation spacing must be finite and >= 0 metres (0 = none), got "
          << spacing;
        throw Exception(s.str());
    }
    if (!ExplorationObjective::isValidWeight(weight))
    {
        std::ostringstream s;
        s << "InformationGainObjective: weight K_nu must be within [0, " << ExplorationObjective::kMaxWeight
          << "], got " << weight;
        throw Exception(s.str());
    }
    description_ = "Information gain";
}

ompl::base::Cost errt::InformationGainObjective::stateCost(const ompl::base::State * /*s*/) const
{
    return identityCost();
}

ompl::base::Cost errt::InformationGainObjective::motionCost(const ompl::base::State * /*s1*/,
                                                            const ompl::base::State * /*s2*/) const
{
    return identityCost();
}

std::vector<Eigen::Vector3d> errt::InformationGainObjective::pathPoints(
    const ompl::geometric::PathGeometric &path) const
{
    std::vector<Eigen::Vector3d> points;
    const std::size_t n = path.getStateCount();
    if (n == 0)
        return points;
    Eigen::Vector3d a = position_.position(path.getState(0));
    for (std::size_t i = 1; i < n; ++i)
    {
        const Eigen::Vector3d b = position_.position(path.getState(i));
        const Eigen::Vector3d d = b - a;
        std::size_t pieces = 1;
        if (spacing_ > 0.0)
        {
            const double q = d.norm() / spacing_;
            if (!std::isfinite(q))
                throw Exception("InformationGainObjective: path state " + std::to_string(i) + " is not finite");
            pieces = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(q - 1e-9)));
        }
        for (std::size_t k = 0; k < pieces; ++k)
            points.push_back(a + (static_cast<double>(k) / static_cast<double>(pieces)) * d);
        a = b;
    }
    points.push_back(a);
    return points;
}

errt::InformationGain::Result errt::InformationGainObjective::evaluatePath(
    const ompl::geometric::PathGeometric &path) const
{
    return gain_->evaluate(pathPoints(path));
}

std::size_t errt::InformationGainObjective::pathGain(const ompl::geometric::PathGeometric &path) const
{
    return gain_->gain(pathPoints(path));
}

std::vector<std::size_t> errt::InformationGainObjective::pathGains(
    const std::vector<ompl::geometric::PathGeometric> &paths) const
{
    std::vector<std::vector<Eigen::Vector3d>> points;
    points.reserve(paths.size());
    for (const auto &p : paths)
        points.push_back(pathPoints(p));
    return gain_->gains(points);
}

ompl::base::Cost errt::InformationGainObjective::explorationCost(const ompl::geometric::PathGeometric &path) const
{
    return ompl::base::Cost(-weight_ * static_cast<double>(pathGain(path)));
}
