// errt::FrontierSelector (the frontier + RRT* baseline policy) on hand-built corridors and on the shipped paper cave.

#include "PlannerTestSetup.h"
#include "TestMaps.h"

#include <errt/Exception.h>
#include <errt/exploration/GoalGenerator.h>
#include <errt/map/OctoMapValidityChecker.h>
#include <errt/map/PlanningMap.h>
#include <errt/map/VoxelMotionValidator.h>
#include <errt/planners/FrontierSelector.h>
#include <errt/sensor/LidarModel.h>
#include <errt/sensor/SensorVisibility.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <octomap/OcTree.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace ob = ompl::base;
using Eigen::Vector3d;
using Eigen::Vector3i;
using errt::test::fillBox;
using errt::test::makeScene;
using errt::test::Scene;

namespace
{
    /**
     * A 2 x 2 m corridor at 0.5 m: x in [-3, 0) unknown, [0, 20) known free, [20, 23) unknown, all inside an
     * occupied shell (walls at y, z = 0 and 2 m). With @p wall, a known wall at x in [4, 4.5) cuts the free part
     * into a pocket x < 4 (next to the -x unknown) and the rest.
     */
    Scene corridor(bool wall)
    {
        auto tree = errt::test::makeTree(0.5);
        fillBox(*tree, Vector3i(-7, -1, -1), Vector3i(47, 0, 5), true);
        fillBox(*tree, Vector3i(-7, 4, -1), Vector3i(47, 5, 5), true);
        fillBox(*tree, Vector3i(-7, -1, -1), Vector3i(47, 5, 0), true);
        fillBox(*tree, Vector3i(-7, -1, 4), Vector3i(47, 5, 5), true);
        fillBox(*tree, Vector3i(-7, -1, -1), Vector3i(-6, 5, 5), true);
        fillBox(*tree, Vector3i(46, -1, -1), Vector3i(47, 5, 5), true);
        fillBox(*tree, Vector3i(0, 0, 0), Vector3i(40, 4, 4), false);
        if (wall)
            fillBox(*tree, Vector3i(8, 0, 0), Vector3i(9, 4, 4), true);
        errt::Bounds bounds;
        bounds.min = Vector3d(-3.5, -0.5, -0.5);
        bounds.max = Vector3d(23.5, 2.5, 2.5);
        return makeScene(tree, bounds);
    }

    std::size_t gainAt(const Scene &s, const Vector3d &p)
    {
        std::vector<std::uint32_t> seen;
        return s.visibility->visibleFrom(p, seen);
    }

    errt::FrontierSelector::Options testOptions()
    {
        errt::FrontierSelector::Options o;
        o.iterations = 2000;
        return o;
    }

    /** Checks that @p path is a valid, densely sampled path from @p from to @p to. */
    void expectPathBetween(const Scene &s, const std::vector<Vector3d> &path, const Vector3d &from, const Vector3d &to,
                           double spacing)
    {
        ASSERT_GE(path.size(), 2u);
        EXPECT_EQ(path.front(), from);
        EXPECT_EQ(path.back(), to);
        ob::ScopedState<ob::RealVectorStateSpace> a(s.si), b(s.si);
        for (std::size_t i = 1; i < path.size(); ++i)
        {
            EXPECT_LE((path[i] - path[i - 1]).norm(), spacing + 1e-9) << i;
            for (unsigned int k = 0; k < 3; ++k)
            {
                a[k] = path[i - 1][k];
                b[k] = path[i][k];
            }
            EXPECT_TRUE(s.si->checkMotion(a.get(), b.get())) << i;
        }
    }

    const Vector3d kLeftGoal(3.0, 1.0, 1.0), kMiddleGoal(10.0, 1.0, 1.0), kRightGoal(17.0, 1.0, 1.0);
}  // namespace

TEST(FrontierSelector, RanksByGainOverDistance)
{
    const Scene s = corridor(false);
    // The corridor is symmetric: both end goals see the same number of unknown voxels, the middle one nothing.
    const std::size_t gain = gainAt(s, kLeftGoal);
    ASSERT_GT(gain, 0u);
    ASSERT_EQ(gainAt(s, kRightGoal), gain);
    ASSERT_EQ(gainAt(s, kMiddleGoal), 0u);
    const std::vector<Vector3d> goals = {kMiddleGoal, kRightGoal, kLeftGoal};
    const errt::FrontierSelector selector(s.visibility);

    // From x = 8 the left goal is nearer (5 m against 9 m): it wins; from x = 12 the right one does.
    const auto ranking = selector.rank(goals, Vector3d(8.0, 1.0, 1.0));
    ASSERT_EQ(ranking.size(), 2u);  // the middle goal sees nothing and is dropped
    EXPECT_EQ(ranking[0].index, 2u);
    EXPECT_EQ(ranking[1].index, 1u);
    EXPECT_EQ(ranking[0].gain, gain);
    EXPECT_DOUBLE_EQ(ranking[0].distance, 5.0);
    EXPECT_DOUBLE_EQ(ranking[0].score, static_cast<double>(gain) / (5.0 + 1.0));
    EXPECT_DOUBLE_EQ(ranking[1].score, static_cast<double>(gain) / (9.0 + 1.0));
    EXPECT_EQ(selector.select(goals, Vector3d(8.0, 1.0, 1.0)), 2);
    EXPECT_EQ(selector.select(goals, Vector3d(12.0, 1.0, 1.0)), 1);
    EXPECT_EQ(selector.select({kMiddleGoal}, Vector3d(8.0, 1.0, 1.0)), -1);

    // Equal scores at equal distances: the lower index first (the distance tie-break has no test: equal scores at
    // different distances need gains in an exact ratio).
    const auto tie = selector.rank({kRightGoal, kLeftGoal}, Vector3d(10.0, 1.0, 1.0));
    ASSERT_EQ(tie.size(), 2u);
    EXPECT_EQ(tie[0].index, 0u);  // same gain, same distance: the lower index
}

TEST(FrontierSelector, DistanceOffsetTradesGainAgainstDistance)
{
    const Scene s = corridor(false);
    // A near goal just inside sensor range of the -x frontier (sees only its two middle columns) against a farther
    // goal that sees the whole +x frontier face.
    const Vector3d robot(8.0, 1.0, 1.0), nearGoal(5.72, 1.0, 1.0), farGoal(15.0, 1.0, 1.0);
    const double gNear = static_cast<double>(gainAt(s, nearGoal)), gFar = static_cast<double>(gainAt(s, farGoal));
    const double dNear = (nearGoal - robot).norm(), dFar = (farGoal - robot).norm();
    ASSERT_GT(gNear, 0.0);
    ASSERT_GT(gFar, gNear);
    ASSERT_GT(gNear / dNear, gFar / dFar);  // per metre, the near goal is better
    errt::FrontierSelector::Options o;
    o.distanceOffset = 1e-3;  // g / d: the near goal
    errt::FrontierSelector selector(s.visibility, o);
    EXPECT_EQ(selector.select({nearGoal, farGoal}, robot), 0);
    o.distanceOffset = 1e6;  // ~ g: the far goal
    selector.setOptions(o);
    EXPECT_EQ(selector.select({nearGoal, farGoal}, robot), 1);
}

TEST(FrontierSelector, PlansToTheChosenGoal)
{
    const Scene s = corridor(false);
    const errt::FrontierSelector selector(s.visibility, testOptions());
    const Vector3d robot(8.0, 1.0, 1.0);
    const auto r = selector.plan(s.si, robot, {kMiddleGoal, kRightGoal, kLeftGoal});
    ASSERT_EQ(r.status, errt::FrontierSelector::Status::Reached) << r.message;
    EXPECT_EQ(r.plannerStatus, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(r.tries, 1u);
    ASSERT_EQ(r.chosen, 0);
    EXPECT_EQ(r.ranking[0].index, 2u);
    expectPathBetween(s, r.path, robot, kLeftGoal, testOptions().interpolationSpacing);
    EXPECT_GE(r.length, 5.0 - 1e-9);
}

TEST(FrontierSelector, FallsBackToTheNextGoalWhenTheBestIsUnreachable)
{
    const Scene s = corridor(true);
    const Vector3d robot(8.0, 1.0, 1.0);
    // The left goal still ranks first (it sees as much as the right one and is nearer) but lies behind the wall.
    ASSERT_EQ(gainAt(s, kLeftGoal), gainAt(s, kRightGoal));
    auto o = testOptions();
    o.iterations = 500;
    errt::FrontierSelector selector(s.visibility, o);
    ASSERT_EQ(selector.select({kLeftGoal, kRightGoal}, robot), 0);
    const auto r = selector.plan(s.si, robot, {kLeftGoal, kRightGoal});
    ASSERT_EQ(r.status, errt::FrontierSelector::Status::Reached) << r.message;
    EXPECT_EQ(r.tries, 2u);
    ASSERT_EQ(r.chosen, 1);
    EXPECT_EQ(r.ranking[1].index, 1u);
    expectPathBetween(s, r.path, robot, kRightGoal, o.interpolationSpacing);

    // With one try only, the policy reports the failure.
    o.maxTries = 1;
    selector.setOptions(o);
    const auto one = selector.plan(s.si, robot, {kLeftGoal, kRightGoal});
    EXPECT_EQ(one.status, errt::FrontierSelector::Status::Unreachable);
    EXPECT_STREQ(errt::toString(one.status), "unreachable");
    EXPECT_EQ(one.tries, 1u);
    EXPECT_EQ(one.chosen, -1);
    EXPECT_TRUE(one.path.empty());
    // No path, so no status that tests true (RRT*'s last try left APPROXIMATE_SOLUTION here).
    EXPECT_EQ(one.plannerStatus, ob::PlannerStatus::TIMEOUT);
    EXPECT_FALSE(static_cast<bool>(one.plannerStatus));

    // An invalid goal (it sees the +x frontier, but lies within the robot radius of the ceiling) is skipped
    // without planning.
    const Vector3d underCeiling(18.0, 1.0, 1.75);
    ASSERT_GT(gainAt(s, underCeiling), 0u);
    const auto invalid = selector.plan(s.si, robot, {underCeiling});
    EXPECT_EQ(invalid.tries, 1u);
    EXPECT_EQ(invalid.status, errt::FrontierSelector::Status::Unreachable);
    EXPECT_EQ(invalid.plannerStatus, ob::PlannerStatus::TIMEOUT);  // was UNKNOWN (no try planned)
}

TEST(FrontierSelector, StatusesAndMisuse)
{
    const Scene s = corridor(false);
    const errt::FrontierSelector selector(s.visibility, testOptions());
    const Vector3d robot(8.0, 1.0, 1.0);
    EXPECT_EQ(selector.plan(s.si, robot, {}).status, errt::FrontierSelector::Status::NoGoal);
    EXPECT_EQ(selector.plan(s.si, robot, {kMiddleGoal}).status, errt::FrontierSelector::Status::NoGoal);
    EXPECT_EQ(selector.plan(s.si, robot, {kMiddleGoal}).plannerStatus, ob::PlannerStatus::INVALID_GOAL);
    EXPECT_EQ(selector.plan(s.si, Vector3d(8.0, 1.0, 1.9), {kLeftGoal}).status,
              errt::FrontierSelector::Status::InvalidStart);
    const auto stopped = selector.plan(s.si, robot, {kLeftGoal}, ob::plannerAlwaysTerminatingCondition());
    EXPECT_EQ(stopped.status, errt::FrontierSelector::Status::Interrupted);
    EXPECT_EQ(stopped.plannerStatus, ob::PlannerStatus::TIMEOUT);  // was UNKNOWN: ERRT, RRT* and NBVP say TIMEOUT
    EXPECT_EQ(stopped.tries, 0u);

    EXPECT_THROW(errt::FrontierSelector(nullptr), errt::Exception);
    errt::FrontierSelector::Options bad;
    bad.distanceOffset = 0.0;
    try
    {
        errt::FrontierSelector(s.visibility, bad);
        FAIL() << "no exception";
    }
    catch (const errt::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("distance_offset"), std::string::npos) << e.what();
    }
    bad = errt::FrontierSelector::Options();
    bad.maxTries = 0;
    EXPECT_THROW(errt::FrontierSelector(s.visibility, bad), errt::Exception);
    // range as ExplorationParameters::range: 0 is RRT*'s automatic range, a positive one at least 1e-9.
    for (const double range : {-1.0, 1e-12, std::nan(""), std::numeric_limits<double>::infinity()})
    {
        bad = errt::FrontierSelector::Options();
        bad.range = range;
        EXPECT_NE(bad.validate().find("range must be 0 (automatic) or a finite number >= 1e-9"), std::string::npos)
            << range;
    }
    bad = errt::FrontierSelector::Options();
    bad.range = 0.0;
    EXPECT_EQ(bad.validate(), "");
    EXPECT_THROW(selector.rank({Vector3d(1.0, std::nan(""), 1.0)}, robot), errt::Exception);
    EXPECT_THROW(selector.plan(nullptr, robot, {kLeftGoal}), errt::Exception);
}

TEST(FrontierSelector, PlansOnThePartlyExploredPaperCave)
{
    const Scene s = errt::test::loadScene(std::string(ERRT_TEST_DATA_DIR) + "/cave1_known30.bt");
    const Vector3d start(10.5, 17.5, 1.5);
    errt::GoalGenerator::Options go;
    go.goalCount = 40;
    const errt::GoalGenerator generator(s.visibility, go);
    const auto goals = generator.generate(start, 1);
    ASSERT_FALSE(goals.goals.empty());
    const errt::FrontierSelector selector(s.visibility, testOptions());
    const auto r = selector.plan(s.si, start, goals.goals);
    ASSERT_EQ(r.status, errt::FrontierSelector::Status::Reached) << r.message;
    const auto &chosen = r.ranking[static_cast<std::size_t>(r.chosen)];
    EXPECT_GT(chosen.gain, 0u);
    EXPECT_EQ(r.path.front(), start);
    EXPECT_LE((r.path.back() - chosen.goal).norm(), testOptions().goalRadius);
    std::cout << "[ info     ] frontier + RRT* on cave1_known30: " << r.message << std::endl;
}
