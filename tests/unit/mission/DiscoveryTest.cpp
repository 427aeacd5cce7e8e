// Discovery rules (range, line of sight, field of view), the discoverable set and coverage accounting.

#include <errt/Exception.h>
#include <errt/mission/DiscoverableSpace.h>
#include <errt/mission/DiscoverySimulator.h>
#include <errt/mission/WorldIndex.h>
#include <errt/planners/ExplorationProblem.h>
#include <errt/sensor/LidarModel.h>
#include <errt/world/CaveGenerator.h>
#include <errt/world/CaveOptions.h>
#include <errt/world/VoxelGrid.h>
#include <errt/world/World.h>

#include <octomap/OcTree.h>

#include <gtest/gtest.h>

#include "ExpectThrow.h"
#include "TestMaps.h"

#include <cmath>
#include <memory>
#include <random>
#include <string>

namespace
{
    using errt::test::fillBox;
    using errt::test::makeTree;
    using errt::test::setVoxel;

    /** A world of @p dims voxels of 1 m, all rock except the free boxes given as [lo, hi) pairs. */
    errt::World rockWorld(const Eigen::Vector3i &dims,
                          const std::vector<std::pair<Eigen::Vector3i, Eigen::Vector3i>> &freeBoxes)
    {
        auto tree = makeTree(1.0);
        fillBox(*tree, Eigen::Vector3i::Zero(), dims, true);
        for (const auto &b : freeBoxes)
            fillBox(*tree, b.first, b.second, false);
        errt::Bounds bounds;
        bounds.max = dims.cast<double>();
        return errt::World(tree, bounds);
    }

    /** A straight free corridor along x at y = 1, z = 1 of @p length voxels; rock at x = each of @p walls. */
    errt::World corridor(int length, const std::vector<int> &walls = {})
    {
        auto tree = makeTree(1.0);
        fillBox(*tree, Eigen::Vector3i::Zero(), Eigen::Vector3i(length, 3, 3), true);
        fillBox(*tree, Eigen::Vector3i(0, 1, 1), Eigen::Vector3i(length, 2, 2), false);
        for (int x : walls)
            setVoxel(*tree, x, 1, 1, true);
        errt::Bounds bounds;
        bounds.max = Eigen::Vector3d(length, 3, 3);
        return errt::World(tree, bounds);
    }

    std::shared_ptr<const errt::SensorModel> lidar(double range)
    {
        return std::make_shared<errt::LidarModel>(range);
    }

    /** State of the known map at @p p: -1 unknown, 0 free, 1 occupied. */
    int knownState(const octomap::OcTree &tree, const Eigen::Vector3d &p)
    {
        const octomap::OcTreeNode *n = tree.search(p.x(), p.y(), p.z());
        if (!n)
            return -1;
        return tree.isNodeOccupied(n) ? 1 : 0;
    }

    std::size_t corridorIndex(const errt::DiscoverySimulator &sim, int x)
    {
        return sim.index().linearIndex(Eigen::Vector3i(x, 1, 1));
    }

    using errt::test::expectThrowMentioning;
}  // namespace

TEST(WorldIndex, MatchesTheWorldGrid)
{
    const errt::World world = corridor(10);
    const errt::WorldIndex index(world);
    const errt::VoxelGrid grid = world.toGrid();
    EXPECT_EQ(index.dims(), grid.dims());
    EXPECT_TRUE(index.origin().isApprox(grid.origin()));
    EXPECT_EQ(index.size(), 90u);
    const Eigen::Vector3i v(7, 2, 1);
    EXPECT_EQ(index.linearIndex(v), 7u + 10u * (2u + 3u * 1u));
    EXPECT_EQ(index.voxelAt(index.linearIndex(v)), v);
    EXPECT_EQ(index.voxelOf(index.centerOf(v)), v);
    EXPECT_EQ(index.linearIndex(v), grid.linearIndex(v));
}

TEST(DiscoverySimulator, RangeIsClosedAtTheSensorRange)
{
    const errt::World world = corridor(12);
    // Range 7 m (r_s + 1): the centre of voxel 8 (x = 8.5) is 7.05 m from x = 1.45, 6.95 m from x = 1.55.
    {
        errt::DiscoverySimulator sim(world, lidar(7.0), nullptr);
        EXPECT_GT(sim.observe(Eigen::Vector3d(1.45, 1.5, 1.5)), 0u);
        EXPECT_TRUE(sim.isKnown(corridorIndex(sim, 7)));
        EXPECT_FALSE(sim.isKnown(corridorIndex(sim, 8)));
        EXPECT_EQ(knownState(*sim.knownMap(), Eigen::Vector3d(8.5, 1.5, 1.5)), -1);
    }
    {
        errt::DiscoverySimulator sim(world, lidar(7.0), nullptr);
        sim.observe(Eigen::Vector3d(1.55, 1.5, 1.5));
        EXPECT_TRUE(sim.isKnown(corridorIndex(sim, 8)));
        EXPECT_FALSE(sim.isKnown(corridorIndex(sim, 9)));
        EXPECT_EQ(knownState(*sim.knownMap(), Eigen::Vector3d(8.5, 1.5, 1.5)), 0);
    }
}

TEST(DiscoverySimulator, WallIsRevealedButNotWhatLiesBehind)
{
    const errt::World world = corridor(10, {5});
    errt::DiscoverySimulator sim(world, lidar(7.0), nullptr);
    sim.observe(Eigen::Vector3d(0.5, 1.5, 1.5));
    EXPECT_TRUE(sim.isKnown(corridorIndex(sim, 4)));
    EXPECT_TRUE(sim.isKnown(corridorIndex(sim, 5)));
    EXPECT_FALSE(sim.isKnown(corridorIndex(sim, 6)));
    EXPECT_EQ(knownState(*sim.knownMap(), Eigen::Vector3d(4.5, 1.5, 1.5)), 0);
    EXPECT_EQ(knownState(*sim.knownMap(), Eigen::Vector3d(5.5, 1.5, 1.5)), 1);
    EXPECT_EQ(knownState(*sim.knownMap(), Eigen::Vector3d(6.5, 1.5, 1.5)), -1);
    // The rock beside the corridor at the sensor is seen (face neighbours), not the rock beyond it.
    EXPECT_TRUE(sim.isKnown(sim.index().linearIndex(Eigen::Vector3i(0, 0, 1))));
    // A second scan from the same place finds nothing new.
    EXPECT_EQ(sim.observe(Eigen::Vector3d(0.5, 1.5, 1.5)), 0u);
}

TEST(DiscoverySimulator, VerticalFieldOfViewIsRespected)
{
    // An open 7 x 7 x 7 room of free voxels inside a rock shell.
    const errt::World world =
        rockWorld(Eigen::Vector3i(9, 9, 9), {{Eigen::Vector3i(1, 1, 1), Eigen::Vector3i(8, 8, 8)}});
    errt::DiscoverySimulator sim(world, std::make_shared<errt::LidarModel>(7.0, 32.0 * M_PI / 180.0, 0.1), nullptr);
    const Eigen::Vector3d s(4.5, 4.5, 4.5);
    sim.observe(s);
    const errt::WorldIndex &ix = sim.index();
    EXPECT_TRUE(sim.isKnown(ix.linearIndex(Eigen::Vector3i(4, 4, 4))));  // own voxel (rho = 0, dz = 0)
    EXPECT_TRUE(sim.isKnown(ix.linearIndex(Eigen::Vector3i(6, 4, 4))));  // level, 2 m away
    // 2 m away horizontally, 1 m up: |dz| = 1 > 2 tan(16 deg) + 0.05 = 0.62.
    EXPECT_FALSE(sim.isKnown(ix.linearIndex(Eigen::Vector3i(6, 4, 5))));
    // Straight above: rho = 0, dz = 2.
    EXPECT_FALSE(sim.isKnown(ix.linearIndex(Eigen::Vector3i(4, 4, 6))));
    // 4 m away, 1 m up: 1 <= 4 tan(16 deg) + 0.05 = 1.2.
    EXPECT_TRUE(sim.isKnown(ix.linearIndex(Eigen::Vector3i(8, 4, 5))));
    EXPECT_EQ(knownState(*sim.knownMap(), ix.centerOf(Eigen::Vector3i(8, 4, 5))), 1);  // the shell
}

TEST(DiscoverySimulator, RevealAroundIgnoresLineOfSight)
{
    const errt::World world = corridor(10, {5});
    errt::DiscoverySimulator sim(world, lidar(7.0), nullptr);
    // Centres within 1.5 m of (5.5, 1.5, 1.5): the 3 x 3 x 3 block around it (corner distance sqrt(3) > 1.5 excluded).
    const std::size_t n = sim.revealAround(Eigen::Vector3d(5.5, 1.5, 1.5), 1.5);
    EXPECT_EQ(n, 27u - 8u);
    EXPECT_EQ(sim.knownCount(), n);
    EXPECT_TRUE(sim.isKnown(corridorIndex(sim, 6)));
    EXPECT_FALSE(sim.isKnown(corridorIndex(sim, 7)));
    EXPECT_EQ(sim.revealAround(Eigen::Vector3d(5.5, 1.5, 1.5), 1.5), 0u);
    EXPECT_EQ(sim.coverage(), 0.0);  // no discoverable set
    EXPECT_EQ(sim.discoveredCount(), 0u);
}

TEST(DiscoverySimulator, RejectsBadInput)
{
    const errt::World world = corridor(10);
    expectThrowMentioning([&] { errt::DiscoverySimulator(world, nullptr, nullptr); }, "sensor");
    errt::DiscoverySimulator sim(world, lidar(7.0), nullptr);
    expectThrowMentioning([&] { sim.observe(Eigen::Vector3d(NAN, 1.5, 1.5)); }, "position");
    expectThrowMentioning([&] { sim.revealAround(Eigen::Vector3d(1, 1, 1), -1.0); }, "radius -1 must");
    expectThrowMentioning([&] { sim.revealAround(Eigen::Vector3d(INFINITY, 1, 1), 1.0); }, "centre");
    // A discoverable set of another world.
    const errt::World other = corridor(12);
    auto d =
        std::make_shared<errt::DiscoverableSpace>(other, errt::LidarModel(7.0), Eigen::Vector3d(0.5, 1.5, 1.5), 0.3);
    expectThrowMentioning([&] { errt::DiscoverySimulator(world, lidar(7.0), d); }, "discoverable");
}

TEST(DiscoverableSpace, RejectsBadInputByName)
{
    const errt::World world = corridor(10);
    const errt::LidarModel sensor(7.0);
    const Eigen::Vector3d ok(0.5, 1.5, 1.5);
    expectThrowMentioning([&] { errt::DiscoverableSpace(world, sensor, Eigen::Vector3d(NAN, 1, 1), 0.3); }, "start");
    expectThrowMentioning([&] { errt::DiscoverableSpace(world, sensor, Eigen::Vector3d(20, 1.5, 1.5), 0.3); },
                          "outside");
    expectThrowMentioning([&] { errt::DiscoverableSpace(world, sensor, Eigen::Vector3d(0.5, 0.5, 1.5), 0.3); },
                          "not free");
    expectThrowMentioning([&] { errt::DiscoverableSpace(world, sensor, ok, 0.0); }, "robotRadius");
    expectThrowMentioning([&] { errt::DiscoverableSpace(world, sensor, ok, NAN); }, "robotRadius");
    expectThrowMentioning([&] { errt::DiscoverableSpace(world, sensor, ok, 0.6); }, "not free");  // too fat
    // Numbers appear as written (0.6), not as std::to_string prints them (0.600000).
    expectThrowMentioning([&] { errt::DiscoverableSpace(world, sensor, ok, 0.6); }, "radius 0.6 at the start");
}

TEST(DiscoverableSpace, UnreachablePocketIsNotDiscoverable)
{
    // A 4 x 4 room (z = 1) and, separated by 1 m of rock, a sealed free pocket at (7, 2, 1).
    const errt::World world = rockWorld(
        Eigen::Vector3i(9, 6, 3),
        {{Eigen::Vector3i(1, 1, 1), Eigen::Vector3i(5, 5, 2)}, {Eigen::Vector3i(7, 2, 1), Eigen::Vector3i(8, 3, 2)}});
    const errt::DiscoverableSpace space(world, errt::LidarModel(7.0), Eigen::Vector3d(1.5, 1.5, 1.5), 0.3);
    const errt::WorldIndex &ix = space.index();
    EXPECT_EQ(space.voxelCount(), 9u * 6u * 3u);
    EXPECT_EQ(space.reachableCount(), 16u);
    EXPECT_EQ(space.freeCount(), 16u);
    EXPECT_FALSE(space.isReachable(ix.linearIndex(Eigen::Vector3i(7, 2, 1))));
    EXPECT_FALSE(space.contains(ix.linearIndex(Eigen::Vector3i(7, 2, 1))));
    EXPECT_TRUE(space.contains(ix.linearIndex(Eigen::Vector3i(5, 2, 1))));   // the room's wall
    EXPECT_FALSE(space.contains(ix.linearIndex(Eigen::Vector3i(6, 2, 1))));  // rock behind it
    EXPECT_TRUE(space.contains(ix.linearIndex(Eigen::Vector3i(2, 2, 1))));
    EXPECT_FALSE(space.contains(ix.size()));
    EXPECT_GT(space.size(), space.freeCount());
}

TEST(DiscoverableSpace, CoverageReachesOneOnlyWhenEverythingDiscoverableIsKnown)
{
    // An L-shaped cave with a wall stub, so that no single position sees everything.
    const errt::World world =
        rockWorld(Eigen::Vector3i(12, 12, 4), {{Eigen::Vector3i(1, 1, 1), Eigen::Vector3i(11, 3, 3)},
                                               {Eigen::Vector3i(8, 3, 1), Eigen::Vector3i(11, 11, 3)},
                                               {Eigen::Vector3i(1, 8, 1), Eigen::Vector3i(8, 11, 2)}});
    auto sensor = lidar(7.0);
    const Eigen::Vector3d start(1.5, 1.5, 1.5);
    auto space = std::make_shared<errt::DiscoverableSpace>(world, *sensor, start, 0.3);
    ASSERT_GT(space->size(), 0u);
    errt::DiscoverySimulator sim(world, sensor, space);
    sim.revealAround(start, 1.0);
    sim.observe(start);
    const errt::WorldIndex &ix = space->index();
    auto allKnown = [&] {
        for (std::size_t i = 0; i < ix.size(); ++i)
            if (space->contains(i) && !sim.isKnown(i))
                return false;
        return true;
    };
    const std::vector<Eigen::Vector3d> positions = space->reachablePositions();
    ASSERT_EQ(positions.size(), space->reachableCount());
    for (const Eigen::Vector3d &p : positions)
    {
        EXPECT_EQ(sim.coverage() == 1.0, allKnown());
        EXPECT_LT(sim.coverage(), 1.0 + 1e-12);
        sim.observe(p);
    }
    EXPECT_DOUBLE_EQ(sim.coverage(), 1.0);
    EXPECT_EQ(sim.discoveredCount(), space->size());
    EXPECT_TRUE(allKnown());
    EXPECT_GE(sim.knownCount(), sim.discoveredCount());
}

TEST(DiscoverableSpace, EqualsWhatScansFromEveryReachablePositionReveal)
{
    // Random rock at 1 m: the discoverable set (searched voxel by voxel, nearest positions first, with the
    // exposed-rock shortcut) must equal the union of full scans from the start and every reachable centre.
    for (std::uint32_t seed = 1; seed <= 4; ++seed)
    {
        auto tree = errt::test::randomTree(1.0, Eigen::Vector3i(10, 10, 5), 0.3, 0.0, seed);
        const Eigen::Vector3i s(5, 5, 2);
        fillBox(*tree, s - Eigen::Vector3i::Ones(), s + Eigen::Vector3i(2, 2, 2), false);
        errt::Bounds bounds;
        bounds.max = Eigen::Vector3d(10, 10, 5);
        const errt::World world(tree, bounds);
        auto sensor = std::make_shared<errt::LidarModel>(4.0, 60.0 * M_PI / 180.0, 0.1);
        const Eigen::Vector3d start(5.5, 5.5, 2.5);
        auto space = std::make_shared<errt::DiscoverableSpace>(world, *sensor, start, 0.3);
        errt::DiscoverySimulator sim(world, sensor, space);
        const errt::WorldIndex &ix = space->index();
        sim.observe(start);
        for (const Eigen::Vector3d &p : space->reachablePositions())
            sim.observe(p);
        std::size_t mismatches = 0;
        for (std::size_t i = 0; i < ix.size(); ++i)
            mismatches += sim.isKnown(i) != space->contains(i);
        EXPECT_EQ(mismatches, 0u) << "seed " << seed;
        EXPECT_EQ(sim.knownCount(), space->size()) << "seed " << seed;
        EXPECT_DOUBLE_EQ(sim.coverage(), 1.0) << "seed " << seed;
    }
}

TEST(DiscoverableSpace, EqualsFullScansOnTheHalfVoxelLattice)
{
    // 0.5 m voxels and a 0.4 m robot: positions on the half-voxel lattice (faces, edges, corners), where rays run
    // exactly along voxel faces and through edges.
    for (std::uint32_t seed = 11; seed <= 13; ++seed)
    {
        auto tree = errt::test::randomTree(0.5, Eigen::Vector3i(16, 16, 8), 0.15, 0.0, seed);
        fillBox(*tree, Eigen::Vector3i(5, 5, 2), Eigen::Vector3i(11, 11, 6), false);
        errt::Bounds bounds;
        bounds.max = Eigen::Vector3d(8, 8, 4);
        const errt::World world(tree, bounds);
        auto sensor = std::make_shared<errt::LidarModel>(3.0, 50.0 * M_PI / 180.0, 0.1);
        const Eigen::Vector3d start(4.0, 4.0, 2.0);
        auto space = std::make_shared<errt::DiscoverableSpace>(world, *sensor, start, 0.4);
        ASSERT_DOUBLE_EQ(space->positionSpacing(), 0.25);
        errt::DiscoverySimulator sim(world, sensor, space);
        sim.observe(start);
        for (const Eigen::Vector3d &p : space->reachablePositions())
            sim.observe(p);
        std::size_t mismatches = 0;
        for (std::size_t i = 0; i < space->voxelCount(); ++i)
            mismatches += sim.isKnown(i) != space->contains(i);
        EXPECT_EQ(mismatches, 0u) << "seed " << seed;
        EXPECT_GT(space->reachableCount(), 100u) << "seed " << seed;
    }
}

TEST(DiscoverableSpace, NarrowPassagesAtFineResolutionAreReachable)
{
    // 0.5 m voxels, robot radius 0.4: no voxel centre of a 1 m (two-voxel) passage is 0.4 m from its walls, but the
    // passage's centre line is, so the half-voxel lattice is used and the far room is reached through it.
    auto tree = makeTree(0.5);
    fillBox(*tree, Eigen::Vector3i::Zero(), Eigen::Vector3i(24, 10, 8), true);
    fillBox(*tree, Eigen::Vector3i(1, 1, 1), Eigen::Vector3i(7, 9, 7), false);    // room A
    fillBox(*tree, Eigen::Vector3i(7, 4, 2), Eigen::Vector3i(17, 6, 4), false);   // 5 m passage, 1 x 1 m
    fillBox(*tree, Eigen::Vector3i(17, 1, 1), Eigen::Vector3i(23, 9, 7), false);  // room B
    errt::Bounds bounds;
    bounds.max = Eigen::Vector3d(12, 5, 4);
    const errt::World world(tree, bounds);
    const errt::DiscoverableSpace space(world, errt::LidarModel(7.0), Eigen::Vector3d(2.0, 2.5, 2.0), 0.4);
    EXPECT_DOUBLE_EQ(space.positionSpacing(), 0.25);
    const errt::WorldIndex &ix = space.index();
    const std::size_t farRoom = ix.linearIndex(Eigen::Vector3i(21, 2, 2));  // 3 m beyond the passage's far end
    EXPECT_TRUE(space.contains(farRoom));
    bool reachedB = false;
    for (const Eigen::Vector3d &p : space.reachablePositions())
    {
        reachedB = reachedB || p.x() > 9.0;
        EXPECT_NEAR(std::fmod(p.x(), 0.25), 0.0, 1e-9);
    }
    EXPECT_TRUE(reachedB);
    EXPECT_FALSE(space.isReachable(ix.linearIndex(Eigen::Vector3i(10, 4, 2))));  // a passage voxel's centre
}

TEST(DiscoverableSpace, PaperCave)
{
    const errt::World world = errt::CaveGenerator(errt::CaveOptions::paperCave(1)).generate();
    const Eigen::Vector3d start(10.5, 17.5, 1.5);
    const errt::DiscoverableSpace space(world, errt::LidarModel(7.0), start, 0.4);
    EXPECT_GT(space.reachableCount(), 0u);
    EXPECT_LE(space.reachableCount(), world.counts().free);
    EXPECT_LE(space.freeCount(), world.counts().free);
    EXPECT_GT(space.size(), space.freeCount());
    EXPECT_TRUE(space.contains(space.linearIndex(space.voxelOf(start))));
    EXPECT_TRUE(space.isReachable(space.linearIndex(space.voxelOf(start))));
}

TEST(DiscoverySimulator, KnownMapPlansAtTheCaveStart)
{
    const errt::World world = errt::CaveGenerator(errt::CaveOptions::paperCave(1)).generate();
    const Eigen::Vector3d start(10.5, 17.5, 1.5);
    auto sensor = lidar(7.0);
    auto space = std::make_shared<errt::DiscoverableSpace>(world, *sensor, start, 0.4);
    errt::DiscoverySimulator sim(world, sensor, space);
    sim.revealAround(start, 1.5);
    sim.observe(start);
    EXPECT_GT(sim.coverage(), 0.0);
    EXPECT_LT(sim.coverage(), 1.0);

    errt::ExplorationProblem problem;
    errt::ExplorationProblem::Parameters p;
    p.iter = 1000;
    p.nGoal = 20;
    p.nP = 20;
    const auto r = problem.solve(sim.knownMap(), world.bounds(), errt::ExplorationProblem::uavState(start), p);
    EXPECT_EQ(r.outcome, errt::ExplorationProblem::Outcome::Selected) << r.message;
    EXPECT_FALSE(r.path.empty());
}
