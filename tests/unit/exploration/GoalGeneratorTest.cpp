#include "TestMaps.h"
#include "sensor/ReferenceVisibility.h"

#include <errt/Exception.h>
#include <errt/exploration/GoalGenerator.h>
#include <errt/sensor/LidarModel.h>

#include <gtest/gtest.h>

#include <random>

using Eigen::Vector3d;
using Eigen::Vector3i;
using errt::Bounds;
using errt::GoalGenerator;
using errt::LidarModel;
using errt::PlanningMap;
using errt::VoxelState;

namespace
{
    const double kPi = 3.14159265358979323846;
    const double kFov = 32.0 * kPi / 180.0;

    std::shared_ptr<PlanningMap> makeMap(std::shared_ptr<octomap::OcTree> tree, const Vector3d &hi, double radius = 0.3)
    {
        Bounds b;
        b.max = hi;
        PlanningMap::Options o;
        o.robotRadius = radius;
        return std::make_shared<PlanningMap>(tree, b, o);
    }

    GoalGenerator::Options goals(std::size_t n, double minRobot = 0.0, double spacing = 0.0)
    {
        GoalGenerator::Options o;
        o.goalCount = n;
        o.minRobotDistance = minRobot;
        o.minGoalSpacing = spacing;
        return o;
    }

    void expectBad(const GoalGenerator::Options &o, const std::string &needle)
    {
        auto tree = errt::test::makeTree(1.0);
        errt::test::fillBox(*tree, {0, 0, 0}, {4, 4, 4}, false);
        auto map = makeMap(tree, {4, 4, 4});
        try
        {
            GoalGenerator g(map, std::make_shared<LidarModel>(), o);
            ADD_FAILURE() << "no exception for " << needle;
        }
        catch (const errt::Exception &e)
        {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    }
}  // namespace

TEST(GoalGenerator, PostconditionsOnRandomMaps)
{
    for (std::uint32_t seed = 0; seed < 8; ++seed)
    {
        const double res = seed % 2 ? 0.5 : 1.0;
        const Vector3i n(14, 12, 5);
        auto tree = errt::test::randomTree(res, n, 0.08, 0.35, seed + 3);
        const Vector3d hi = n.cast<double>() * res;
        auto map = makeMap(tree, hi, 0.2 * res);
        const double rs = 3.0 * res;
        auto sensor = std::make_shared<LidarModel>(rs, kFov, 0.1);
        const errt::test::ReferenceLidar ref{rs, kFov, 0.1};
        const Vector3d robot = hi / 2;
        const double minRobot = 1.0 * res, spacing = 0.7 * res;
        GoalGenerator gen(map, sensor, goals(25, minRobot, spacing));
        const auto r = gen.generate(robot, 1000 + seed);
        ASSERT_NE(r.status, GoalGenerator::Status::NoGoalExists) << "seed " << seed;
        EXPECT_GT(r.goals.size(), 0u);
        EXPECT_EQ(r.status == GoalGenerator::Status::Ok, r.goals.size() == 25u);
        EXPECT_LE(r.goals.size(), 25u);
        EXPECT_LE(r.attempts, gen.options().maxAttempts);
        for (std::size_t i = 0; i < r.goals.size(); ++i)
        {
            const Vector3d &g = r.goals[i];
            EXPECT_TRUE(map->inBounds(g));
            EXPECT_EQ(map->stateAt(g), VoxelState::Free);
            EXPECT_TRUE(map->isSphereFree(g));
            EXPECT_GE((g - robot).norm(), minRobot);
            EXPECT_FALSE(errt::test::referenceVisible(*map, ref, g).empty()) << "goal " << g.transpose();
            for (std::size_t j = 0; j < i; ++j)
                EXPECT_GE((g - r.goals[j]).norm(), spacing);
        }
        // Same seed, same goals; another seed, other goals.
        const auto again = gen.generate(robot, 1000 + seed);
        EXPECT_EQ(again.goals, r.goals);
        EXPECT_EQ(again.attempts, r.attempts);
        EXPECT_NE(gen.generate(robot, 7 + seed).goals, r.goals);
    }
}

TEST(GoalGenerator, NoGoalOnAFullyKnownMap)
{
    auto tree = errt::test::makeTree(1.0);
    errt::test::fillBox(*tree, {0, 0, 0}, {10, 10, 4}, false);
    errt::test::fillBox(*tree, {4, 4, 0}, {6, 6, 4}, true);
    auto map = makeMap(tree, {10, 10, 4});
    ASSERT_EQ(map->count(VoxelState::Unknown), 0u);
    GoalGenerator gen(map, std::make_shared<LidarModel>(), goals(10));
    const auto r = gen.generate({1.5, 1.5, 1.5}, 1);
    EXPECT_EQ(r.status, GoalGenerator::Status::NoGoalExists);
    EXPECT_TRUE(r.goals.empty());
    EXPECT_EQ(r.attempts, 0u);
}

TEST(GoalGenerator, NoGoalWhenAllUnknownVoxelsAreEnclosedByOccupiedOnes)
{
    // Free world with an occupied 4 x 4 x 4 shell whose 2 x 2 x 2 interior is unknown.
    using namespace errt::test;
    auto shell = [](bool open) {
        return [open](int x, int y, int z) {
            const bool inner = x >= 4 && x <= 5 && y >= 4 && y <= 5 && z >= 2 && z <= 3;
            const bool wall = x >= 3 && x <= 6 && y >= 3 && y <= 6 && z >= 1 && z <= 4;
            if (open && x == 3 && y == 4 && z == 2)
                return kFree;
            return inner ? kUnk : (wall ? kOcc : kFree);
        };
    };
    auto map = makeMap(buildTree(1.0, {10, 10, 6}, shell(false)), {10, 10, 6});
    ASSERT_EQ(map->count(VoxelState::Unknown), 8u);
    GoalGenerator gen(map, std::make_shared<LidarModel>(6.0, 2.5, 0.1), goals(10));
    EXPECT_EQ(gen.visibility().frontierCount(), 0u);
    EXPECT_EQ(gen.generate({1.5, 1.5, 1.5}, 1).status, GoalGenerator::Status::NoGoalExists);
    // Open one face: now goals exist.
    auto open = makeMap(buildTree(1.0, {10, 10, 6}, shell(true)), {10, 10, 6});
    GoalGenerator gen2(open, std::make_shared<LidarModel>(6.0, 2.5, 0.1), goals(10));
    const auto r = gen2.generate({1.5, 1.5, 1.5}, 1);
    EXPECT_NE(r.status, GoalGenerator::Status::NoGoalExists);
    EXPECT_FALSE(r.goals.empty());
}

TEST(GoalGenerator, NoGoalWhenFrontiersAreVisibleOnlyFromWhereTheRobotDoesNotFit)
{
    // A single unknown voxel in free space; with r_s = 1 m every position that sees it is within 1.06 m of
    // it, and the robot (radius 1.2 m, unknown space blocks) does not fit there.
    using namespace errt::test;
    auto tree =
        buildTree(1.0, {12, 12, 6}, [](int x, int y, int z) { return x == 6 && y == 6 && z == 3 ? kUnk : kFree; });
    auto map = makeMap(tree, {12, 12, 6}, 1.2);
    GoalGenerator::Options o = goals(5);
    o.maxAttempts = 500;
    GoalGenerator gen(map, std::make_shared<LidarModel>(1.0, kFov, 0.1), o);
    EXPECT_EQ(gen.visibility().frontierCount(), 1u);
    const auto r = gen.generate({2.0, 2.0, 2.0}, 3);
    EXPECT_EQ(r.status, GoalGenerator::Status::NoGoalExists);
    EXPECT_TRUE(r.exhaustive);
    EXPECT_EQ(r.attempts, 500u);
    EXPECT_GT(r.centresScanned, 0u);
}

TEST(GoalGenerator, ExhaustiveScanFindsRareViewpoints)
{
    // One unknown voxel seen only from a small region; one random attempt cannot be relied upon, the scan of
    // voxel centres then supplies goals.
    using namespace errt::test;
    auto tree =
        buildTree(1.0, {30, 30, 4}, [](int x, int y, int z) { return x == 20 && y == 20 && z == 1 ? kUnk : kFree; });
    auto map = makeMap(tree, {30, 30, 4}, 0.3);
    GoalGenerator::Options o = goals(3);
    o.maxAttempts = 1;
    GoalGenerator gen(map, std::make_shared<LidarModel>(1.5, kFov, 0.1), o);
    const auto r = gen.generate({2.5, 2.5, 1.5}, 11);
    ASSERT_FALSE(r.goals.empty());
    EXPECT_TRUE(r.exhaustive);
    const errt::test::ReferenceLidar ref{1.5, kFov, 0.1};
    for (const auto &g : r.goals)
    {
        EXPECT_FALSE(errt::test::referenceVisible(*map, ref, g).empty());
        EXPECT_TRUE(map->isSphereFree(g));
    }
}

TEST(GoalGenerator, GoalsTooCloseToTheRobotArePartialNotComplete)
{
    using namespace errt::test;
    auto tree =
        buildTree(1.0, {10, 10, 4}, [](int x, int y, int z) { return x == 5 && y == 5 && z == 1 ? kUnk : kFree; });
    auto map = makeMap(tree, {10, 10, 4});
    GoalGenerator::Options o = goals(5, 50.0);
    o.maxAttempts = 300;
    GoalGenerator gen(map, std::make_shared<LidarModel>(), o);
    const auto r = gen.generate({5.0, 5.0, 1.5}, 2);
    EXPECT_EQ(r.status, GoalGenerator::Status::Partial);
    EXPECT_TRUE(r.goals.empty());
}

TEST(GoalGenerator, SpacingLimitsTheNumberOfGoals)
{
    using namespace errt::test;
    auto tree =
        buildTree(1.0, {6, 6, 3}, [](int x, int y, int z) { return x == 3 && y == 3 && z == 1 ? kUnk : kFree; });
    auto map = makeMap(tree, {6, 6, 3});
    GoalGenerator::Options o = goals(40, 0.0, 2.5);
    o.maxAttempts = 2000;
    GoalGenerator gen(map, std::make_shared<LidarModel>(), o);
    const auto r = gen.generate({0.5, 0.5, 1.5}, 4);
    EXPECT_EQ(r.status, GoalGenerator::Status::Partial);
    EXPECT_GE(r.goals.size(), 2u);
    EXPECT_LT(r.goals.size(), 40u);
    EXPECT_EQ(r.attempts, 2000u);
    for (std::size_t i = 0; i < r.goals.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            EXPECT_GE((r.goals[i] - r.goals[j]).norm(), 2.5);
}

TEST(GoalGenerator, LocalBoxAndFallback)
{
    // A long free corridor; unknown voxels only at the far end (x = 38).
    auto tree = errt::test::makeTree(1.0);
    errt::test::fillBox(*tree, {0, 0, 0}, {38, 5, 3}, false);
    auto map = makeMap(tree, {40, 5, 3});
    auto sensor = std::make_shared<LidarModel>(4.0, kFov, 0.1);
    GoalGenerator::Options o = goals(8);
    o.useLocalBox = true;
    o.localBoxHalfExtent = Vector3d(5, 5, 5);
    o.maxAttempts = 400;
    GoalGenerator gen(map, sensor, o);
    // Near the end: every goal inside the local box, no fallback.
    const Vector3d nearEnd(34.5, 2.5, 1.5);
    auto r = gen.generate(nearEnd, 5);
    EXPECT_EQ(r.status, GoalGenerator::Status::Ok);
    EXPECT_FALSE(r.usedFallback);
    for (const auto &g : r.goals)
        EXPECT_LE((g - nearEnd).cwiseAbs().maxCoeff(), 5.0);
    // At the start: the box sees nothing, the whole map is searched.
    const Vector3d start(2.5, 2.5, 1.5);
    r = gen.generate(start, 5);
    EXPECT_TRUE(r.usedFallback);
    EXPECT_EQ(r.status, GoalGenerator::Status::Ok);
    for (const auto &g : r.goals)
        EXPECT_GT(g.x(), 30.0);
    EXPECT_LE(r.attempts, 2 * o.maxAttempts);
}

TEST(GoalGenerator, BadParametersGiveClearErrors)
{
    GoalGenerator::Options o;
    o.goalCount = 0;
    expectBad(o, "goalCount");
    o = GoalGenerator::Options();
    o.minRobotDistance = -1;
    expectBad(o, "minRobotDistance");
    o.minRobotDistance = std::nan("");
    expectBad(o, "minRobotDistance");
    o = GoalGenerator::Options();
    o.minGoalSpacing = -0.5;
    expectBad(o, "minGoalSpacing");
    o = GoalGenerator::Options();
    o.useLocalBox = true;
    o.localBoxHalfExtent = Vector3d(5, 0, 5);
    expectBad(o, "localBoxHalfExtent");
    o.localBoxHalfExtent = Vector3d(5, std::nan(""), 5);
    expectBad(o, "localBoxHalfExtent");
    o = GoalGenerator::Options();
    o.maxAttempts = 0;
    expectBad(o, "maxAttempts");
    EXPECT_TRUE(GoalGenerator::Options().validate().empty());

    auto tree = errt::test::makeTree(1.0);
    errt::test::fillBox(*tree, {0, 0, 0}, {4, 4, 4}, false);
    auto map = makeMap(tree, {4, 4, 4});
    GoalGenerator gen(map, std::make_shared<LidarModel>());
    EXPECT_THROW(gen.generate(Vector3d(std::nan(""), 0, 0), 1), errt::Exception);
    EXPECT_THROW(GoalGenerator(std::shared_ptr<const errt::SensorVisibility>()), errt::Exception);
    EXPECT_STREQ(errt::toString(GoalGenerator::Status::NoGoalExists), "no_goal_exists");
}
