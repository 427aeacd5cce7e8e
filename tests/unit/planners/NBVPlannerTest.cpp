// errt::NBVPlanner (receding-horizon next-best-view baseline) on hand-built corridors and on the shipped paper cave.

#include "PlannerTestSetup.h"
#include "TestMaps.h"

#include <errt/Exception.h>
#include <errt/map/OctoMapValidityChecker.h>
#include <errt/map/PlanningMap.h>
#include <errt/map/VoxelMotionValidator.h>
#include <errt/planners/NBVPlanner.h>
#include <errt/sensor/LidarModel.h>
#include <errt/sensor/SensorVisibility.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <octomap/OcTree.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Eigen::Vector3d;
using Eigen::Vector3i;
using errt::test::fillBox;
using errt::test::makeScene;
using errt::test::Scene;

namespace
{
    /** Occupied shell around the voxel box [lo, hi) (one voxel thick). */
    void shell(octomap::OcTree &tree, const Vector3i &lo, const Vector3i &hi)
    {
        const Vector3i a = lo - Vector3i::Ones(), b = hi + Vector3i::Ones();
        fillBox(tree, a, Vector3i(lo.x(), b.y(), b.z()), true);
        fillBox(tree, Vector3i(hi.x(), a.y(), a.z()), b, true);
        fillBox(tree, a, Vector3i(b.x(), lo.y(), b.z()), true);
        fillBox(tree, Vector3i(a.x(), hi.y(), a.z()), b, true);
        fillBox(tree, a, Vector3i(b.x(), b.y(), lo.z()), true);
        fillBox(tree, Vector3i(a.x(), a.y(), hi.z()), b, true);
    }

    /**
     * A 2 x 2 m corridor at 0.5 m, x in [0, 25) inside an occupied shell; x in [0, 20) is known free, x in [20, 25)
     * unknown. The end x = 0 is a known wall: only the +x side has anything to see.
     */
    Scene corridor()
    {
        auto tree = errt::test::makeTree(0.5);
        shell(*tree, Vector3i(0, 0, 0), Vector3i(50, 4, 4));
        fillBox(*tree, Vector3i(0, 0, 0), Vector3i(40, 4, 4), false);
        errt::Bounds bounds;
        bounds.min = Vector3d(-0.5, -0.5, -0.5);
        bounds.max = Vector3d(25.5, 2.5, 2.5);
        return makeScene(tree, bounds);
    }

    /** A closed known box (free inside an occupied shell); the bounds reach into unknown space outside it. */
    Scene closedBox()
    {
        auto tree = errt::test::makeTree(0.5);
        shell(*tree, Vector3i(0, 0, 0), Vector3i(16, 4, 4));
        fillBox(*tree, Vector3i(0, 0, 0), Vector3i(16, 4, 4), false);
        errt::Bounds bounds;
        bounds.min = Vector3d(-2.0, -2.0, -2.0);
        bounds.max = Vector3d(10.0, 4.0, 4.0);
        return makeScene(tree, bounds);
    }

    ob::ProblemDefinitionPtr problemFrom(const Scene &s, const Vector3d &start)
    {
        auto pdef = std::make_shared<ob::ProblemDefinition>(s.si);
        ob::ScopedState<ob::RealVectorStateSpace> st(s.si);
        for (unsigned int i = 0; i < 3; ++i)
            st[i] = start[i];
        pdef->addStartState(st);
        return pdef;
    }

    std::shared_ptr<errt::NBVPlanner> plannerFor(const Scene &s, const ob::ProblemDefinitionPtr &pdef,
                                                 std::uint64_t seed)
    {
        auto planner = std::make_shared<errt::NBVPlanner>(s.si, s.visibility);
        planner->setSeed(seed);
        planner->setProblemDefinition(pdef);
        planner->setup();
        return planner;
    }

    const Vector3d kCorridorStart(10.0, 1.0, 1.0);
}  // namespace

TEST(NBVPlanner, ChoosesTheBranchTowardUnknownSpace)
{
    const Scene s = corridor();
    for (const std::uint64_t seed : {1u, 2u, 3u, 4u, 5u})
    {
        auto pdef = problemFrom(s, kCorridorStart);
        auto planner = plannerFor(s, pdef, seed);
        const ob::PlannerStatus status = planner->solve(ob::plannerNonTerminatingCondition());
        ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << "seed " << seed;
        EXPECT_EQ(planner->getOutcome(), errt::NBVPlanner::Outcome::Selected);
        EXPECT_FALSE(planner->wasInterrupted());

        // The tree explored known space on the -x side too, where nothing is seen.
        const auto &tree = planner->getTree();
        bool grewLeft = false;
        for (const auto &n : tree)
        {
            if (n.position.x() < kCorridorStart.x() - 2.0)
            {
                grewLeft = true;
                EXPECT_EQ(n.gain, 0u);
            }
        }
        EXPECT_TRUE(grewLeft) << "seed " << seed;
        EXPECT_GE(tree.size(), 1u + planner->getMinNodes());

        // The best branch leads toward the unknown end, starting with a +x edge.
        const std::vector<Vector3d> branch = planner->getBestBranch();
        ASSERT_GE(branch.size(), 2u);
        EXPECT_EQ(branch.front(), kCorridorStart);
        EXPECT_GT(branch[1].x(), kCorridorStart.x()) << "seed " << seed;
        EXPECT_GT(branch.back().x(), 14.0);
        EXPECT_GT(planner->getBestValue(), 0.0);

        // Branch value = sum of g(n) exp(-lambda c(n)) along the branch, c the distance along the tree.
        double value = 0.0, cost = 0.0;
        for (std::size_t i = 1; i < branch.size(); ++i)
        {
            cost += (branch[i] - branch[i - 1]).norm();
            std::vector<std::uint32_t> seen;
            value += static_cast<double>(s.visibility->visibleFrom(branch[i], seen)) *
                     std::exp(-planner->getLambda() * cost);
        }
        EXPECT_NEAR(value, planner->getBestValue(), 1e-9 * value);

        // The published solution is that branch, every edge valid and at most `range` long.
        ASSERT_TRUE(pdef->hasSolution());
        const auto path = std::static_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
        ASSERT_EQ(path->getStateCount(), branch.size());
        for (std::size_t i = 1; i < path->getStateCount(); ++i)
        {
            EXPECT_TRUE(s.si->checkMotion(path->getState(i - 1), path->getState(i)));
            EXPECT_LE(s.si->distance(path->getState(i - 1), path->getState(i)), planner->getRange() * (1.0 + 1e-9));
        }
    }
}

TEST(NBVPlanner, ReportsNoGainWhenNothingUnknownIsVisible)
{
    const Scene s = closedBox();
    ASSERT_EQ(s.visibility->frontierCount(), 0u);
    auto pdef = problemFrom(s, Vector3d(4.0, 1.0, 1.0));
    auto planner = plannerFor(s, pdef, 7);
    planner->setMaxNodes(60);
    const ob::PlannerStatus status = planner->solve(ob::plannerNonTerminatingCondition());
    EXPECT_EQ(status, ob::PlannerStatus::INVALID_GOAL);
    EXPECT_FALSE(static_cast<bool>(status));
    EXPECT_EQ(planner->getOutcome(), errt::NBVPlanner::Outcome::NoGain);
    EXPECT_STREQ(errt::toString(planner->getOutcome()), "no_gain");
    EXPECT_EQ(planner->getTree().size(), 61u);
    for (const auto &n : planner->getTree())
        EXPECT_EQ(n.gain, 0u);
    EXPECT_EQ(planner->getBestNode(), -1);
    EXPECT_TRUE(planner->getBestBranch().empty());
    EXPECT_TRUE(planner->getRemainingBranch().empty());
    EXPECT_FALSE(pdef->hasSolution());
}

TEST(NBVPlanner, StallsWhenTheStartIsBoxedIn)
{
    // A free pocket of one voxel: the robot fits, but no 1 m step leaves it.
    auto tree = errt::test::makeTree(0.5);
    shell(*tree, Vector3i(0, 0, 0), Vector3i(2, 2, 2));
    fillBox(*tree, Vector3i(0, 0, 0), Vector3i(2, 2, 2), false);
    errt::Bounds bounds;
    bounds.min = Vector3d(-0.5, -0.5, -0.5);
    bounds.max = Vector3d(1.5, 1.5, 1.5);
    const Scene s = makeScene(tree, bounds);
    auto pdef = problemFrom(s, Vector3d(0.5, 0.5, 0.5));
    auto planner = plannerFor(s, pdef, 3);
    planner->setFailedSampleFactor(50);
    EXPECT_EQ(planner->solve(ob::plannerNonTerminatingCondition()), ob::PlannerStatus::ABORT);
    EXPECT_EQ(planner->getOutcome(), errt::NBVPlanner::Outcome::Stalled);
    EXPECT_EQ(planner->getTree().size(), 1u);
    EXPECT_EQ(planner->getIterationCount(), 51u);
}

TEST(NBVPlanner, SameSeedSameTreeOtherSeedOtherTree)
{
    const Scene s = corridor();
    auto run = [&](std::uint64_t seed) {
        auto planner = plannerFor(s, problemFrom(s, kCorridorStart), seed);
        EXPECT_EQ(planner->solve(ob::plannerNonTerminatingCondition()), ob::PlannerStatus::EXACT_SOLUTION);
        std::vector<Vector3d> positions;
        for (const auto &n : planner->getTree())
            positions.push_back(n.position);
        return std::make_pair(positions, planner->getBestBranch());
    };
    const auto a = run(11), b = run(11), c = run(12);
    EXPECT_EQ(a.first, b.first);
    EXPECT_EQ(a.second, b.second);
    EXPECT_NE(a.first, c.first);
}

TEST(NBVPlanner, HonoursTheTerminationCondition)
{
    const Scene s = corridor();
    {
        auto pdef = problemFrom(s, kCorridorStart);
        auto planner = plannerFor(s, pdef, 1);
        EXPECT_EQ(planner->solve(ob::plannerAlwaysTerminatingCondition()), ob::PlannerStatus::TIMEOUT);
        EXPECT_EQ(planner->getOutcome(), errt::NBVPlanner::Outcome::Interrupted);
        EXPECT_EQ(planner->getTree().size(), 1u);
        EXPECT_EQ(planner->getIterationCount(), 0u);
        EXPECT_FALSE(pdef->hasSolution());
    }
    {
        // Stopped after 3 samples: no node can be 3 m from the start yet, and gain needs x >= 14.25.
        auto pdef = problemFrom(s, kCorridorStart);
        auto planner = plannerFor(s, pdef, 1);
        const errt::NBVPlanner *p = planner.get();
        EXPECT_EQ(planner->solve(ob::PlannerTerminationCondition([p] { return p->getIterationCount() >= 3; })),
                  ob::PlannerStatus::TIMEOUT);
        EXPECT_EQ(planner->getIterationCount(), 3u);
        EXPECT_LE(planner->getTree().size(), 4u);
    }
    {
        // Gain is visible at once near the end: stopped after 3 nodes, the best branch so far is returned.
        auto pdef = problemFrom(s, Vector3d(16.0, 1.0, 1.0));
        auto planner = plannerFor(s, pdef, 1);
        const errt::NBVPlanner *p = planner.get();
        EXPECT_EQ(planner->solve(ob::PlannerTerminationCondition([p] { return p->getTree().size() >= 4; })),
                  ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_EQ(planner->getOutcome(), errt::NBVPlanner::Outcome::Selected);
        EXPECT_TRUE(planner->wasInterrupted());
        EXPECT_EQ(planner->getTree().size(), 4u);
        EXPECT_TRUE(pdef->hasSolution());
    }
}

TEST(NBVPlanner, SeedBranchIsReinsertedFirst)
{
    const Scene s = corridor();
    auto planner = plannerFor(s, problemFrom(s, kCorridorStart), 5);
    ASSERT_EQ(planner->solve(ob::plannerNonTerminatingCondition()), ob::PlannerStatus::EXACT_SOLUTION);
    const std::vector<Vector3d> branch = planner->getBestBranch();
    const std::vector<Vector3d> rest = planner->getRemainingBranch();
    ASSERT_GE(branch.size(), 3u);
    ASSERT_EQ(rest.size(), branch.size() - 2);
    EXPECT_EQ(rest.front(), branch[2]);
    EXPECT_EQ(rest.back(), branch.back());

    // The next call starts at the end of the first edge with the rest as seed: the seed points are its first
    // nodes, at the same positions (each lies within `range` of the previous one, which is in the tree).
    auto next = plannerFor(s, problemFrom(s, branch[1]), 6);
    next->setSeedBranch(rest);
    ASSERT_EQ(next->solve(ob::plannerNonTerminatingCondition()), ob::PlannerStatus::EXACT_SOLUTION);
    const auto &tree = next->getTree();
    ASSERT_GT(tree.size(), rest.size());
    for (std::size_t i = 0; i < rest.size(); ++i)
        EXPECT_EQ(tree[i + 1].position, rest[i]) << i;
    EXPECT_EQ(tree[1].parent, 0);

    EXPECT_THROW(next->setSeedBranch({Vector3d(1.0, std::nan(""), 1.0)}), errt::Exception);
}

TEST(NBVPlanner, RejectsOutOfRangeParameters)
{
    const Scene s = corridor();
    errt::NBVPlanner planner(s.si, s.visibility);
    ob::ParamSet &params = planner.params();
    for (const char *name :
         {"range", "lambda", "min_nodes", "max_nodes", "zero_gain", "overshoot", "failed_sample_factor", "seed"})
        EXPECT_TRUE(params.hasParam(name)) << name;
    EXPECT_EQ(params.getParam("range")->getRangeSuggestion(), "0.01:0.01:100.");
    EXPECT_EQ(params.getParam("min_nodes")->getValue(), "15");
    EXPECT_EQ(params.getParam("max_nodes")->getValue(), "200");

    EXPECT_FALSE(params.setParam("lambda", "-1"));
    EXPECT_FALSE(params.setParam("range", "0"));
    EXPECT_FALSE(params.setParam("min_nodes", "0"));
    EXPECT_FALSE(params.setParam("max_nodes", "2000000"));
    EXPECT_FALSE(params.setParam("seed", "0"));
    // Values are read strictly: OMPL's own conversion read "1e9" and "15.5" as 1, and let "abc" escape.
    EXPECT_FALSE(params.setParam("min_nodes", "1e9"));
    EXPECT_FALSE(params.setParam("max_nodes", "15.5"));
    EXPECT_FALSE(params.setParam("lambda", "abc"));
    EXPECT_FALSE(params.setParam("lambda", "nan"));
    EXPECT_DOUBLE_EQ(planner.getLambda(), 0.25);
    EXPECT_DOUBLE_EQ(planner.getRange(), 1.0);
    EXPECT_EQ(planner.getMinNodes(), 15u);
    EXPECT_EQ(planner.getMaxNodes(), 200u);

    EXPECT_TRUE(params.setParam("lambda", "0.5"));
    EXPECT_TRUE(params.setParam("min_nodes", "30"));
    EXPECT_TRUE(params.setParam("seed", "42"));
    EXPECT_DOUBLE_EQ(planner.getLambda(), 0.5);
    EXPECT_EQ(planner.getMinNodes(), 30u);
    EXPECT_EQ(planner.getSeed(), 42u);

    try
    {
        planner.setRange(-2.0);
        FAIL() << "no exception";
    }
    catch (const errt::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("'range'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("[0.01, 100]"), std::string::npos) << e.what();
    }
    EXPECT_THROW(planner.setZeroGain(-1.0), errt::Exception);
    EXPECT_THROW(planner.setOvershoot(std::nan("")), errt::Exception);
    EXPECT_THROW(planner.setFailedSampleFactor(0), errt::Exception);
    EXPECT_THROW(planner.setSensorVisibility(nullptr), errt::Exception);
}

TEST(NBVPlanner, MisuseAndInvalidStart)
{
    const Scene s = corridor();
    {
        errt::NBVPlanner planner(s.si);  // no visibility
        planner.setProblemDefinition(problemFrom(s, kCorridorStart));
        EXPECT_THROW(planner.solve(ob::plannerNonTerminatingCondition()), errt::Exception);
    }
    {
        auto pdef = problemFrom(s, Vector3d(10.0, 1.0, 2.2));  // in the ceiling
        auto planner = plannerFor(s, pdef, 1);
        EXPECT_EQ(planner->solve(ob::plannerNonTerminatingCondition()), ob::PlannerStatus::INVALID_START);
        EXPECT_EQ(planner->getOutcome(), errt::NBVPlanner::Outcome::InvalidStart);
    }
    {
        auto se3 = std::make_shared<ob::SE3StateSpace>();
        ob::RealVectorBounds b(3);
        b.setLow(0.0);
        b.setHigh(1.0);
        se3->setBounds(b);
        auto si = std::make_shared<ob::SpaceInformation>(se3);
        si->setStateValidityChecker([](const ob::State *) { return true; });
        si->setup();
        errt::NBVPlanner planner(si, s.visibility);
        EXPECT_THROW(planner.setup(), errt::Exception);
    }
}

TEST(NBVPlanner, SolveClearCyclesAndPlannerData)
{
    const Scene s = corridor();
    auto pdef = problemFrom(s, kCorridorStart);
    auto planner = plannerFor(s, pdef, 9);
    for (int k = 0; k < 3; ++k)
    {
        // The problem definition is reused as is: each call's best branch replaces the last call's (the calls draw
        // different samples, and OMPL ranks exact solutions by length, so an earlier shorter branch stayed first).
        ASSERT_EQ(planner->solve(ob::plannerNonTerminatingCondition()), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_EQ(pdef->getSolutionCount(), 1u);
        const auto solution = std::static_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
        const std::vector<Vector3d> branch = planner->getBestBranch();
        ASSERT_EQ(solution->getStateCount(), branch.size());
        for (std::size_t i = 0; i < branch.size(); ++i)
        {
            const auto *state = solution->getState(i)->as<ob::RealVectorStateSpace::StateType>();
            EXPECT_EQ(Vector3d(state->values[0], state->values[1], state->values[2]), branch[i]) << i;
        }
        ob::PlannerData data(s.si);
        planner->getPlannerData(data);
        EXPECT_EQ(data.numVertices(), planner->getTree().size());
        EXPECT_EQ(data.numEdges(), planner->getTree().size() - 1);
        EXPECT_EQ(data.numStartVertices(), 1u);
        EXPECT_EQ(std::stoul(planner->getPlannerProgressProperties().at("nodes INTEGER")()),
                  planner->getTree().size() - 1);
        planner->clear();
        EXPECT_TRUE(planner->getTree().empty());
        EXPECT_EQ(planner->getOutcome(), errt::NBVPlanner::Outcome::None);
    }
}

TEST(NBVPlanner, PlansOnThePartlyExploredPaperCave)
{
    const Scene s = errt::test::loadScene(std::string(ERRT_TEST_DATA_DIR) + "/cave1_known30.bt");
    ASSERT_GT(s.tree->size(), 0u);
    const Vector3d start(10.5, 17.5, 1.5);
    auto pdef = problemFrom(s, start);
    auto planner = plannerFor(s, pdef, 1);
    ASSERT_EQ(planner->solve(ob::plannerNonTerminatingCondition()), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(planner->getOutcome(), errt::NBVPlanner::Outcome::Selected);
    const std::vector<Vector3d> branch = planner->getBestBranch();
    ASSERT_GE(branch.size(), 2u);
    EXPECT_EQ(branch.front(), start);
    EXPECT_GT(planner->getBestValue(), 0.0);
    const auto path = std::static_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
    EXPECT_TRUE(path->check());
    std::cout << "[ info     ] NBVP on cave1_known30: " << planner->getTree().size() - 1 << " nodes, "
              << planner->getIterationCount() << " samples, best branch " << branch.size() - 1 << " edges, value "
              << planner->getBestValue() << std::endl;
}
