#include <errt/Exception.h>
#include <errt/planners/ExplorationParameters.h>
#include <errt/planners/FrontierSelector.h>
#include <errt/planners/TrajectoryImprover.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <errt/planners/SeededRRTstar.h>

#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    bool positiveFinite(double v)
    {
        return std::isfinite(v) && v > 0.0;
    }

    Eigen::Vector3d positionOf(const ob::State *s)
    {
        const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        return Eigen::Vector3d(v[0], v[1], v[2]);
    }
}  // namespace

std::string errt::FrontierSelector::Options::validate() const
{
    if (!positiveFinite(distanceOffset))
        return "distance_offset (d0) must be finite and > 0";
    if (maxTries < 1)
        return "max_tries (K) must be >= 1";
    if (iterations < 1)
        return "iterations must be >= 1";
    if (!ExplorationParameters::acceptsRange(range))
        return "range must be 0 (automatic) or a finite number >= 1e-9";
    if (!positiveFinite(goalRadius))
        return "goal_radius must be finite and > 0";
    if (!positiveFinite(interpolationSpacing))
        return "interpolation_spacing must be finite and > 0";
    return "";
}

errt::FrontierSelector::FrontierSelector(std::shared_ptr<const SensorVisibility> visibility, const Options &options)
    : visibility_(std::move(visibility))
{
    if (!visibility_)
        throw Exception("FrontierSelector: the sensor visibility is null");
    setOptions(options);
}

errt::FrontierSelector::FrontierSelector(std::shared_ptr<const SensorVisibility> visibility)
    : FrontierSelector(std::move(visibility), Options())
{
}

void errt::FrontierSelector::setOptions(const Options &options)
{
    const std::string error = options.validate();
    if (!error.empty())
        throw Exception("FrontierSelector: " + error);
    options_ = options;
}

std::vector<errt::FrontierSelector::Scored> errt::FrontierSelector::rank(const std::vector<Eigen::Vector3d> &goals,
                                                                         const Eigen::Vector3d &robot) const
{
    if (!robot.allFinite())
        throw Exception("FrontierSelector: the robot position is not finite");
    std::vector<Scored> out;
    std::vector<std::uint32_t> seen;
    for (std::size_t i = 0; i < goals.size(); ++i)
    {
        if (!goals[i].allFinite())
            throw Exception("FrontierSelector: goal " + std::to_string(i) + " is not finite");
        seen.clear();
        const std::size_t gain = visibility_->visibleFrom(goals[i], seen);
        if (gain == 0)
            continue;
        Scored s;
        s.index = i;
        s.goal = goals[i];
        s.gain = gain;
        s.distance = (goals[i] - robot).norm();
        s.score = static_cast<double>(gain) / (s.distance + options_.distanceOffset);
        out.push_back(s);
    }
    std::stable_sort(out.begin(), out.end(), [](const Scored &a, const Scored &b) {
        if (a.score != b.score)
            return a.score > b.score;
        if (a.distance != b.distance)
            return a.distance < b.distance;
        return a.index < b.index;
    });
    return out;
}

int errt::FrontierSelector::select(const std::vector<Eigen::Vector3d> &goals, const Eigen::Vector3d &robot) const
{
    const std::vector<Scored> ranking = rank(goals, robot);
    return ranking.empty() ? -1 : static_cast<int>(ranking.front().index);
}

errt::FrontierSelector::Result errt::FrontierSelector::plan(const ob::SpaceInformationPtr &si,
                                                            const Eigen::Vector3d &robot,
                                                            const std::vector<Eigen::Vector3d> &goals,
                                                            const ob::PlannerTerminationCondition &ptc) const
{
    if (!si)
        throw Exception("FrontierSelector: the space information is null");
    const auto *space = dynamic_cast<const ob::RealVectorStateSpace *>(si->getStateSpace().get());
    if (space == nullptr || space->getDimension() != 3)
        throw Exception("FrontierSelector: the state space must be a RealVectorStateSpace of dimension 3, got '" +
                        si->getStateSpace()->getName() + "'");
    if (!si->isSetup())
        si->setup();

    Result result;
    result.plannerStatus = ob::PlannerStatus::UNKNOWN;
    result.ranking = rank(goals, robot);

    ob::ScopedState<ob::RealVectorStateSpace> start(si);
    for (unsigned int i = 0; i < 3; ++i)
        start[i] = robot[i];
    if (!si->satisfiesBounds(start.get()) || !si->isValid(start.get()))
    {
        result.status = Status::InvalidStart;
        result.plannerStatus = ob::PlannerStatus::INVALID_START;
        result.message = "the robot position is out of bounds or invalid";
        return result;
    }
    if (result.ranking.empty())
    {
        result.status = Status::NoGoal;
        result.plannerStatus = ob::PlannerStatus::INVALID_GOAL;
        result.message = "no goal sees unknown space (" + std::to_string(goals.size()) + " given)";
        return result;
    }

    result.status = Status::Unreachable;
    const std::size_t tries = std::min(options_.maxTries, result.ranking.size());
    for (std::size_t k = 0; k < tries; ++k)
    {
        if (ptc)
        {
            result.status = Status::Interrupted;
            result.plannerStatus = ob::PlannerStatus::TIMEOUT;
            break;
        }
        ++result.tries;
        const Scored &target = result.ranking[k];
        ob::ScopedState<ob::RealVectorStateSpace> goal(si);
        for (unsigned int i = 0; i < 3; ++i)
            goal[i] = target.goal[i];
        if (!si->satisfiesBounds(goal.get()) || !si->isValid(goal.get()))
        {
            OMPL_DEBUG("FrontierSelector: goal %zu is invalid, trying the next one", target.index);
            continue;
        }

        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        pdef->addStartState(start);
        auto goalState = std::make_shared<ob::GoalState>(si);
        goalState->setState(goal);
        goalState->setThreshold(options_.goalRadius);
        pdef->setGoal(goalState);
        std::shared_ptr<og::RRTstar> planner;
        if (options_.seed == 0)
            planner = std::make_shared<og::RRTstar>(si);
        else
            planner =
                std::make_shared<SeededRRTstar>(si, static_cast<std::uint_fast32_t>(options_.seed + result.tries));
        planner->setRange(options_.range);
        planner->setProblemDefinition(pdef);
        planner->setup();
        const og::RRTstar *p = planner.get();
        const unsigned int iterations = options_.iterations;
        result.plannerStatus = planner->solve(ob::plannerOrTerminationCondition(
            ptc, ob::PlannerTerminationCondition([p, iterations] { return p->numIterations() >= iterations; })));
        if (result.plannerStatus != ob::PlannerStatus::EXACT_SOLUTION)
        {
            if (ptc)
            {
                result.status = Status::Interrupted;
                break;
            }
            continue;
        }

        const auto solution = std::static_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
        std::vector<const ob::State *> vertices(solution->getStates().begin(), solution->getStates().end());
        if (positionOf(vertices.back()) != target.goal && si->checkMotion(vertices.back(), goal.get()))
            vertices.push_back(goal.get());
        // Interpolated as ERRT's candidates are.
        og::PathGeometric points = errt::TrajectoryImprover(si, options_.interpolationSpacing).interpolate(vertices);
        result.path.clear();
        for (const ob::State *s : points.getStates())
            result.path.push_back(positionOf(s));
        for (std::size_t i = 1; i < result.path.size(); ++i)
            result.length += (result.path[i] - result.path[i - 1]).norm();
        result.status = Status::Reached;
        result.chosen = static_cast<int>(k);
        std::ostringstream out;
        out << "reached goal " << target.index << " (rank " << k << ", gain " << target.gain << ", distance "
            << target.distance << " m, path " << result.length << " m) after " << result.tries << " tries";
        result.message = out.str();
        return result;
    }
    // No path: the last try's RRT* status (often APPROXIMATE_SOLUTION, which tests true) is not the answer.
    result.plannerStatus = ob::PlannerStatus::TIMEOUT;
    if (result.status == Status::Interrupted)
        result.message = "interrupted after " + std::to_string(result.tries) + " tries";
    else
        result.message = "none of the best " + std::to_string(tries) + " goals was reached";
    return result;
}

const char *errt::toString(FrontierSelector::Status status)
{
    switch (status)
    {
        case FrontierSelector::Status::Reached:
            return "reached";
        case FrontierSelector::Status::NoGoal:
            return "no_goal";
        case FrontierSelector::Status::Unreachable:
            return "unreachable";
        case FrontierSelector::Status::InvalidStart:
            return "invalid_start";
        case FrontierSelector::Status::Interrupted:
            return "interrupted";
    }
    return "unknown";
}
