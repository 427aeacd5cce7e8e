#include <errt/objectives/ActuationObjective.h>

#include <errt/Exception.h>
#include <errt/nmpc/UavModel.h>

#include <cmath>
#include <sstream>

namespace
{
    const ompl::base::StateSpace &spaceOf(const ompl::base::SpaceInformationPtr &si)
    {
        if (!si)
            throw errt::Exception("ActuationObjective: the space information must not be null");
        return *si->getStateSpace();
    }
}  // namespace

errt::ActuationObjective::ActuationObjective(const ompl::base::SpaceInformationPtr &si, NmpcSolverPtr solver,
                                             const Eigen::VectorXd &startState)
    : ompl::base::OptimizationObjective(si), solver_(std::move(solver)), position_(spaceOf(si))
{
    if (!solver_)
        throw Exception("ActuationObjective: the NMPC solver must not be null");
    description_ = "Actuation (NMPC)";
    setStartState(startState);
}

errt::ActuationObjective::ActuationObjective(const ompl::base::SpaceInformationPtr &si,
                                             const Eigen::VectorXd &startState, const NmpcOptions &options)
    : ActuationObjective(si, std::make_shared<NmpcSolver>(std::make_shared<UavModel>(), options), startState)
{
}

ompl::base::Cost errt::ActuationObjective::stateCost(const ompl::base::State * /*s*/) const
{
    return identityCost();
}

ompl::base::Cost errt::ActuationObjective::motionCost(const ompl::base::State * /*s1*/,
                                                      const ompl::base::State * /*s2*/) const
{
    return identityCost();
}

std::vector<Eigen::Vector3d> errt::ActuationObjective::referencePositions(
    const ompl::geometric::PathGeometric &path) const
{
    std::vector<Eigen::Vector3d> points;
    points.reserve(path.getStateCount());
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
        points.push_back(position_.position(path.getState(i)));
    if (referenceSpacing_ <= 0.0 || points.size() < 2)
        return points;

    // Points at arc length 0, d, 2d, ... along the polyline, and its end point; only the first n_p are references
    // (the solver uses no more), so a spacing that is tiny against the path's length costs n_p points, not millions.
    const std::size_t horizon = solver_->getOptions().horizon;
    std::vector<Eigen::Vector3d> resampled{points.front()};
    std::size_t k = 1;       // index of the next sample, at arc length k d
    double travelled = 0.0;  // arc length at the start of the current segment
    for (std::size_t i = 0; i + 1 < points.size() && resampled.size() < horizon; ++i)
    {
        const Eigen::Vector3d delta = points[i + 1] - points[i];
        const double length = delta.norm();
        while (length > 0.0 && resampled.size() < horizon &&
               static_cast<double>(k) * referenceSpacing_ <= travelled + length)
        {
            resampled.push_back(points[i] +
                                delta * ((static_cast<double>(k) * referenceSpacing_ - travelled) / length));
            ++k;
        }
        travelled += length;
    }
    if (resampled.size() < horizon && (resampled.back() - points.back()).norm() > 1e-9)
        resampled.push_back(points.back());
    return resampled;
}

errt::NmpcSummary errt::ActuationObjective::solvePath(const ompl::geometric::PathGeometric &path) const
{
    if (path.getStateCount() == 0)
        throw Exception("ActuationObjective: the path is empty");
    return solver_->solve(referencePositions(path), startState_);
}

errt::NmpcSummary errt::ActuationObjective::solvePath(const ompl::geometric::PathGeometric &path,
                                                      const std::vector<Eigen::VectorXd> &initialInputs) const
{
    if (path.getStateCount() == 0)
        throw Exception("ActuationObjective: the path is empty");
    return solver_->solve(referencePositions(path), startState_, initialInputs);
}

ompl::base::Cost errt::ActuationObjective::pathActuation(const ompl::geometric::PathGeometric &path) const
{
    return ompl::base::Cost(solvePath(path).actuationCost);
}

void errt::ActuationObjective::setStartState(const Eigen::VectorXd &startState)
{
    const Eigen::Index nx = solver_->getModel()->getStateDimension();
    if (startState.size() != nx)
        throw Exception("ActuationObjective: the start state must have " + std::to_string(nx) + " entries (model '" +
                        solver_->getModel()->getName() + "'), got " + std::to_string(startState.size()));
    if (!startState.allFinite())
        throw Exception("ActuationObjective: the start state is not finite");
    startState_ = startState;
}

void errt::ActuationObjective::setReferenceSpacing(double spacing)
{
    if (!std::isfinite(spacing) || spacing < 0.0)
    {
        std::ostringstream out;
        out << "ActuationObjective: the reference spacing must be >= 0, got " << spacing;
        throw Exception(out.str());
    }
    referenceSpacing_ = spacing;
}
