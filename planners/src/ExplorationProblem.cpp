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
#include <errt/planners/SeededRealVectorSampler.h>
#include <errt/planners/TrajectoryImprover.h>
#include <errt/planners/FrontierSelector.h>
#include <errt/planners/NBVPlanner.h>
#include <errt/planners/SeededRRTstar.h>
#include <errt/planners/MultiGoalRegion.h>
#include <errt/sensor/LidarModel.h>
#include <errt/sensor/SensorVisibility.h>

#include "common/MessageText.h"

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
#include <optional>
#include <sstream>
#include <string>

using errt::detail::numberText;

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    /** Why no candidate was selected, by the evaluation states of the goals. */
    std::string noCandidateMessage(const std::vector<errt::ExplorationEvaluator::Evaluation> &evaluations)
    {
        using State = errt::ExplorationEvaluator::State;
        const auto count = [&](State state) {
            return std::count_if(evaluations.begin(), evaluations.end(),
                                 [state](const auto &e) { return e.state == state; });
        };
        const std::pair<State, const char *> causes[] = {{State::NoMotion, "path does not leave the start"},
                                                         {State::NoGain, "no unknown space in view"},
                                                         {State::Failed, "no converged NMPC solve"},
                                                         {State::Interrupted, "not evaluated (termination condition)"}};
        std::string why;
        for (const auto &[state, text] : causes)
            if (const auto n = count(state); n > 0)
                why += (why.empty() ? "" : "; ") + std::string(text) + ": " + std::to_string(n);
        const auto reached = static_cast<std::ptrdiff_t>(evaluations.size()) - count(State::NotReached);
        return "no candidate: " + std::to_string(reached) + " of " + std::to_string(evaluations.size()) +
               " goals reached" + (why.empty() ? "" : " (" + why + ")");
    }

    double secondsSince(const ompl::time::point &start)
    {
        return ompl::time::seconds(ompl::time::now() - start);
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

    /** The argument checks of solve() and buildSetup(). */
    void validate(const std::shared_ptr<const octomap::OcTree> &tree, const errt::Bounds &bounds,
                  const Eigen::VectorXd &state, const errt::ExplorationParameters &parameters)
    {
        const std::string error = parameters.validate();
        if (!error.empty())
            throw errt::Exception("ExplorationProblem: " + error);
        if (!tree)
            throw errt::Exception("ExplorationProblem: the map is null");
        if (parameters.gRes != 0.0 && errt::PlanningMap::poolFactor(parameters.gRes, tree->getResolution()) == 0)
        {
            std::ostringstream s;
            s << "ExplorationProblem: parameter 'g_res' is " << parameters.gRes
              << "; it must be 0 (the map's own resolution) or a positive integer multiple of the map's resolution "
              << tree->getResolution();
            throw errt::Exception(s.str());
        }
        if (!bounds.isValid())
            throw errt::Exception(
                "ExplorationProblem: the bounds are not finite or empty (max must exceed min on every axis)");
        if (state.size() != 8)
            throw errt::Exception("ExplorationProblem: the measured state has " + std::to_string(state.size()) +
                                  " entries; the UAV model needs 8 [p, v, roll, pitch]");
        if (!state.allFinite())
            throw errt::Exception("ExplorationProblem: the measured state is not finite");
    }

    /** What solve() and buildSetup() build alike for one call (see construct() and addEvaluation()). */
    struct Construction
    {
        bool ready{false};  ///< a valid start and at least one goal
        errt::ExplorationProblem::Outcome outcome{errt::ExplorationProblem::Outcome::NoCandidate};  ///< unless ready
        std::string message;                                                                        ///< unless ready
        std::shared_ptr<const errt::PlanningMap> map;
        std::shared_ptr<ob::RealVectorStateSpace> space;
        ob::SpaceInformationPtr si;
        std::shared_ptr<og::SimpleSetup> simpleSetup;  // only when asked for; start, goal and objective set on it
        std::optional<ob::ScopedState<ob::RealVectorStateSpace>> start;
        bool validStart{false};
        std::shared_ptr<const errt::SensorVisibility> visibility;  // null unless validStart
        std::shared_ptr<const errt::InformationGain> gain;         // null unless validStart
        errt::GoalGenerator::Result goals;
        // addEvaluation():
        std::shared_ptr<errt::MultiGoalRegion> region;
        std::shared_ptr<errt::ExplorationEvaluator> evaluator;
        std::shared_ptr<errt::ExplorationObjective> objective;
    };

    /**
     * Check the arguments, then build the snapshot at g_res, the space information over the bounds, the start, the
     * sensor visibility, the goals and the information gain. The space's state samplers are seeded with the call's
     * seed (errt::SeededRealVectorSampler), the planners with setLocalSeed(): no process-wide RNG state is touched.
     */
    Construction construct(const std::shared_ptr<const octomap::OcTree> &tree, const errt::Bounds &bounds,
                           const Eigen::VectorXd &state, const errt::ExplorationParameters &parameters,
                           bool withSimpleSetup)
    {
        using errt::ExplorationProblem;
        validate(tree, bounds, state, parameters);
        const Eigen::Vector3d robot = state.head<3>();
        Construction c;

        errt::PlanningMap::Options mapOptions;
        mapOptions.resolution = parameters.gRes;
        mapOptions.robotRadius = parameters.robotRadius;
        mapOptions.unknownIsObstacle = true;
        c.map = std::make_shared<const errt::PlanningMap>(tree, bounds, mapOptions);

        c.space = std::make_shared<ob::RealVectorStateSpace>(3);
        ob::RealVectorBounds spaceBounds(3);
        for (unsigned int i = 0; i < 3; ++i)
        {
            spaceBounds.setLow(i, bounds.min[i]);
            spaceBounds.setHigh(i, bounds.max[i]);
        }
        c.space->setBounds(spaceBounds);
        c.si = std::make_shared<ob::SpaceInformation>(c.space);
        if (withSimpleSetup)
            c.simpleSetup = std::make_shared<og::SimpleSetup>(c.si);

        // The call's own seed for the state samplers (no process-wide seeding: concurrent calls stay reproducible).
        const auto seed = static_cast<std::uint_fast32_t>(parameters.seed);
        errt::SeededRealVectorSampler::seedSpace(c.space, seed);

        c.si->setStateValidityChecker(std::make_shared<errt::OctoMapValidityChecker>(c.si, c.map));
        c.si->setMotionValidator(std::make_shared<errt::VoxelMotionValidator>(c.si, c.map));
        c.si->setup();

        c.start.emplace(c.si);
        for (unsigned int i = 0; i < 3; ++i)
            (*c.start)[i] = robot[i];
        if (!c.si->isValid(c.start->get()))
        {
            c.outcome = ExplorationProblem::Outcome::InvalidStart;
            std::ostringstream out;
            out << "the robot at (" << robot.x() << ", " << robot.y() << ", " << robot.z() << ") is "
                << (!bounds.contains(robot)                              ? "outside the bounds"
                    : c.map->stateAt(robot) == errt::VoxelState::Unknown ? "in unknown space"
                    : c.map->stateAt(robot) == errt::VoxelState::Occupied
                        ? "in an occupied voxel"
                        : "in collision (robot radius " + numberText(parameters.robotRadius) + " m)");
            c.message = out.str();
            return c;
        }
        c.validStart = true;
        if (c.simpleSetup)
            c.simpleSetup->setStartState(*c.start);

        const auto lidar = std::make_shared<const errt::LidarModel>(parameters.rS, parameters.thetaS, parameters.lS);
        c.visibility = std::make_shared<const errt::SensorVisibility>(c.map, lidar);
        errt::GoalGenerator::Options goalOptions;
        goalOptions.goalCount = parameters.nGoal;
        goalOptions.minRobotDistance = parameters.minGoalDistance;
        goalOptions.useLocalBox = parameters.localBox;
        goalOptions.localBoxHalfExtent = parameters.localBoxHalfExtent;
        c.goals = errt::GoalGenerator(c.visibility, goalOptions).generate(robot, parameters.seed);
        c.gain = std::make_shared<const errt::InformationGain>(c.visibility);
        if (c.goals.status == errt::GoalGenerator::Status::NoGoalExists)
        {
            c.outcome = ExplorationProblem::Outcome::ExplorationComplete;
            c.message = "exploration complete: no free point of the map sees unknown space";
            return c;
        }
        if (c.goals.goals.empty())
        {
            c.outcome = ExplorationProblem::Outcome::NoCandidate;
            c.message = "no goal: every viewpoint is closer to the robot than min_goal_distance";
            return c;
        }
        c.ready = true;
        return c;
    }

    /**
     * For a ready construction: the MultiGoalRegion of the goals, the NMPC options on @p solver (created on first
     * use), the ExplorationEvaluator and the ExplorationObjective (K_d, K_nu, K_a) sharing that solver; set on the
     * SimpleSetup when there is one.
     */
    void addEvaluation(Construction &c, const Eigen::VectorXd &state, const errt::ExplorationParameters &parameters,
                       errt::NmpcSolverPtr &solver)
    {
        c.region = std::make_shared<errt::MultiGoalRegion>(c.si);
        for (const Eigen::Vector3d &g : c.goals.goals)
        {
            ob::ScopedState<ob::RealVectorStateSpace> s(c.si);
            for (unsigned int i = 0; i < 3; ++i)
                s[i] = g[i];
            c.region->addGoal(s.get(), parameters.goalRadius);
        }

        errt::NmpcOptions nmpcOptions;
        nmpcOptions.horizon = parameters.nP;
        nmpcOptions.inputWeights = parameters.qU;
        nmpcOptions.inputRateWeights = parameters.qDu;
        // A new solver on a new thread (a solver stays on the thread that made it), e.g. in a host's thread pool.
        if (!solver || !solver->isOnItsThread())
            solver = std::make_shared<errt::NmpcSolver>(std::make_shared<const errt::UavModel>(), nmpcOptions);
        else
            solver->setOptions(nmpcOptions);
        errt::ExplorationEvaluator::Options evaluatorOptions;
        evaluatorOptions.distanceWeight = parameters.kD;
        evaluatorOptions.gainWeight = parameters.kNu;
        evaluatorOptions.actuationWeight = parameters.kA;
        evaluatorOptions.pruning = parameters.pruning;
        c.evaluator = std::make_shared<errt::ExplorationEvaluator>(c.gain, solver, state, evaluatorOptions);
        // The tree runs on K_d * length; the evaluator's totals are this objective's path-level totals.
        c.objective = std::make_shared<errt::ExplorationObjective>(c.si, c.gain, solver, state, parameters.kD,
                                                                   parameters.kNu, parameters.kA);
        if (c.simpleSetup)
        {
            c.simpleSetup->setGoal(c.region);
            c.simpleSetup->setOptimizationObjective(c.objective);
        }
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
    Result result;
    result.status = ob::PlannerStatus::UNKNOWN;

    // Goals stage: one snapshot, one visibility index, the goals.
    ompl::time::point stage = ompl::time::now();
    Construction built = construct(tree, bounds, state, parameters, false);
    const Eigen::Vector3d robot = state.head<3>();
    const ob::SpaceInformationPtr &si = built.si;
    const ob::ScopedState<ob::RealVectorStateSpace> &startState = *built.start;
    if (built.validStart)
    {
        result.goalStatus = built.goals.status;
        result.goalFallback = built.goals.usedFallback;
        result.goals = built.goals.goals;
    }
    result.times.goals = secondsSince(stage);
    if (!built.ready)
    {
        result.outcome = built.outcome;
        result.status = built.validStart ? ob::PlannerStatus::INVALID_GOAL : ob::PlannerStatus::INVALID_START;
        result.message = built.message;
        result.times.total = secondsSince(start);
        return result;
    }
    const std::shared_ptr<const SensorVisibility> &visibility = built.visibility;
    const GoalGenerator::Result &goals = built.goals;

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
            options.seed = parameters.seed;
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

    addEvaluation(built, state, parameters, solver_);
    const std::shared_ptr<MultiGoalRegion> &region = built.region;
    ExplorationEvaluator &evaluator = *built.evaluator;
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->addStartState(startState);
    pdef->setGoal(region);
    pdef->setOptimizationObjective(built.objective);

    if (parameters.planner == Planner::ERRT)
    {
        auto planner = std::make_shared<ERRT>(si);
        planner->setLocalSeed(static_cast<std::uint_fast32_t>(parameters.seed));
        planner->setExplorationParameters(parameters);
        // The evaluator checks the termination condition between its NMPC rounds (and fills the candidates' gains).
        planner->setTerminableEvaluator(
            [&evaluator](std::vector<Candidate> &candidates, const ob::PlannerTerminationCondition &condition) {
                evaluator.evaluate(candidates, condition);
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
        auto planner = std::make_shared<SeededRRTstar>(si, static_cast<std::uint_fast32_t>(parameters.seed));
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
                // The improver's interpolation, so that both planners' candidates are sampled alike.
                c.path = std::make_shared<og::PathGeometric>(
                    errt::TrajectoryImprover(si, parameters.interpolationSpacing)
                        .interpolate({solution->getStates().begin(), solution->getStates().end()}));
                c.length = c.path->length();
            }
        }
        result.times.improve = secondsSince(stage);
        evaluator.evaluate(result.candidates, ptc);
        result.selected = evaluator.getSelected();
        for (std::size_t i = 0; i < result.candidates.size(); ++i)
            if (evaluator.getEvaluations()[i].gainComputed)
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
            const StatePosition position(*built.space);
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
            // As ERRT reports it: a tree path that reached a goal but was excluded is not a solution.
            if (result.status == ob::PlannerStatus::EXACT_SOLUTION)
                result.status = ob::PlannerStatus::TIMEOUT;
            result.message = noCandidateMessage(result.evaluations);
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
    Construction c = construct(tree, bounds, state, parameters, true);
    if (c.ready)
        addEvaluation(c, state, parameters, solver_);
    Setup setup;
    setup.ready = c.ready;
    setup.outcome = c.outcome;
    setup.message = c.message;
    setup.parameters = parameters;
    setup.state = state;
    setup.simpleSetup = c.simpleSetup;
    setup.map = c.map;
    setup.visibility = c.visibility;
    setup.gain = c.gain;
    setup.goalRegion = c.region;
    setup.objective = c.objective;
    setup.evaluator = c.evaluator;
    setup.goals = c.goals;
    return setup;
}
