// ERRT with a MultiGoalRegion on hand-built octree maps.

#include "OmplLogCapture.h"
#include "TestMaps.h"

#include <errt/Exception.h>
#include <errt/map/OctoMapValidityChecker.h>
#include <errt/map/VoxelMotionValidator.h>
#include <errt/planners/ERRT.h>
#include <errt/planners/MultiGoalRegion.h>
#include <errt/planners/SeededRealVectorSampler.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <gtest/gtest.h>

#include <set>
#include <string>

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    constexpr double kGoalRadius = 0.5;

    /**
     * 16 x 16 x 3 m of known free space at 1 m voxels with a wall x in [7, 9), y in [0, 11) (the way round is
     * y > 11) and a pillar [3, 5) x [8, 10); robot radius 0.3 m. Start (2, 2, 1.5).
     */
    struct Map
    {
        ob::SpaceInformationPtr si;
        ob::ProblemDefinitionPtr pdef;
        std::shared_ptr<errt::MultiGoalRegion> goals;

        Map()
        {
            auto tree = errt::test::makeTree(1.0);
            errt::test::fillBox(*tree, {0, 0, 0}, {16, 16, 3}, false);
            errt::test::fillBox(*tree, {7, 0, 0}, {9, 11, 3}, true);
            errt::test::fillBox(*tree, {3, 8, 0}, {5, 10, 3}, true);
            auto space = std::make_shared<ob::RealVectorStateSpace>(3);
            ob::RealVectorBounds b(3);
            b.setLow(0.0);
            b.setHigh(16.0);
            b.setHigh(2, 3.0);
            space->setBounds(b);
            si = std::make_shared<ob::SpaceInformation>(space);
            si->setStateValidityChecker(std::make_shared<errt::OctoMapValidityChecker>(si, tree, 0.3));
            si->setMotionValidator(std::make_shared<errt::VoxelMotionValidator>(si));
            si->setup();
            pdef = std::make_shared<ob::ProblemDefinition>(si);
            pdef->addStartState(point(2, 2, 1.5));
            goals = std::make_shared<errt::MultiGoalRegion>(si);
            pdef->setGoal(goals);
        }

        ob::ScopedState<ob::RealVectorStateSpace> point(double x, double y, double z) const
        {
            ob::ScopedState<ob::RealVectorStateSpace> s(si);
            s[0] = x;
            s[1] = y;
            s[2] = z;
            return s;
        }

        void addDefaultGoals()
        {
            const std::array<std::array<double, 2>, 7> xy{
                {{4, 13}, {12, 2}, {14, 14}, {2, 14}, {12, 8}, {5, 5}, {14, 11}}};
            for (const auto &g : xy)
                goals->addGoal(point(g[0], g[1], 1.5).get(), kGoalRadius);
        }
    };

    std::shared_ptr<errt::ERRT> makePlanner(const Map &map, unsigned int iterations)
    {
        auto planner = std::make_shared<errt::ERRT>(map.si);
        planner->setIterations(iterations);
        planner->setProblemDefinition(map.pdef);
        planner->setup();
        return planner;
    }

    std::vector<std::vector<double>> flatten(const std::vector<errt::Candidate> &candidates,
                                             const ob::SpaceInformationPtr &si)
    {
        std::vector<std::vector<double>> out;
        for (const auto &c : candidates)
        {
            out.emplace_back();
            if (!c.reached)
                continue;
            for (const ob::State *s : c.path->getStates())
            {
                std::vector<double> v;
                si->getStateSpace()->copyToReals(v, s);
                out.back().insert(out.back().end(), v.begin(), v.end());
            }
        }
        return out;
    }
}  // namespace

TEST(ERRTMultiGoal, EveryReachedGoalHasACollisionFreePathFromTheStart)
{
    ompl::RNG::setSeed(7);
    Map map;
    map.addDefaultGoals();
    auto planner = makePlanner(map, 1500);
    ASSERT_EQ(planner->ob::Planner::solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(planner->getOutcome(), errt::ERRT::Outcome::Selected);
    const auto &cands = planner->getCandidates();
    ASSERT_EQ(cands.size(), 7u);
    unsigned int reached = 0;
    const ob::State *start = map.pdef->getStartState(0);
    for (const auto &c : cands)
    {
        if (!c.reached)
        {
            EXPECT_FALSE(c.path);
            continue;
        }
        ++reached;
        const auto &states = c.path->getStates();
        ASSERT_GE(states.size(), 2u);
        EXPECT_EQ(map.si->distance(states.front(), start), 0.0) << "goal " << c.goal;
        EXPECT_LE(map.si->distance(states.back(), map.goals->getGoal(c.goal)), kGoalRadius) << "goal " << c.goal;
        for (std::size_t k = 0; k + 1 < states.size(); ++k)
        {
            EXPECT_TRUE(map.si->checkMotion(states[k], states[k + 1])) << "goal " << c.goal << " segment " << k;
            EXPECT_LE(map.si->distance(states[k], states[k + 1]), 0.75 + 1e-9);
        }
        EXPECT_NEAR(c.length, c.path->length(), 1e-9);
        EXPECT_DOUBLE_EQ(c.cost, c.length);  // default evaluator
        // The tree path ends inside the goal ball too; by the triangle inequality the improvement adds at most
        // the last vertex's distance to the goal centre (< radius).
        EXPECT_TRUE(map.goals->isInGoal(c.treePath->getStates().back(), c.goal));
        EXPECT_LE(c.length, c.treePath->length() + kGoalRadius + 1e-9);
        if (c.goalConnected)
        {
            EXPECT_EQ(map.si->distance(states.back(), map.goals->getGoal(c.goal)), 0.0);
        }
    }
    EXPECT_GE(reached, 5u);
    EXPECT_EQ(planner->getGoalsReached(), reached);
    EXPECT_EQ(planner->getPlannerProgressProperties().at("goals reached INTEGER")(), std::to_string(reached));

    // Default evaluator: the selection is the shortest candidate (brute force).
    int shortest = -1;
    for (std::size_t i = 0; i < cands.size(); ++i)
        if (cands[i].reached && (shortest < 0 || cands[i].length < cands[shortest].length))
            shortest = static_cast<int>(i);
    EXPECT_EQ(planner->getSelected(), shortest);
    auto solution = map.pdef->getSolutionPath()->as<og::PathGeometric>();
    EXPECT_EQ(solution->getStateCount(), cands[shortest].path->getStateCount());
    EXPECT_NEAR(solution->length(), cands[shortest].length, 1e-12);
    EXPECT_EQ(planner->getPlannerProgressProperties().at("best cost REAL")(), [&] {
        std::ostringstream s;
        s << std::setprecision(10) << cands[shortest].cost;
        return s.str();
    }());

    // The planner data marks (and tags) one vertex per reached goal.
    ob::PlannerData data(map.si);
    planner->getPlannerData(data);
    unsigned int tagged = 0;
    std::vector<bool> goalTagged(map.goals->getGoalCount(), false);
    for (unsigned int v = 0; v < data.numVertices(); ++v)
        if (data.getVertex(v).getTag() > 0)
        {
            ++tagged;
            EXPECT_TRUE(data.isGoalVertex(v));
            // Tag = goal index + 1: the vertex lies in that goal's ball, which was reached, and only once.
            const auto goal = static_cast<std::size_t>(data.getVertex(v).getTag() - 1);
            ASSERT_LT(goal, goalTagged.size());
            EXPECT_TRUE(map.goals->isInGoal(data.getVertex(v).getState(), goal)) << "goal " << goal;
            EXPECT_TRUE(cands[goal].reached) << "goal " << goal;
            EXPECT_FALSE(goalTagged[goal]) << "goal " << goal << " tagged twice";
            goalTagged[goal] = true;
        }
    EXPECT_EQ(tagged, reached);

    const auto &t = planner->getStageTimes();
    EXPECT_GT(t.tree, 0.0);
    EXPECT_GE(t.total, t.tree + t.improvement + t.evaluation - 1e-9);
}

TEST(ERRTMultiGoal, PerGoalLengthsAreComparableToSeparateRRTstarRuns)
{
    ompl::RNG::setSeed(11);
    Map map;
    map.addDefaultGoals();
    auto planner = makePlanner(map, 1500);
    ASSERT_EQ(planner->ob::Planner::solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
    double ratioSum = 0.0, treeRatioSum = 0.0;
    int compared = 0;
    for (const auto &c : planner->getCandidates())
    {
        if (!c.reached)
            continue;
        auto pdef = std::make_shared<ob::ProblemDefinition>(map.si);
        pdef->addStartState(map.pdef->getStartState(0));
        auto goal = std::make_shared<ob::GoalState>(map.si);
        goal->setState(map.goals->getGoal(c.goal));
        goal->setThreshold(kGoalRadius);
        pdef->setGoal(goal);
        og::RRTstar rrt(map.si);
        rrt.setProblemDefinition(pdef);
        rrt.setup();
        rrt.solve(ob::plannerOrTerminationCondition(
            ob::timedPlannerTerminationCondition(30.0),
            ob::PlannerTerminationCondition([&rrt] { return rrt.numIterations() >= 1500; })));
        if (!pdef->hasExactSolution())
            continue;
        const double rrtLength = pdef->getSolutionPath()->as<og::PathGeometric>()->length();
        ratioSum += c.length / rrtLength;
        treeRatioSum += c.treePath->length() / rrtLength;
        ++compared;
    }
    ASSERT_GE(compared, 4);
    const double meanRatio = ratioSum / compared;
    RecordProperty("mean_length_ratio", std::to_string(meanRatio));
    RecordProperty("mean_tree_length_ratio", std::to_string(treeRatioSum / compared));
    EXPECT_LE(meanRatio, 1.3);
}

TEST(ERRTMultiGoal, SameSeedSamePlan)
{
    auto run = [](std::uint_fast32_t seed) {
        ompl::RNG::setSeed(seed);
        Map map;
        map.addDefaultGoals();
        auto planner = makePlanner(map, 400);
        planner->ob::Planner::solve(30.0);
        return std::make_pair(flatten(planner->getCandidates(), map.si), planner->getSelected());
    };
    const auto a = run(1234);
    const auto b = run(1234);
    EXPECT_EQ(a.first, b.first);
    EXPECT_EQ(a.second, b.second);
    EXPECT_TRUE(std::any_of(a.first.begin(), a.first.end(), [](const auto &p) { return !p.empty(); }));
    // The comparison can fail: another seed gives other paths.
    EXPECT_NE(run(4321).first, a.first);
}

TEST(ERRTMultiGoal, CustomEvaluatorDecidesTheSelection)
{
    ompl::RNG::setSeed(5);
    Map map;
    map.addDefaultGoals();
    auto planner = makePlanner(map, 800);
    // Prefer the longest path; exclude goal 0 with NaN.
    planner->setCandidateEvaluator([](std::vector<errt::Candidate> &cands) {
        for (auto &c : cands)
            if (c.reached)
                c.cost = c.goal == 0 ? std::nan("") : -c.length;
    });
    ASSERT_EQ(planner->ob::Planner::solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
    const auto &cands = planner->getCandidates();
    int longest = -1;
    for (std::size_t i = 1; i < cands.size(); ++i)
        if (cands[i].reached && (longest < 0 || cands[i].length > cands[longest].length))
            longest = static_cast<int>(i);
    ASSERT_GE(longest, 0);
    EXPECT_EQ(planner->getSelected(), longest);
}

TEST(ERRTMultiGoal, EvaluatorExcludingEveryCandidateSelectsNothing)
{
    ompl::RNG::setSeed(9);
    Map map;
    map.addDefaultGoals();
    auto planner = makePlanner(map, 300);
    planner->setCandidateEvaluator([](std::vector<errt::Candidate> &cands) {
        for (auto &c : cands)
            c.cost = std::nan("");
    });
    EXPECT_EQ(planner->ob::Planner::solve(30.0), ob::PlannerStatus::TIMEOUT);
    EXPECT_GT(planner->getGoalsReached(), 0u);
    EXPECT_EQ(planner->getSelected(), -1);
    EXPECT_EQ(planner->getOutcome(), errt::ERRT::Outcome::NoGoalReached);
    EXPECT_FALSE(map.pdef->hasSolution());
}

TEST(ERRTMultiGoal, AGoalAroundTheStartIsReachedByTheRoot)
{
    ompl::RNG::setSeed(13);
    Map map;
    map.goals->addGoal(map.point(2.3, 2, 1.5).get(), 0.5);
    map.goals->addGoal(map.point(12, 2, 1.5).get(), 0.5);
    auto planner = makePlanner(map, 200);
    ASSERT_EQ(planner->ob::Planner::solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
    const auto &c = planner->getCandidates().at(0);
    ASSERT_TRUE(c.reached);
    EXPECT_TRUE(c.goalConnected);
    ASSERT_EQ(c.path->getStateCount(), 2u);
    EXPECT_NEAR(c.length, 0.3, 1e-12);
    EXPECT_EQ(planner->getSelected(), 0);
    EXPECT_EQ(planner->getPlannerProgressProperties().at("iterations INTEGER")(), "200");
}

TEST(ERRTMultiGoal, ZeroGoalsIsADistinctOutcome)
{
    Map map;
    auto planner = makePlanner(map, 100);
    EXPECT_EQ(planner->ob::Planner::solve(5.0), ob::PlannerStatus::INVALID_GOAL);
    EXPECT_EQ(planner->getOutcome(), errt::ERRT::Outcome::NoGoals);
    EXPECT_TRUE(planner->getCandidates().empty());
}

TEST(ERRTMultiGoal, UnreachedGoalsAreReportedAsSuch)
{
    Map map;
    // Both balls lie inside the wall: no valid vertex can be in them.
    map.goals->addGoal(map.point(8, 3, 1.5).get(), 0.4);
    map.goals->addGoal(map.point(8, 6, 1.5).get(), 0.4);
    auto planner = makePlanner(map, 200);
    const auto status = planner->ob::Planner::solve(5.0);
    EXPECT_NE(status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(planner->getOutcome(), errt::ERRT::Outcome::NoGoalReached);
    ASSERT_EQ(planner->getCandidates().size(), 2u);
    for (const auto &c : planner->getCandidates())
        EXPECT_FALSE(c.reached);
    EXPECT_EQ(planner->getSelected(), -1);
    EXPECT_EQ(planner->getGoalsReached(), 0u);
}

TEST(ERRTMultiGoal, StartInAnObstacleIsInvalid)
{
    Map map;
    map.pdef->clearStartStates();
    map.pdef->addStartState(map.point(8, 5, 1.5));
    map.addDefaultGoals();
    auto planner = makePlanner(map, 100);
    EXPECT_EQ(planner->ob::Planner::solve(5.0), ob::PlannerStatus::INVALID_START);
    EXPECT_EQ(planner->getOutcome(), errt::ERRT::Outcome::InvalidStart);
}

TEST(ERRTMultiGoal, RepeatedSolveAndClear)
{
    ompl::RNG::setSeed(3);
    Map map;
    map.addDefaultGoals();
    auto planner = makePlanner(map, 300);
    for (int k = 0; k < 3; ++k)
    {
        // Every round plans again (this space's sampler is not seeded, so the trees differ: see
        // ClearReplaysTheTreeWithASeededSampler for the replay).
        ASSERT_EQ(planner->ob::Planner::solve(10.0), ob::PlannerStatus::EXACT_SOLUTION) << "round " << k;
        EXPECT_GT(planner->getGoalsReached(), 0u) << "round " << k;
        EXPECT_EQ(planner->getCandidates().size(), 7u);
        planner->clear();
        EXPECT_TRUE(planner->getCandidates().empty());
        EXPECT_EQ(planner->getOutcome(), errt::ERRT::Outcome::None);
        map.pdef->clearSolutionPaths();
    }
}

TEST(ERRTMultiGoal, ClearRestartsTheGoalSamplingAtTheFirstGoal)
{
    ompl::RNG::setSeed(3);
    Map map;
    map.addDefaultGoals();
    auto planner = makePlanner(map, 300);
    planner->ob::Planner::solve(10.0);
    // The goal bias has moved the region's cycle on; clear() starts it again, so a re-solve replays the tree.
    ob::State *sample = map.si->allocState();
    map.goals->sampleGoal(sample);
    ASSERT_GT(map.si->distance(sample, map.goals->getGoal(0)), 0.0);
    planner->clear();
    map.goals->sampleGoal(sample);
    EXPECT_EQ(map.si->distance(sample, map.goals->getGoal(0)), 0.0);
    map.si->freeState(sample);
}

TEST(ERRTMultiGoal, ClearReplaysTheTreeWithASeededSampler)
{
    ompl::RNG::setSeed(5);
    Map map;
    errt::SeededRealVectorSampler::seedSpace(map.si->getStateSpace(), 11);
    map.addDefaultGoals();
    auto planner = makePlanner(map, 400);  // no setLocalSeed: the goal bias keeps the seed drawn at construction
    ASSERT_EQ(planner->ob::Planner::solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    const auto first = flatten(planner->getCandidates(), map.si);
    ASSERT_GT(planner->getGoalsReached(), 2u);
    for (int k = 0; k < 2; ++k)
    {
        planner->clear();
        map.pdef->clearSolutionPaths();
        ASSERT_EQ(planner->ob::Planner::solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_EQ(flatten(planner->getCandidates(), map.si), first) << "re-solve " << k + 1 << " after clear()";
    }
    // setLocalSeed() is what clear() restores from then on.
    planner->setLocalSeed(99);
    planner->clear();
    map.pdef->clearSolutionPaths();
    planner->ob::Planner::solve(10.0);
    const auto reseeded = flatten(planner->getCandidates(), map.si);
    EXPECT_NE(reseeded, first) << "seed 99 grew the same tree as the construction seed";
    planner->clear();
    map.pdef->clearSolutionPaths();
    planner->ob::Planner::solve(10.0);
    EXPECT_EQ(flatten(planner->getCandidates(), map.si), reseeded);
}

TEST(ERRTMultiGoal, NoCandidateWithACostIsTimeoutInterruptedOrNoGoalReached)
{
    // The evaluator gives no candidate a cost: interrupted by the condition (Outcome::Interrupted) or excluded
    // without one (Outcome::NoGoalReached); either way TIMEOUT and no solution path, although the tree reached goals.
    for (const bool fire : {true, false})
    {
        ompl::RNG::setSeed(7);
        Map map;
        map.addDefaultGoals();
        auto planner = makePlanner(map, 800);
        const errt::ERRT *p = planner.get();
        const ob::PlannerTerminationCondition ptc([p, fire] { return fire && p->numIterations() >= 800; });
        planner->setTerminableEvaluator(
            [](std::vector<errt::Candidate> &cands, const ob::PlannerTerminationCondition &condition) {
                for (auto &c : cands)
                {
                    c.cost = std::numeric_limits<double>::quiet_NaN();
                    c.interrupted = c.interrupted || (c.reached && condition());
                }
            });
        EXPECT_EQ(planner->solve(ptc), ob::PlannerStatus::TIMEOUT) << "fired " << fire;
        EXPECT_GT(planner->getGoalsReached(), 0u);
        EXPECT_EQ(planner->getSelected(), -1);
        EXPECT_EQ(planner->wasInterrupted(), fire);
        EXPECT_EQ(planner->getOutcome(), fire ? errt::ERRT::Outcome::Interrupted : errt::ERRT::Outcome::NoGoalReached);
        EXPECT_FALSE(map.pdef->hasSolution());
    }
}

TEST(ERRTMultiGoal, TerminationAfterTheTreeStopsTheImprovementBetweenCandidates)
{
    ompl::RNG::setSeed(7);
    Map map;
    map.addDefaultGoals();
    auto planner = makePlanner(map, 1500);
    const errt::ERRT *p = planner.get();
    // Fires exactly when the tree stage ends: one candidate is still improved and evaluated, no other.
    const ob::PlannerTerminationCondition ptc([p] { return p->numIterations() >= 1500; });
    bool evaluatorSawTermination = false;
    planner->setTerminableEvaluator(
        [&](std::vector<errt::Candidate> &cands, const ob::PlannerTerminationCondition &condition) {
            evaluatorSawTermination = condition();
            for (auto &c : cands)
                c.cost = c.path ? c.length : -1e9;  // an unimproved candidate must never be selected
        });
    ASSERT_EQ(planner->solve(ptc), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(evaluatorSawTermination);
    EXPECT_TRUE(planner->wasInterrupted());
    EXPECT_EQ(planner->getOutcome(), errt::ERRT::Outcome::Selected);
    const auto &cands = planner->getCandidates();
    ASSERT_GT(planner->getGoalsReached(), 1u);
    int improved = -1;
    std::size_t improvedCount = 0;
    for (std::size_t i = 0; i < cands.size(); ++i)
    {
        if (!cands[i].reached)
            continue;
        if (cands[i].path)
        {
            improved = static_cast<int>(i);
            ++improvedCount;
            EXPECT_FALSE(cands[i].interrupted);
        }
        else
        {
            EXPECT_TRUE(cands[i].interrupted) << i;
            EXPECT_TRUE(cands[i].treePath) << i;
        }
    }
    EXPECT_EQ(improvedCount, 1u);
    EXPECT_EQ(planner->getSelected(), improved);
    ASSERT_TRUE(map.pdef->hasExactSolution());
    // The one improved is the reached goal of least tree cost, not the first reached in goal order (goal 0, at
    // (4, 13) behind the pillar, was improved before and selected, 5 m longer than the best).
    ASSERT_GE(improved, 0);
    for (const auto &c : cands)
    {
        if (c.reached)
        {
            EXPECT_LE(cands[static_cast<std::size_t>(improved)].treeCost, c.treeCost) << c.goal;
        }
    }
    EXPECT_NE(improved, 0);
}

TEST(ERRTMultiGoal, ALargeGoalBallStillGivesPathsToTheGoals)
{
    // 6 m goal balls on the 16 x 16 m map: the lowest-cost vertex of a ball is often near the start and cannot see
    // its goal (behind the wall or the pillar), so its improved path stopped short of the goal. The extraction now
    // takes the lowest-cost vertex of the ball that sees the goal.
    ompl::RNG::setSeed(12);
    Map map;
    const std::array<std::array<double, 2>, 7> xy{{{4, 13}, {12, 2}, {14, 14}, {2, 14}, {12, 8}, {5, 5}, {14, 11}}};
    for (const auto &g : xy)
        map.goals->addGoal(map.point(g[0], g[1], 1.5).get(), 6.0);
    auto planner = makePlanner(map, 1500);
    ASSERT_EQ(planner->solve(ob::timedPlannerTerminationCondition(30.0)), ob::PlannerStatus::EXACT_SOLUTION);
    std::size_t reached = 0;
    for (const auto &c : planner->getCandidates())
    {
        if (!c.reached)
            continue;
        ++reached;
        EXPECT_TRUE(c.goalConnected) << "goal " << c.goal;
        ASSERT_TRUE(c.path);
        EXPECT_LT(map.si->distance(c.path->getStates().back(), map.goals->getGoal(c.goal)), 1e-9) << "goal " << c.goal;
    }
    EXPECT_EQ(reached, xy.size());
}

TEST(ERRTMultiGoal, DefaultEvaluationReportsTheObjectivesOwnCost)
{
    // A user objective that is not an ExplorationObjective: twice the path length, satisfied below 6. The
    // candidates' costs, the selection and the solution's cost and "optimized" flag are the objective's; the
    // solution reported the length (half the cost) and so claimed to meet a threshold it did not.
    ompl::RNG::setSeed(11);
    Map map;
    map.addDefaultGoals();
    auto twice = std::make_shared<ob::MultiOptimizationObjective>(map.si);
    twice->addObjective(std::make_shared<ob::PathLengthOptimizationObjective>(map.si), 1.0);
    twice->addObjective(std::make_shared<ob::PathLengthOptimizationObjective>(map.si), 1.0);
    twice->setCostThreshold(ob::Cost(6.0));
    map.pdef->setOptimizationObjective(twice);
    auto planner = makePlanner(map, 1500);
    ASSERT_EQ(planner->solve(ob::timedPlannerTerminationCondition(30.0)), ob::PlannerStatus::EXACT_SOLUTION);
    const auto &cands = planner->getCandidates();
    const int selected = planner->getSelected();
    ASSERT_GE(selected, 0);
    for (const auto &c : cands)
    {
        if (!c.path)
            continue;
        EXPECT_NEAR(c.cost, 2.0 * c.length, 1e-9 * c.length) << c.goal;
        EXPECT_LE(cands[static_cast<std::size_t>(selected)].cost, c.cost) << c.goal;
    }
    const std::vector<ob::PlannerSolution> solutions = map.pdef->getSolutions();  // a copy: keep it alive
    ASSERT_FALSE(solutions.empty());
    const ob::PlannerSolution &solution = solutions.front();
    EXPECT_NEAR(solution.cost_.value(), 2.0 * cands[static_cast<std::size_t>(selected)].length, 1e-9);
    EXPECT_EQ(solution.optimized_, solution.cost_.value() <= 6.0);
    // The shortest of these paths, to (5, 5), is 4.2 m long: its length is below the threshold, its cost is not.
    EXPECT_LT(cands[static_cast<std::size_t>(selected)].length, 6.0);
    EXPECT_GT(solution.cost_.value(), 6.0);
    EXPECT_FALSE(solution.optimized_);
}

TEST(ERRTMultiGoal, TightTimeBudgetEndsTheCall)
{
    ompl::RNG::setSeed(8);
    Map map;
    map.addDefaultGoals();
    auto planner = makePlanner(map, 100000000);
    const ompl::time::point start = ompl::time::now();
    const ob::PlannerStatus status = planner->ob::Planner::solve(0.3);
    const double seconds = ompl::time::seconds(ompl::time::now() - start);
    EXPECT_LT(seconds, 10.0);  // generous: the tree alone would take hours
    EXPECT_LT(planner->numIterations(), 100000000u);
    // 0.3 s of tree reaches goals on this small map (about 300 iterations do), so a candidate is selected.
    ASSERT_GT(planner->getGoalsReached(), 0u);
    EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_GE(planner->getSelected(), 0);
    EXPECT_TRUE(planner->getCandidates()[static_cast<std::size_t>(planner->getSelected())].path);
}

TEST(ERRTMultiGoal, RRTstarsFocusingOptionsAreRefusedWithManyGoals)
{
    // Each keeps the tree to what can improve the path to the nearest goal, so the paths to the others are not grown
    // (informed sampling also drew maxSampleCount() goal states, one ellipsoid each: 112 iterations in 60 s where
    // 3000 took 0.4 s). With a MultiGoalRegion, solve() refuses them by name; with one goal they work as in RRT*.
    const std::vector<std::pair<const char *, void (og::RRTstar::*)(bool)>> options{
        {"informed_sampling", &og::RRTstar::setInformedSampling},
        {"sample_rejection", &og::RRTstar::setSampleRejection},
        {"new_state_rejection", &og::RRTstar::setNewStateRejection},
        {"tree_pruning", &og::RRTstar::setTreePruning}};
    for (const auto &[name, set] : options)
    {
        Map map;
        map.addDefaultGoals();
        auto planner = makePlanner(map, 300);
        ((*planner).*set)(true);
        errt::test::OmplLogCapture capture;
        EXPECT_EQ(planner->ob::Planner::solve(10.0), ob::PlannerStatus::ABORT) << name;
        EXPECT_NE(capture.text().find(std::string(name) + " cannot be used with a MultiGoalRegion"), std::string::npos)
            << capture.text();
        EXPECT_FALSE(map.pdef->hasSolution()) << name;
        EXPECT_EQ(planner->getOutcome(), errt::ERRT::Outcome::InvalidSettings) << name;
        ((*planner).*set)(false);
        planner->clear();
        EXPECT_EQ(planner->ob::Planner::solve(10.0), ob::PlannerStatus::EXACT_SOLUTION) << name;

        // One goal: RRT*'s behaviour.
        Map single;
        single.pdef->setGoalState(single.point(14, 14, 1.5), kGoalRadius);
        auto plain = makePlanner(single, 300);
        ((*plain).*set)(true);
        EXPECT_EQ(plain->ob::Planner::solve(10.0), ob::PlannerStatus::EXACT_SOLUTION) << name;
    }
}

TEST(ERRTMultiGoal, BadValuesFromRRTstarsSettersAreRefusedBySolve)
{
    // RRT*'s C++ setters take anything; params() refuses these values, and solve() does too.
    for (const auto &[range, goalBias] : std::vector<std::pair<double, double>>{
             {-3.0, 0.05}, {std::nan(""), 0.05}, {1.0, 7.0}, {1.0, -0.1}, {1.0, std::nan("")}})
    {
        Map map;
        map.addDefaultGoals();
        auto planner = makePlanner(map, 300);
        planner->setRange(range);
        planner->setGoalBias(goalBias);
        errt::test::OmplLogCapture capture;
        EXPECT_EQ(planner->ob::Planner::solve(10.0), ob::PlannerStatus::ABORT) << range << " " << goalBias;
        EXPECT_NE(capture.text().find("the range must be 0 (automatic) or a finite number >= 1e-09, the goal bias in "
                                      "[0, 1]"),
                  std::string::npos)
            << capture.text();
        EXPECT_EQ(planner->getOutcome(), errt::ERRT::Outcome::InvalidSettings);
    }
    // Before setup() too (RRT*'s setup() replaced a negative range with its automatic one).
    Map map;
    map.addDefaultGoals();
    auto fresh = std::make_shared<errt::ERRT>(map.si);
    fresh->setProblemDefinition(map.pdef);
    fresh->setRange(-3.0);
    errt::test::OmplLogCapture capture;
    EXPECT_EQ(fresh->ob::Planner::solve(10.0), ob::PlannerStatus::ABORT);
    EXPECT_EQ(fresh->getRange(), -3.0);
}

TEST(ERRTMultiGoal, EveryOutcomeHasItsOwnName)
{
    using O = errt::ERRT::Outcome;
    std::set<std::string> names;
    for (const O o :
         {O::None, O::InvalidStart, O::NoGoals, O::NoGoalReached, O::Interrupted, O::Selected, O::InvalidSettings})
    {
        const std::string name = errt::toString(o);
        EXPECT_EQ(name.find_first_not_of("abcdefghijklmnopqrstuvwxyz_"), std::string::npos) << name;
        EXPECT_NE(name, "unknown");
        EXPECT_TRUE(names.insert(name).second) << name << " twice";
    }
    EXPECT_STREQ(errt::toString(O::NoGoalReached), "no_goal_reached");
}
