#include <errt/Exception.h>
#include <errt/planners/TrajectoryImprover.h>

#include "common/MessageText.h"

#include <cmath>
#include <string>
#include <utility>

using errt::detail::numberText;

namespace ob = ompl::base;
namespace og = ompl::geometric;

errt::TrajectoryImprover::TrajectoryImprover(ob::SpaceInformationPtr si, double spacing) : si_(std::move(si))
{
    if (!si_)
        throw Exception("TrajectoryImprover: the space information is null");
    setSpacing(spacing);
}

void errt::TrajectoryImprover::setSpacing(double spacing)
{
    if (!std::isfinite(spacing) || spacing <= 0.0)
        throw Exception("TrajectoryImprover: interpolation spacing " + numberText(spacing) + " must be finite and > 0");
    spacing_ = spacing;
}

std::vector<const ob::State *> errt::TrajectoryImprover::connectGoal(const std::vector<const ob::State *> &chain,
                                                                     const ob::State *goal, bool *connected) const
{
    if (connected != nullptr)
        *connected = false;
    if (goal == nullptr || chain.empty() || !si_->isValid(goal))
        return chain;
    for (std::size_t i = 0; i < chain.size(); ++i)
        if (si_->checkMotion(chain[i], goal))
        {
            std::vector<const ob::State *> out(chain.begin(), chain.begin() + static_cast<std::ptrdiff_t>(i) + 1);
            // A vertex that coincides with the goal would give a zero-length segment.
            if (si_->distance(out.back(), goal) > 0.0)
                out.push_back(goal);
            else
                out.back() = goal;
            if (connected != nullptr)
                *connected = true;
            return out;
        }
    return chain;
}

std::vector<const ob::State *> errt::TrajectoryImprover::removeRedundant(
    const std::vector<const ob::State *> &path) const
{
    if (path.size() <= 2)
        return path;
    std::vector<const ob::State *> out{path.front()};
    for (std::size_t k = 1; k + 1 < path.size(); ++k)
        if (!si_->checkMotion(out.back(), path[k + 1]))
            out.push_back(path[k]);
    out.push_back(path.back());
    return out;
}

og::PathGeometric errt::TrajectoryImprover::interpolate(const std::vector<const ob::State *> &path) const
{
    og::PathGeometric out(si_);
    if (path.empty())
        return out;
    ob::State *tmp = si_->allocState();
    out.append(path.front());
    for (std::size_t k = 0; k + 1 < path.size(); ++k)
    {
        const double len = si_->distance(path[k], path[k + 1]);
        if (len == 0.0)
            continue;  // a repeated state adds no point
        // Points at j * spacing for j = 1 .. while strictly before the segment end (with a small tolerance so
        // that a point does not land a rounding error away from the end).
        for (int j = 1; j * spacing_ < len - 1e-9 * std::max(1.0, len); ++j)
        {
            si_->getStateSpace()->interpolate(path[k], path[k + 1], j * spacing_ / len, tmp);
            out.append(tmp);
        }
        out.append(path[k + 1]);
    }
    si_->freeState(tmp);
    return out;
}

og::PathGeometric errt::TrajectoryImprover::improve(const std::vector<const ob::State *> &chain, const ob::State *goal,
                                                    bool *connected) const
{
    return interpolate(removeRedundant(connectGoal(chain, goal, connected)));
}
