// ExplorationObjective (the combined MultiOptimizationObjective), ERRT's objective-driven evaluation and its
// termination, and the goal-sampling parameters of ExplorationProblem, on the paper cave.

#include "PlannerTestSetup.h"

#include "OmplLogCapture.h"

#include <errt/Exception.h>
#include <errt/exploration/GoalGenerator.h>
#include <errt/exploration/InformationGain.h>
#include <errt/map/OctoMapValidityChecker.h>
#include <errt/map/PlanningMap.h>
#include <errt/map/VoxelMotionValidator.h>
#include <errt/nmpc/NmpcSolver.h>
#include <errt/nmpc/UavModel.h>
#include <errt/objectives/ExplorationObjective.h>
#include <errt/planners/ERRT.h>
#include <errt/planners/ExplorationEvaluator.h>
#include <errt/planners/ExplorationProblem.h>
#include <errt/planners/MultiGoalRegion.h>
#include <errt/planners/SeededRealVectorSampler.h>
#include <errt/sensor/LidarModel.h>
#include <errt/sensor/SensorVisibility.h>
#include <errt/world/CaveGenerator.h>
#include <errt/world/World.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <octomap/OcTree.h>

#include <gtest/gtest.h>

#include <type_traits>
#include <utility>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace ob = ompl::base;

namespace
{
    using Cave = errt::test::PaperCave;
    using errt::test::testParameters;

    /** The pieces ExplorationProblem builds (defaults: octree resolution, robot radius 0.4, default lidar). */
    struct CaveSetup
    {
        std::shared_ptr<const errt::PlanningMap> map;
        std::shared_ptr<const errt::SensorVisibility> visibility;
        std::shared_ptr<const errt::InformationGain> gain;
        errt::NmpcSolverPtr solver;
        ob::SpaceInformationPtr si;

        CaveSetup(const Cave &cave, unsigned int horizon)
        {
            const errt::test::Scene scene = errt::test::makeScene(cave.known, cave.world->bounds());
            map = scene.map;
            visibility = scene.visibility;
            si = scene.si;
            gain = std::make_shared<const errt::InformationGain>(visibility);
            errt::NmpcOptions n;
            n.horizon = horizon;
            solver = std::make_shared<errt::NmpcSolver>(std::make_shared<const errt::UavModel>(), n);
        }

        /** An ERRT planner of 1000 iterations and range 1.5 on @p pdef, set up. */
        std::shared_ptr<errt::ERRT> planner(const ob::ProblemDefinitionPtr &pdef) const
        {
            auto p = std::make_shared<errt::ERRT>(si);
            p->setIterations(1000);
            p->setRange(1.5);
            p->setProblemDefinition(pdef);
            p->setup();
            return p;
        }

        /** A problem from the cave's start toward 20 generated goals, with @p objective. */
        ob::ProblemDefinitionPtr problem(const Cave &cave, const ob::OptimizationObjectivePtr &objective) const
        {
            auto pdef = std::make_shared<ob::ProblemDefinition>(si);
            ob::ScopedState<ob::RealVectorStateSpace> s(si);
            for (unsigned int i = 0; i < 3; ++i)
                s[i] = cave.start[i];
            pdef->addStartState(s);
            errt::GoalGenerator::Options g;
            g.goalCount = 20;
            const auto goals = errt::GoalGenerator(visibility, g).generate(cave.start, 3);
            auto region = std::make_shared<errt::MultiGoalRegion>(si);
            for (const Eigen::Vector3d &p : goals.goals)
            {
                for (unsigned int i = 0; i < 3; ++i)
                    s[i] = p[i];
                region->addGoal(s.get(), 0.5);
            }
            pdef->setGoal(region);
            pdef->setOptimizationObjective(objective);
            return pdef;
        }
    };
}  // namespace

/** Whether T has a callable setObjectiveWeight(unsigned, double). */
template <typename T, typename = void>
struct HasWeightSetter : std::false_type
{
};
template <typename T>
struct HasWeightSetter<T, std::void_t<decltype(std::declval<T &>().setObjectiveWeight(0u, 1.0))>> : std::true_type
{
};
// The weights are fixed at construction: the base's setter left the gain component's K_nu behind.
static_assert(HasWeightSetter<ompl::base::MultiOptimizationObjective>::value, "the detection works");
static_assert(!HasWeightSetter<errt::ExplorationObjective>::value, "ExplorationObjective's weights are fixed");

TEST(ExplorationObjective, IsAMultiObjectiveWhoseTreeCostIsTheWeightedLength)
{
    const Cave cave(1);
    CaveSetup setup(cave, 20);
    const Eigen::VectorXd x0 = errt::ExplorationProblem::uavState(cave.start);
    const errt::ExplorationObjective objective(setup.si, setup.gain, setup.solver, x0, 2.0, 0.5, 3.0);
    const ob::MultiOptimizationObjective &multi = objective;  // is-a
    ASSERT_EQ(multi.getObjectiveCount(), 3u);
    EXPECT_EQ(objective.getDistanceWeight(), 2.0);
    EXPECT_EQ(objective.getGainWeight(), 0.5);
    EXPECT_EQ(objective.getActuationWeight(), 3.0);
    EXPECT_TRUE(multi.isLocked());
    ob::ScopedState<ob::RealVectorStateSpace> a(setup.si), b(setup.si);
    for (unsigned int i = 0; i < 3; ++i)
        a[i] = b[i] = cave.start[i];
    b[0] += 1.5;
    EXPECT_DOUBLE_EQ(objective.motionCost(a.get(), b.get()).value(), 3.0);  // K_d * 1.5, gain and J_a add 0
    EXPECT_EQ(objective.stateCost(a.get()).value(), 0.0);
    EXPECT_FALSE(objective.isSatisfied(ob::Cost(-1e300)));  // no tree cost ends the tree early
    EXPECT_THROW(errt::ExplorationObjective(setup.si, setup.gain, setup.solver, x0, -1.0), errt::Exception);
    // Above kMaxWeight (1e6): K_d = K_nu = 1e308 made the bound inf - inf = NaN.
    EXPECT_THROW(errt::ExplorationObjective(setup.si, setup.gain, setup.solver, x0, 1e308, 1.0), errt::Exception);
    EXPECT_THROW(errt::ExplorationObjective(setup.si, setup.gain, setup.solver, x0, 1.0, 2e6), errt::Exception);
    EXPECT_THROW(errt::ExplorationObjective(setup.si, setup.gain, setup.solver, x0, 1.0, 1.0, 2e6), errt::Exception);
    EXPECT_NO_THROW(errt::ExplorationObjective(setup.si, setup.gain, setup.solver, x0, 1e6, 1e6, 1e6));
    EXPECT_THROW(errt::ExplorationObjective(setup.si, nullptr, setup.solver, x0), errt::Exception);
}

TEST(ExplorationObjective, PathLevelTotalEqualsTheEvaluatorsTotalOnARealPlan)
{
    const Cave cave(1);
    errt::ExplorationProblem problem;
    const auto params = testParameters(3);
    const Eigen::VectorXd x0 = errt::ExplorationProblem::uavState(cave.start);
    const auto r = problem.solve(cave.known, cave.world->bounds(), x0, params);
    ASSERT_EQ(r.outcome, errt::ExplorationProblem::Outcome::Selected) << r.message;
    CaveSetup setup(cave, params.nP);
    const errt::ExplorationObjective objective(setup.si, setup.gain, setup.solver, x0, params.kD, params.kNu,
                                               params.kA);
    std::size_t compared = 0;
    for (std::size_t i = 0; i < r.candidates.size(); ++i)
    {
        const auto &e = r.evaluations[i];
        if (!e.solved())
            continue;
        const errt::ExplorationObjective::Terms t = objective.evaluatePath(*r.candidates[i].path);
        EXPECT_EQ(t.gain, e.gain) << i;
        EXPECT_EQ(t.length, e.length) << i;
        EXPECT_EQ(t.lowerBound(), e.lowerBound) << i;
        EXPECT_DOUBLE_EQ(t.actuation, e.actuation) << i;
        EXPECT_DOUBLE_EQ(t.total, e.total) << i;
        EXPECT_EQ(r.candidates[i].informationGain, static_cast<double>(e.gain)) << i;
        ++compared;
    }
    EXPECT_GE(compared, 1u);
    const auto &selected = r.candidates[static_cast<std::size_t>(r.selected)];
    EXPECT_DOUBLE_EQ(objective.pathTotal(*selected.path).value(), selected.cost);
}

TEST(ExplorationObjective, ERRTSelectsByTheObjectiveAsTheEvaluatorDoesAndReportsTheTotal)
{
    const Cave cave(1);
    CaveSetup setup(cave, 20);
    const Eigen::VectorXd x0 = errt::ExplorationProblem::uavState(cave.start);
    auto objective = std::make_shared<errt::ExplorationObjective>(setup.si, setup.gain, setup.solver, x0, 1.0, 0.5);
    ompl::RNG::setSeed(21);
    const ob::ProblemDefinitionPtr pdef = setup.problem(cave, objective);
    const auto planner = setup.planner(pdef);
    {
        // The planner's own K_nu (1) is not the objective's (0.5): solve() says which ranks the candidates.
        errt::test::OmplLogCapture capture;
        ASSERT_EQ(planner->ob::Planner::solve(60.0), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_NE(capture.text().find("weights (K_d 1, K_nu 0.5, K_a 1) rank the candidates; the planner's "
                                      "parameters say K_d 1, K_nu 1, K_a 1"),
                  std::string::npos)
            << capture.text();
    }
    EXPECT_FALSE(planner->wasInterrupted());
    const int selected = planner->getSelected();
    ASSERT_GE(selected, 0);

    // The same candidates through ExplorationEvaluator (pruned) select the same one with the same total.
    errt::ExplorationEvaluator::Options o;
    o.gainWeight = 0.5;
    errt::ExplorationEvaluator evaluator(setup.gain, setup.solver, x0, o);
    std::vector<errt::Candidate> again = planner->getCandidates();
    evaluator.evaluate(again);
    EXPECT_EQ(evaluator.getSelected(), selected);
    const auto &best = planner->getCandidates()[static_cast<std::size_t>(selected)];
    EXPECT_DOUBLE_EQ(best.cost, evaluator.getEvaluations()[static_cast<std::size_t>(selected)].total);
    EXPECT_EQ(best.informationGain,
              static_cast<double>(evaluator.getEvaluations()[static_cast<std::size_t>(selected)].gain));

    // The reported solution carries the path-level total; the progress properties report it and the gain.
    const std::vector<ob::PlannerSolution> solutions = pdef->getSolutions();
    ASSERT_EQ(solutions.size(), 1u);
    EXPECT_TRUE(solutions[0].optimized_ == false);  // a -infinity threshold is never satisfied
    EXPECT_DOUBLE_EQ(solutions[0].cost_.value(), best.cost);
    // The properties print 10 significant digits.
    EXPECT_NEAR(std::stod(planner->getPlannerProgressProperties().at("best cost REAL")()), best.cost,
                1e-8 * std::max(1.0, std::abs(best.cost)));
    EXPECT_EQ(std::stod(planner->getPlannerProgressProperties().at("information gain REAL")()), best.informationGain);
    EXPECT_GT(best.informationGain, 0.0);

    // With the planner's K_nu set to the objective's, nothing to warn about.
    ASSERT_TRUE(planner->params().setParam("K_nu", "0.5"));
    planner->clear();
    pdef->clearSolutionPaths();
    errt::test::OmplLogCapture capture;
    planner->ob::Planner::solve(60.0);
    EXPECT_EQ(capture.text().find("rank the candidates"), std::string::npos) << capture.text();
}

TEST(ExplorationObjective, ERRTNeverSelectsAPathThatDoesNotLeaveTheStart)
{
    // ERRT's own evaluation (no evaluator), from a start that sees unknown space (the first generated goal, as after
    // reaching it), with one goal centred on that start besides the others. That goal's improved path does not leave
    // the start (no length, about no actuation, total -K_nu nu): without the exclusion it wins here (goal 19, cost
    // -0.1, length 0). It is excluded as ExplorationEvaluator excludes it (no_motion); the choice is among the paths
    // that move.
    const Cave cave(1);
    CaveSetup setup(cave, 20);
    errt::GoalGenerator::Options g;
    g.goalCount = 20;
    const std::vector<Eigen::Vector3d> goals = errt::GoalGenerator(setup.visibility, g).generate(cave.start, 3).goals;
    ASSERT_GE(goals.size(), 10u);
    const Eigen::Vector3d start = goals.front();
    ASSERT_GT(setup.gain->gain(std::vector<Eigen::Vector3d>{start}), 0u);
    const Eigen::VectorXd x0 = errt::ExplorationProblem::uavState(start);
    // A small K_nu: the paths that move see more than the start does, but not enough to pay for their length.
    const double kNu = 0.05;
    auto objective = std::make_shared<errt::ExplorationObjective>(setup.si, setup.gain, setup.solver, x0, 1.0, kNu);
    auto pdef = std::make_shared<ob::ProblemDefinition>(setup.si);
    ob::ScopedState<ob::RealVectorStateSpace> s(setup.si);
    const auto set = [&s](const Eigen::Vector3d &p) {
        for (unsigned int i = 0; i < 3; ++i)
            s[i] = p[i];
        return s.get();
    };
    pdef->addStartState(set(start));
    auto region = std::make_shared<errt::MultiGoalRegion>(setup.si);
    for (std::size_t k = 1; k < goals.size(); ++k)
        region->addGoal(set(goals[k]), 0.5);
    const std::size_t atStart = region->getGoalCount();
    region->addGoal(set(start), 0.5);
    pdef->setGoal(region);
    pdef->setOptimizationObjective(objective);
    errt::SeededRealVectorSampler::seedSpace(setup.si->getStateSpace(), 21);
    const auto planner = setup.planner(pdef);
    planner->setLocalSeed(21);
    ASSERT_EQ(planner->ob::Planner::solve(60.0), ob::PlannerStatus::EXACT_SOLUTION);
    const auto &candidates = planner->getCandidates();
    ASSERT_EQ(candidates.size(), atStart + 1u);
    const errt::Candidate &stay = candidates[atStart];
    ASSERT_TRUE(stay.reached);
    ASSERT_TRUE(stay.path);
    EXPECT_FALSE(errt::Candidate::moves(*stay.path));
    EXPECT_TRUE(std::isnan(stay.cost));
    const int selected = planner->getSelected();
    ASSERT_GE(selected, 0);
    EXPECT_NE(selected, static_cast<int>(atStart));
    EXPECT_TRUE(errt::Candidate::moves(*candidates[static_cast<std::size_t>(selected)].path));

    // ExplorationEvaluator (the twin rule) on the same candidates: the same choice, and no_motion for that one.
    errt::ExplorationEvaluator::Options o;
    o.gainWeight = kNu;
    errt::ExplorationEvaluator evaluator(setup.gain, setup.solver, x0, o);
    std::vector<errt::Candidate> again = candidates;
    evaluator.evaluate(again);
    EXPECT_EQ(evaluator.getSelected(), selected);
    EXPECT_EQ(evaluator.getEvaluations()[atStart].state, errt::ExplorationEvaluator::State::NoMotion);
}

TEST(ExplorationObjective, TightBudgetStopsTheNmpcStageBetweenCandidates)
{
    const Cave cave(1);
    CaveSetup setup(cave, 20);
    const Eigen::VectorXd x0 = errt::ExplorationProblem::uavState(cave.start);
    // K_nu small: the lower bounds prune little, so an unbounded evaluation would solve many NMPCs.
    auto objective = std::make_shared<errt::ExplorationObjective>(setup.si, setup.gain, setup.solver, x0, 1.0, 0.01);
    ompl::RNG::setSeed(22);
    const ob::ProblemDefinitionPtr pdef = setup.problem(cave, objective);
    const auto planner = setup.planner(pdef);
    const errt::ERRT *p = planner.get();
    // Fires when the tree is done: one candidate is improved and solved, no other.
    const ob::PlannerTerminationCondition ptc([p] { return p->numIterations() >= 1000; });
    const ompl::time::point start = ompl::time::now();
    ASSERT_EQ(planner->solve(ptc), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_LT(ompl::time::seconds(ompl::time::now() - start), 30.0);  // generous
    EXPECT_TRUE(planner->wasInterrupted());
    std::size_t finite = 0, reached = 0;
    for (const auto &c : planner->getCandidates())
    {
        reached += c.reached ? 1 : 0;
        finite += std::isfinite(c.cost) ? 1 : 0;
    }
    EXPECT_GT(reached, 1u);
    EXPECT_EQ(finite, 1u);
    EXPECT_TRUE(std::isfinite(planner->getCandidates()[static_cast<std::size_t>(planner->getSelected())].cost));

    // A wall-clock budget ends a call whose tree alone would take hours; at least one candidate is evaluated.
    planner->clear();
    planner->setIterations(100000000);
    const ompl::time::point t0 = ompl::time::now();
    const ob::PlannerStatus status = planner->ob::Planner::solve(0.5);
    EXPECT_LT(ompl::time::seconds(ompl::time::now() - t0), 30.0);  // generous
    ASSERT_GT(planner->getGoalsReached(), 0u);  // 0.5 s of tree reaches goals of the cave (1000 iterations do)
    EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(planner->getOutcome(), errt::ERRT::Outcome::Selected);
}

TEST(ExplorationObjective, ERRTHonoursItsPruningParameterAndKeepsPrunedCandidatesPrunedWhenInterrupted)
{
    const Cave cave(1);
    CaveSetup setup(cave, 20);
    errt::SeededRealVectorSampler::seedSpace(setup.si->getStateSpace(), 31);
    const Eigen::VectorXd x0 = errt::ExplorationProblem::uavState(cave.start);
    auto objective = std::make_shared<errt::ExplorationObjective>(setup.si, setup.gain, setup.solver, x0, 1.0, 3.0);
    const ob::ProblemDefinitionPtr pdef = setup.problem(cave, objective);
    const auto planner = setup.planner(pdef);
    planner->setLocalSeed(31);
    const auto lowerBound = [](const errt::Candidate &c) {
        return c.length - 3.0 * c.informationGain;
    };  // K_d 1, K_nu 3
    const auto resolve = [&](const ob::PlannerTerminationCondition &ptc) {
        planner->clear();
        pdef->clearSolutionPaths();
        return planner->solve(ptc);
    };
    std::size_t checks = 0;
    ASSERT_EQ(resolve(ob::PlannerTerminationCondition([&checks] {
                  ++checks;
                  return false;
              })),
              ob::PlannerStatus::EXACT_SOLUTION);
    const std::vector<errt::Candidate> full = planner->getCandidates();
    const int prunedSelected = planner->getSelected();
    ASSERT_GE(prunedSelected, 0);
    std::size_t withGain = 0, pruned = 0, solvedFull = 0;
    for (const auto &c : full)
    {
        withGain += c.reached && c.informationGain > 0.0 ? 1 : 0;
        pruned += std::isinf(c.cost) ? 1 : 0;
        solvedFull += std::isfinite(c.cost) ? 1 : 0;
    }
    ASSERT_GT(pruned, 0u) << "nothing pruned on this map: the checks below would check nothing";
    ASSERT_GE(solvedFull, 4u);

    // pruning = 0: every candidate with gain is solved; the selection is the same.
    ASSERT_TRUE(planner->params().setParam("pruning", "0"));
    ASSERT_EQ(resolve(ob::plannerNonTerminatingCondition()), ob::PlannerStatus::EXACT_SOLUTION);
    std::size_t solved = 0;
    for (const auto &c : planner->getCandidates())
        solved += std::isfinite(c.cost) ? 1 : 0;
    EXPECT_EQ(solved, withGain);
    const int fullSelected = planner->getSelected();
    // Pruning changes how many candidates are solved, never which one wins, nor its total.
    EXPECT_EQ(fullSelected, prunedSelected);
    ASSERT_GE(fullSelected, 0);
    EXPECT_EQ(planner->getCandidates()[static_cast<std::size_t>(fullSelected)].cost,
              full[static_cast<std::size_t>(prunedSelected)].cost);
    ASSERT_TRUE(planner->params().setParam("pruning", "1"));

    // Fired in the NMPC stage, after two solves (the condition is asked before each solve after the first one, so
    // the NMPC stage asked the last solvedFull - 1 of the checks): the unsolved candidates that could still win are
    // interrupted, the ones whose bound exceeds the best total stay pruned (+infinity, not interrupted).
    std::size_t count = 0;
    const std::size_t fireAt = checks - (solvedFull - 1) + 2;
    ASSERT_EQ(resolve(ob::PlannerTerminationCondition([&count, fireAt] { return ++count >= fireAt; })),
              ob::PlannerStatus::EXACT_SOLUTION);
    const auto &cut = planner->getCandidates();
    ASSERT_EQ(cut.size(), full.size());
    const double best = cut[static_cast<std::size_t>(planner->getSelected())].cost;
    std::size_t interrupted = 0, stillPruned = 0;
    for (std::size_t i = 0; i < cut.size(); ++i)
    {
        EXPECT_EQ(cut[i].length, full[i].length) << "candidate " << i << ": not the same tree";
        if (cut[i].interrupted)
        {
            ++interrupted;
            EXPECT_LE(lowerBound(cut[i]), best) << "candidate " << i << " could not win, yet is interrupted";
        }
        if (std::isinf(cut[i].cost))
        {
            ++stillPruned;
            EXPECT_GT(lowerBound(cut[i]), best) << "candidate " << i;
        }
    }
    std::size_t solvedCut = 0;
    for (const auto &c : cut)
        solvedCut += std::isfinite(c.cost) ? 1 : 0;
    EXPECT_EQ(solvedCut, 2u);
    EXPECT_GE(interrupted, 1u);
    EXPECT_GE(stillPruned, 1u);
    EXPECT_TRUE(planner->wasInterrupted());
}

TEST(ExplorationProblem, LocalBoxAndMinimumGoalDistanceShapeTheGoals)
{
    const Cave cave(1);
    errt::ExplorationProblem problem;
    const Eigen::VectorXd x0 = errt::ExplorationProblem::uavState(cave.start);
    auto p = testParameters(4);
    p.iter = 50;
    p.minGoalDistance = 3.0;
    auto r = problem.solve(cave.known, cave.world->bounds(), x0, p);
    ASSERT_FALSE(r.goals.empty()) << r.message;
    for (const Eigen::Vector3d &g : r.goals)
        EXPECT_GE((g - cave.start).norm(), 3.0);
    EXPECT_FALSE(r.goalFallback);

    p.localBox = true;
    p.localBoxHalfExtent = Eigen::Vector3d(4.0, 4.0, 4.0);
    r = problem.solve(cave.known, cave.world->bounds(), x0, p);
    ASSERT_FALSE(r.goals.empty()) << r.message;
    EXPECT_FALSE(r.goalFallback);
    for (const Eigen::Vector3d &g : r.goals)
        EXPECT_LE(((g - cave.start).cwiseAbs() - p.localBoxHalfExtent).maxCoeff(), 1e-9) << g.transpose();

    // No point of a 4 m box is 8 m from the robot: the whole map is sampled.
    p.minGoalDistance = 8.0;
    r = problem.solve(cave.known, cave.world->bounds(), x0, p);
    EXPECT_TRUE(r.goalFallback);
    ASSERT_FALSE(r.goals.empty()) << r.message;
    bool outsideTheBox = false;
    for (const Eigen::Vector3d &g : r.goals)
    {
        EXPECT_GE((g - cave.start).norm(), 8.0);
        outsideTheBox = outsideTheBox || ((g - cave.start).cwiseAbs() - p.localBoxHalfExtent).maxCoeff() > 1e-9;
    }
    EXPECT_TRUE(outsideTheBox) << "the goals of the whole map lie outside the local box";

    p.minGoalDistance = -1.0;
    try
    {
        problem.solve(cave.known, cave.world->bounds(), x0, p);
        ADD_FAILURE() << "min_goal_distance = -1 accepted";
    }
    catch (const errt::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("'min_goal_distance'"), std::string::npos) << e.what();
    }
}

TEST(ExplorationObjective, SolvesThatDoNotConvergeStillLetTheConditionStopTheNmpcStage)
{
    // One Ipopt iteration: no solve converges. ERRT's own evaluation consulted its condition only after a converged
    // solve, so it then solved every candidate however long that took. It now counts attempted solves (as
    // ExplorationEvaluator does). A first call counts the checks; the second fires at the last one, which is before
    // the last candidate's solve: that candidate is improved but interrupted.
    const Cave cave(1);
    CaveSetup setup(cave, 20);
    errt::NmpcOptions one = setup.solver->getOptions();
    one.maxIterations = 1;
    const auto failing = std::make_shared<errt::NmpcSolver>(std::make_shared<const errt::UavModel>(), one);
    const Eigen::VectorXd x0 = errt::ExplorationProblem::uavState(cave.start);
    auto objective = std::make_shared<errt::ExplorationObjective>(setup.si, setup.gain, failing, x0, 1.0, 1.0);
    errt::SeededRealVectorSampler::seedSpace(setup.si->getStateSpace(), 31);
    const ob::ProblemDefinitionPtr pdef = setup.problem(cave, objective);
    const auto planner = setup.planner(pdef);
    planner->setLocalSeed(31);
    std::size_t checks = 0;
    planner->solve(ob::PlannerTerminationCondition([&checks] {
        ++checks;
        return false;
    }));
    std::size_t attempted = 0;
    for (const errt::Candidate &c : planner->getCandidates())
    {
        EXPECT_FALSE(c.interrupted);
        EXPECT_FALSE(std::isfinite(c.cost));
        attempted += c.path && c.informationGain > 0.0 ? 1 : 0;
    }
    ASSERT_GE(attempted, 3u);
    EXPECT_EQ(planner->getSelected(), -1);

    planner->clear();
    pdef->clearSolutionPaths();
    std::size_t count = 0;
    planner->solve(ob::PlannerTerminationCondition([&count, checks] { return ++count >= checks; }));
    std::size_t improvedButInterrupted = 0;
    for (const errt::Candidate &c : planner->getCandidates())
        improvedButInterrupted += c.path && c.interrupted ? 1 : 0;
    EXPECT_EQ(improvedButInterrupted, 1u);
    EXPECT_TRUE(planner->wasInterrupted());
}

TEST(ExplorationObjective, AnUnconvergedSolveHasNoActuationAndNoTotal)
{
    // A path of 6 m steps (12 m/s at T_s = 0.5 s) that the NMPC cannot track: its solve does not converge, and its
    // J_a (the last iterate's, not eq. 10) used to be reported as the actuation and summed into the total, which
    // `bench planning` recorded for the baselines' paths.
    const Cave cave(1);
    CaveSetup setup(cave, 20);
    const Eigen::VectorXd x0 = errt::ExplorationProblem::uavState(cave.start);
    const errt::ExplorationObjective objective(setup.si, setup.gain, setup.solver, x0, 1.0, 1.0, 1.0);
    ompl::geometric::PathGeometric path(setup.si);
    ob::ScopedState<ob::RealVectorStateSpace> s(setup.si);
    for (int k = 0; k < 8; ++k)
    {
        s[0] = cave.start.x();
        s[1] = cave.start.y();
        s[2] = cave.start.z() + (k % 2 ? 6.0 : 0.0) * (k % 4 == 1 ? 1.0 : -1.0);
        path.append(s.get());
    }
    const errt::ExplorationObjective::Terms t = objective.evaluatePath(path);
    ASSERT_FALSE(errt::NmpcSummary::isSuccess(t.nmpcStatus)) << "the path was meant to be untrackable";
    EXPECT_TRUE(std::isnan(t.actuation));
    EXPECT_TRUE(std::isnan(t.total));
    EXPECT_TRUE(std::isnan(objective.pathTotal(path).value()));
    EXPECT_TRUE(std::isfinite(t.lowerBound()));
}
