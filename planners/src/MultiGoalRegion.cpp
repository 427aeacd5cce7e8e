#include <errt/Exception.h>
#include <errt/planners/MultiGoalRegion.h>

#include "common/MessageText.h"

#include <ompl/base/SpaceInformation.h>

#include <cmath>
#include <limits>
#include <ostream>
#include <string>

using errt::detail::numberText;

namespace ob = ompl::base;

errt::MultiGoalRegion::MultiGoalRegion(const ob::SpaceInformationPtr &si) : ob::GoalSampleableRegion(si)
{
    setThreshold(0.0);
}

errt::MultiGoalRegion::~MultiGoalRegion()
{
    clearGoals();
}

std::size_t errt::MultiGoalRegion::addGoal(const ob::State *state, double radius)
{
    if (state == nullptr)
        throw Exception("MultiGoalRegion::addGoal: the goal state is null");
    if (!std::isfinite(radius) || radius <= 0.0)
        throw Exception("MultiGoalRegion::addGoal: radius " + numberText(radius) + " must be finite and > 0");
    std::vector<double> reals;
    si_->getStateSpace()->copyToReals(reals, state);
    for (std::size_t k = 0; k < reals.size(); ++k)
        if (!std::isfinite(reals[k]))
            throw Exception("MultiGoalRegion::addGoal: coordinate " + std::to_string(k) +
                            " of the goal state is not finite");
    if (!si_->satisfiesBounds(state))
        throw Exception("MultiGoalRegion::addGoal: goal " + std::to_string(goals_.size()) +
                        " lies outside the state space bounds");
    goals_.push_back(si_->cloneState(state));
    radii_.push_back(radius);
    return goals_.size() - 1;
}

void errt::MultiGoalRegion::clearGoals()
{
    for (ob::State *s : goals_)
        si_->freeState(s);
    goals_.clear();
    radii_.clear();
    cursor_.store(0);
}

void errt::MultiGoalRegion::checkIndex(std::size_t i) const
{
    if (i >= goals_.size())
        throw Exception("MultiGoalRegion: goal index " + std::to_string(i) + " is out of range (the region has " +
                        std::to_string(goals_.size()) + " goals)");
}

const ob::State *errt::MultiGoalRegion::getGoal(std::size_t i) const
{
    checkIndex(i);
    return goals_[i];
}

double errt::MultiGoalRegion::getGoalRadius(std::size_t i) const
{
    checkIndex(i);
    return radii_[i];
}

bool errt::MultiGoalRegion::isInGoal(const ob::State *state, std::size_t i) const
{
    checkIndex(i);
    return si_->distance(state, goals_[i]) <= radii_[i];
}

std::vector<std::size_t> errt::MultiGoalRegion::satisfiedGoals(const ob::State *state) const
{
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < goals_.size(); ++i)
        if (si_->distance(state, goals_[i]) <= radii_[i])
            out.push_back(i);
    return out;
}

bool errt::MultiGoalRegion::isSatisfied(const ob::State *st) const
{
    for (std::size_t i = 0; i < goals_.size(); ++i)
        if (si_->distance(st, goals_[i]) <= radii_[i])
            return true;
    return false;
}

bool errt::MultiGoalRegion::isSatisfied(const ob::State *st, double *distance) const
{
    const double d = distanceGoal(st);
    if (distance != nullptr)
        *distance = d;
    return d <= 0.0;
}

double errt::MultiGoalRegion::distanceGoal(const ob::State *st) const
{
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < goals_.size(); ++i)
    {
        const double d = si_->distance(st, goals_[i]) - radii_[i];
        if (d <= 0.0)
            return 0.0;
        best = std::min(best, d);
    }
    return best;
}

void errt::MultiGoalRegion::sampleGoal(ob::State *st) const
{
    if (goals_.empty())
        return;
    const std::size_t i = cursor_.fetch_add(1, std::memory_order_relaxed) % goals_.size();
    si_->copyState(st, goals_[i]);
}

unsigned int errt::MultiGoalRegion::maxSampleCount() const
{
    // Saturated: 1000 * N wraps past 2^32 for N above about 4.3 million goals.
    constexpr std::size_t kMax = std::numeric_limits<unsigned int>::max();
    return static_cast<unsigned int>(goals_.size() > kMax / 1000 ? kMax : 1000 * goals_.size());
}

void errt::MultiGoalRegion::print(std::ostream &out) const
{
    out << "MultiGoalRegion with " << goals_.size() << " goals" << std::endl;
    for (std::size_t i = 0; i < goals_.size(); ++i)
    {
        out << "  goal " << i << " radius " << radii_[i] << ": ";
        si_->printState(goals_[i], out);
    }
}
