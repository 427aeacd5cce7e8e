#include <errt/Exception.h>
#include <errt/exploration/InformationGain.h>
#include <errt/map/OctoMapValidityChecker.h>
#include <errt/map/PlanningMap.h>
#include <errt/map/StatePosition.h>
#include <errt/map/VoxelMotionValidator.h>
#include <errt/nmpc/UavModel.h>
#include <errt/objectives/ExplorationObjective.h>
#include <errt/planners/ERRT.h>
#include <errt/planners/ExplorationProblem.h>
#include <errt/planners/FrontierSelector.h>
#include <errt/planners/NBVPlanner.h>
#include <errt/planners/MultiGoalRegion.h>
#include <errt/sensor/LidarModel.h>
#include <errt/sensor/SensorVisibility.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    double secondsSince(const ompl::time::point &start)
    {
        return ompl::time::seconds(ompl::time::now() - start);
    }

    /** The path's points at most @p spacing apart: for each segment a -> b, a + j spacing (strictly before b), b. */
    std::shared_ptr<og::PathGeometric> interpolated(const og::PathGeometric &path, double spacing)
    {
        const ob::SpaceInformationPtr &si = path.getSpaceInformation();
        auto out = std::make_shared<og::PathGeometric>(si);
        if (path.getStateCount() == 0)
            return out;
        out->append(path.getState(0));
        ob::State *tmp = si->allocState();
        for (std::size_t k = 1; k < path.getStateCount(); ++k)
        {
            const ob::State *a = path.getState(k - 1), *b = path.getState(k);
            const double d = si->distance(a, b);
            if (d == 0.0)
                continue;  // a repeated state adds no point
            for (unsigned int j = 1; j * spacing < d; ++j)
            {
                si->getStateSpace()->interpolate(a, b, j * spacing / d, tmp);
                out->append(tmp);
            }
            out->append(b);
        }
        si->freeState(tmp);
        return out;
    }

    /** Points from @p a to @p b at most @p spacing apart (both ends included). */
    std::vector<Eigen::Vector3d> interpolatedSegment(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double spacing)
    {
        const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
        std::vector<Eigen::Vector3d> points;
        for (int i = 0; i <= pieces; ++i)
            points.push_back(a + (b - a) * (static_cast<double>(i) / pieces));
        return points;
    }
}  // namespace

errt::ExplorationProblem::ExplorationProblem() = default;
errt::ExplorationProblem::~ExplorationProblem() = default;

Eigen::VectorXd errt::ExplorationProblem::uavState(const Eigen::Vector3d &position, const Eigen::Vector3d &velocity,
                                                   double roll, double pitch)
{
    Eigen::VectorXd x(8);
    x << position, velocity, roll, pitch;
    return x;
}

errt::ExplorationProblem::Result errt::ExplorationProblem::solve(std::shared_ptr<const octomap::OcTree> tree,
                                                                 const Bounds &bounds, const Eigen::VectorXd &state,
                                                                 const Parameters &parameters,
                                                                 const ob::PlannerTerminationCondition &ptc)
{
    const ompl::time::point start = ompl::time::now();
    const std::string error = parameters.validate();
    if (!error.empty())
        throw Exception("ExplorationProblem: " + error);
    if (!tree)
        throw Exception("ExplorationProblem: the map is null");
    if (!bounds.isValid())
        throw Exception("ExplorationProblem: the bounds are not finite or empty (max must exceed min on every axis)");
    if (state.size() != 8)
        throw Exception("ExplorationProblem: the measured state has " + std::to_string(state.size()) +
                        " entries; the UAV model needs 8 [p, v, roll, pitch]");
    if (!state.allFinite())
        throw Exception("ExplorationProblem: the measured state is not finite");
    const Eigen::Vector3d robot = state.head<3>();

    Result result;
    result.status = ob::PlannerStatus::UNKNOWN;

    // The seed governs every OMPL RNG created from here on (the planner's, its state samplers). OMPL 1.5.2 logs an
    // error on every setSeed() after the first RNG of the process, yet restarts its seed sequence all the same:
    // that message is silenced for this one call.
    {
        const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(parameters.seed));
        ompl::msg::setLogLevel(level);
    }

    // Goals stage: one snapshot, one visibility index, the goals.
    ompl::time::point stage = ompl::time::now();
    PlanningMap::Options mapOptions;
    mapOptions.resolution = parameters.gRes;
    mapOptions.robotRadius = parameters.robotRadius;
    mapOptions.unknownIsObstacle = true;
    const auto map = std::make_shared<const PlanningMap>(tree, bounds, mapOptions);

    auto space = std::make_shared<ob::RealVectorStateSpace>(3);
    ob::RealVectorBounds spaceBounds(3);
    for (unsigned int i = 0; i < 3; ++i)
    {
        spaceBounds.setLow(i, bounds.min[i]);
        spaceBounds.setHigh(i, bounds.max[i]);
    }
    space->setBounds(spaceBounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<OctoMapValidityChecker>(si, map));
    si->setMotionValidator(std::make_shared<VoxelMotionValidator>(si, map));
    si->setup();

    ob::ScopedState<ob::RealVectorStateSpace> startState(si);
    for (unsigned int i = 0; i < 3; ++i)
        startState[i] = robot[i];
    if (!si->isValid(startState.get()))
    {
        result.outcome = Outcome::InvalidStart;
        result.status = ob::PlannerStatus::INVALID_START;
        std::ostringstream out;
        out << "the robot at (" << robot.x() << ", " << robot.y() << ", " << robot.z() << ") is "
            << (!bounds.contains(robot)                      ? "outside the bounds"
                : map->stateAt(robot) == VoxelState::Unknown ? "in unknown space"
                : map->stateAt(robot) == VoxelState::Occupied
                    ? "in an occupied voxel"
                    : "in collision (robot radius " + std::to_string(parameters.robotRadius) + " m)");
        result.message = out.str();
        result.times.goals = secondsSince(stage);
        result.times.total = secondsSince(start);
        return result;
    }

    const auto lidar = std::make_shared<const LidarModel>(parameters.rS, parameters.thetaS, parameters.lS);
    const auto visibility = std::make_shared<const SensorVisibility>(map, lidar);
    GoalGenerator::Options goalOptions;
    goalOptions.goalCount = parameters.nGoal;
    goalOptions.minRobotDistance = parameters.minGoalDistance;
    goalOptions.useLocalBox = parameters.localBox;
    goalOptions.localBoxHalfExtent = parameters.localBoxHalfExtent;
    const GoalGenerator generator(visibility, goalOptions);
    const GoalGenerator::Result goals = generator.generate(robot, parameters.seed);
    result.goalStatus = goals.status;
    result.goalFallback = goals.usedFallback;
    result.goals = goals.goals;
    result.times.goals = secondsSince(stage);
    if (goals.status == GoalGenerator::Status::NoGoalExists)
    {
        result.outcome = Outcome::ExplorationComplete;
        result.status = ob::PlannerStatus::INVALID_GOAL;
        result.message = "exploration complete: no free point of the map sees unknown space";
        result.times.total = secondsSince(start);
        return result;
    }
    if (goals.goals.empty())
    {
        result.outcome = Outcome::NoCandidate;
        result.status = ob::PlannerStatus::INVALID_GOAL;
        result.message = "no goal: every viewpoint is closer to the robot than min_goal_distance";
        result.times.total = secondsSince(start);
        return result;
    }

    if (parameters.planner == Planner::NBVP || parameters.planner == Planner::Frontier)
    {
        // The baselines share the snapshot, checker, sensor and goal generation (hence the same completion test);
        // they choose their path their own way and skip the candidate evaluation.
        stage = ompl::time::now();
        if (parameters.planner == Planner::NBVP)
        {
            auto planner = std::make_shared<NBVPlanner>(si, visibility);
            planner->setSeed(parameters.seed);
            planner->setSeedBranch(nbvRemainder_);
            auto pdef = std::make_shared<ob::ProblemDefinition>(si);
            pdef->addStartState(startState);
            planner->setProblemDefinition(pdef);
            planner->setup();
            result.status = planner->solve(ptc);
            if (planner->getOutcome() == NBVPlanner::Outcome::Selected)
            {
                const std::vector<Eigen::Vector3d> branch = planner->getBestBranch();
                nbvRemainder_ = planner->getRemainingBranch();
                // Receding horizon: only the first edge is flown.
                result.path = interpolatedSegment(branch[0], branch[1], parameters.interpolationSpacing);
                result.message =
                    "next-best-view branch of " + std::to_string(branch.size() - 1) + " edges; flying its first edge";
            }
            else
            {
                nbvRemainder_.clear();
                result.message =
                    std::string("the next-best-view tree found no gain (") + toString(planner->getOutcome()) + ")";
            }
        }
        else
        {
            FrontierSelector::Options options;
            options.iterations = parameters.iter;
            options.range = parameters.range;
            options.goalRadius = parameters.goalRadius;
            options.interpolationSpacing = parameters.interpolationSpacing;
            const FrontierSelector selector(visibility, options);
            const FrontierSelector::Result r = selector.plan(si, robot, goals.goals, ptc);
            result.status = r.plannerStatus;
            result.message = r.message;
            if (r.status == FrontierSelector::Status::Reached)
                result.path = r.path;
        }
        result.times.tree = secondsSince(stage);
        if (result.path.size() >= 2)
        {
            result.outcome = Outcome::Selected;
            result.status = ob::PlannerStatus::EXACT_SOLUTION;
        }
        else
        {
            result.path.clear();
            result.outcome = Outcome::NoCandidate;
        }
        result.times.total = secondsSince(start);
        return result;
    }

    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->addStartState(startState);
    auto region = std::make_shared<MultiGoalRegion>(si);
    for (const Eigen::Vector3d &g : goals.goals)
    {
        ob::ScopedState<ob::RealVectorStateSpace> s(si);
        for (unsigned int i = 0; i < 3; ++i)
            s[i] = g[i];
        region->addGoal(s.get(), parameters.goalRadius);
    }
    pdef->setGoal(region);

    NmpcOptions nmpcOptions;
    nmpcOptions.horizon = parameters.nP;
    nmpcOptions.inputWeights = parameters.qU;
    nmpcOptions.inputRateWeights = parameters.qDu;
    if (!solver_)
        solver_ = std::make_shared<NmpcSolver>(std::make_shared<const UavModel>(), nmpcOptions);
    else
        solver_->setOptions(nmpcOptions);
    ExplorationEvaluator::Options evaluatorOptions;
    evaluatorOptions.distanceWeight = parameters.kD;
    evaluatorOptions.gainWeight = parameters.kNu;
    evaluatorOptions.actuationWeight = parameters.kA;
    evaluatorOptions.pruning = parameters.pruning;
    const auto gain = std::make_shared<const InformationGain>(visibility);
    ExplorationEvaluator evaluator(gain, solver_, state, evaluatorOptions);
    // The tree runs on K_d * length; the evaluator's totals are this objective's path-level totals.
    pdef->setOptimizationObjective(
        std::make_shared<ExplorationObjective>(si, gain, solver_, state, parameters.kD, parameters.kNu, parameters.kA));

    if (parameters.planner == Planner::ERRT)
    {
        auto planner = std::make_shared<ERRT>(si);
        planner->setExplorationParameters(parameters);
        planner->setCandidateEvaluator([&evaluator](std::vector<Candidate> &candidates) {
            evaluator.evaluate(candidates);
            const auto &evaluations = evaluator.getEvaluations();
            for (std::size_t i = 0; i < candidates.size() && i < evaluations.size(); ++i)
                if (candidates[i].reached && candidates[i].path)
                    candidates[i].informationGain = static_cast<double>(evaluations[i].gain);
        });
        planner->setProblemDefinition(pdef);
        planner->setup();
        result.status = planner->solve(ptc);
        result.times.tree = planner->getStageTimes().tree;
        result.times.improve = planner->getStageTimes().improvement;
        result.candidates = planner->getCandidates();
        result.selected = planner->getSelected();
        if (planner->getOutcome() == ERRT::Outcome::InvalidStart)
        {
            result.outcome = Outcome::InvalidStart;
            result.message = "the planner rejected the start state";
        }
    }
    else
    {
        auto planner = std::make_shared<og::RRTstar>(si);
        planner->setRange(parameters.range);
        planner->setProblemDefinition(pdef);
        planner->setup();
        const unsigned int iterations = parameters.iter;
        const og::RRTstar *p = planner.get();
        stage = ompl::time::now();
        result.status = planner->solve(ob::plannerOrTerminationCondition(
            ptc, ob::PlannerTerminationCondition([p, iterations] { return p->numIterations() >= iterations; })));
        result.times.tree = secondsSince(stage);
        stage = ompl::time::now();
        result.candidates.assign(goals.goals.size(), Candidate{});
        for (std::size_t i = 0; i < result.candidates.size(); ++i)
            result.candidates[i].goal = i;
        if (result.status == ob::PlannerStatus::EXACT_SOLUTION)
        {
            const auto solution = std::static_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
            const std::vector<std::size_t> reached = region->satisfiedGoals(solution->getStates().back());
            if (!reached.empty())
            {
                Candidate &c = result.candidates[reached.front()];
                c.reached = true;
                c.treePath = std::make_shared<og::PathGeometric>(*solution);
                c.treeCost = solution->length();
                c.path = interpolated(*solution, parameters.interpolationSpacing);
                c.length = c.path->length();
            }
        }
        result.times.improve = secondsSince(stage);
        evaluator.evaluate(result.candidates);
        result.selected = evaluator.getSelected();
        for (std::size_t i = 0; i < result.candidates.size(); ++i)
            if (result.candidates[i].reached)
                result.candidates[i].informationGain = static_cast<double>(evaluator.getEvaluations()[i].gain);
    }
    if (result.outcome != Outcome::InvalidStart)
    {
        if (evaluator.getEvaluations().size() != result.candidates.size())
            evaluator.evaluate(result.candidates);  // ERRT skips the evaluator when no goal was reached
        result.evaluations = evaluator.getEvaluations();
        result.nmpcSolves = evaluator.getSolveCount();
        result.times.gain = evaluator.getStageTimes().gain;
        result.times.nmpc = evaluator.getStageTimes().nmpc;
        result.times.select = evaluator.getStageTimes().selection;
        if (result.selected >= 0)
        {
            result.outcome = Outcome::Selected;
            result.status = ob::PlannerStatus::EXACT_SOLUTION;
            const Candidate &c = result.candidates[static_cast<std::size_t>(result.selected)];
            const StatePosition position(*space);
            for (const ob::State *s : c.path->getStates())
                result.path.push_back(position.position(s));
            std::ostringstream out;
            out << "selected goal " << c.goal << " (cost " << c.cost << ", length " << c.length << ", gain "
                << result.evaluations[static_cast<std::size_t>(result.selected)].gain << ")";
            result.message = out.str();
        }
        else
        {
            result.outcome = Outcome::NoCandidate;
            result.message = "no candidate: none of " + std::to_string(goals.goals.size()) +
                             " goals was reached with a path that sees unknown space";
        }
    }
    result.times.total = secondsSince(start);
    return result;
}

const char *errt::toString(ExplorationProblem::Outcome outcome)
{
    switch (outcome)
    {
        case ExplorationProblem::Outcome::Selected:
            return "selected";
        case ExplorationProblem::Outcome::ExplorationComplete:
            return "exploration_complete";
        case ExplorationProblem::Outcome::NoCandidate:
            return "no_candidate";
        case ExplorationProblem::Outcome::InvalidStart:
            return "invalid_start";
    }
    return "unknown";
}

errt::ExplorationProblem::Setup errt::ExplorationProblem::buildSetup(std::shared_ptr<const octomap::OcTree> tree,
                                                                     const Bounds &bounds, const Eigen::VectorXd &state,
                                                                     const Parameters &parameters)
{
    // The same checks and the same construction as solve(), stopping before the planner.
    const std::string error = parameters.validate();
    if (!error.empty())
        throw Exception("ExplorationProblem: " + error);
    if (!tree)
        throw Exception("ExplorationProblem: the map is null");
    if (!bounds.isValid())
        throw Exception("ExplorationProblem: the bounds are not finite or empty (max must exceed min on every axis)");
    if (state.size() != 8)
        throw Exception("ExplorationProblem: the measured state has " + std::to_string(state.size()) +
                        " entries; the UAV model needs 8 [p, v, roll, pitch]");
    if (!state.allFinite())
        throw Exception("ExplorationProblem: the measured state is not finite");
    const Eigen::Vector3d robot = state.head<3>();

    Setup setup;
    setup.parameters = parameters;
    setup.state = state;

    PlanningMap::Options mapOptions;
    mapOptions.resolution = parameters.gRes;
    mapOptions.robotRadius = parameters.robotRadius;
    mapOptions.unknownIsObstacle = true;
    setup.map = std::make_shared<const PlanningMap>(tree, bounds, mapOptions);

    auto space = std::make_shared<ob::RealVectorStateSpace>(3);
    ob::RealVectorBounds spaceBounds(3);
    for (unsigned int i = 0; i < 3; ++i)
    {
        spaceBounds.setLow(i, bounds.min[i]);
        spaceBounds.setHigh(i, bounds.max[i]);
    }
    space->setBounds(spaceBounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    setup.simpleSetup = std::make_shared<og::SimpleSetup>(si);
    // Seeded after the SimpleSetup (its path simplifier draws from OMPL's seed sequence): planners constructed next
    // draw the same samples for the same inputs.
    {
        const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(parameters.seed));
        ompl::msg::setLogLevel(level);
    }
    si->setStateValidityChecker(std::make_shared<OctoMapValidityChecker>(si, setup.map));
    si->setMotionValidator(std::make_shared<VoxelMotionValidator>(si, setup.map));
    si->setup();

    ob::ScopedState<ob::RealVectorStateSpace> startState(si);
    for (unsigned int i = 0; i < 3; ++i)
        startState[i] = robot[i];
    if (!si->isValid(startState.get()))
    {
        setup.outcome = Outcome::InvalidStart;
        std::ostringstream out;
        out << "the robot at (" << robot.x() << ", " << robot.y() << ", " << robot.z() << ") is not a valid state "
            << (!bounds.contains(robot) ? "(outside the bounds)" : "(in collision or in unknown space)");
        setup.message = out.str();
        return setup;
    }
    setup.simpleSetup->setStartState(startState);

    const auto lidar = std::make_shared<const LidarModel>(parameters.rS, parameters.thetaS, parameters.lS);
    setup.visibility = std::make_shared<const SensorVisibility>(setup.map, lidar);
    GoalGenerator::Options goalOptions;
    goalOptions.goalCount = parameters.nGoal;
    goalOptions.minRobotDistance = parameters.minGoalDistance;
    goalOptions.useLocalBox = parameters.localBox;
    goalOptions.localBoxHalfExtent = parameters.localBoxHalfExtent;
    setup.goals = GoalGenerator(setup.visibility, goalOptions).generate(robot, parameters.seed);
    setup.gain = std::make_shared<const InformationGain>(setup.visibility);
    if (setup.goals.status == GoalGenerator::Status::NoGoalExists || setup.goals.goals.empty())
    {
        setup.outcome = setup.goals.status == GoalGenerator::Status::NoGoalExists ? Outcome::ExplorationComplete
                                                                                  : Outcome::NoCandidate;
        setup.message = setup.goals.status == GoalGenerator::Status::NoGoalExists
                            ? "exploration complete: no free point of the map sees unknown space"
                            : "no goal: every viewpoint is closer to the robot than min_goal_distance";
        return setup;
    }
    setup.goalRegion = std::make_shared<MultiGoalRegion>(si);
    for (const Eigen::Vector3d &g : setup.goals.goals)
    {
        ob::ScopedState<ob::RealVectorStateSpace> s(si);
        for (unsigned int i = 0; i < 3; ++i)
            s[i] = g[i];
        setup.goalRegion->addGoal(s.get(), parameters.goalRadius);
    }
    setup.simpleSetup->setGoal(setup.goalRegion);

    NmpcOptions nmpcOptions;
    nmpcOptions.horizon = parameters.nP;
    nmpcOptions.inputWeights = parameters.qU;
    nmpcOptions.inputRateWeights = parameters.qDu;
    if (!solver_)
        solver_ = std::make_shared<NmpcSolver>(std::make_shared<const UavModel>(), nmpcOptions);
    else
        solver_->setOptions(nmpcOptions);
    ExplorationEvaluator::Options evaluatorOptions;
    evaluatorOptions.distanceWeight = parameters.kD;
    evaluatorOptions.gainWeight = parameters.kNu;
    evaluatorOptions.actuationWeight = parameters.kA;
    evaluatorOptions.pruning = parameters.pruning;
    setup.evaluator = std::make_shared<ExplorationEvaluator>(setup.gain, solver_, state, evaluatorOptions);
    setup.objective = std::make_shared<ExplorationObjective>(si, setup.gain, solver_, state, parameters.kD,
                                                             parameters.kNu, parameters.kA);
    setup.simpleSetup->setOptimizationObjective(setup.objective);
    setup.ready = true;
    return setup;
}
