#include "WorldTestHelpers.h"

#include <errt/Exception.h>
#include <errt/world/CaveGenerator.h>
#include <errt/world/CaveOptions.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

using errt::CaveGenerator;
using errt::CaveLayout;
using errt::CaveOptions;
using errt::VoxelBox;
using errt::VoxelGrid;
using errt::VoxelState;

namespace
{
    // Distance from p to the nearest voxel that is not free, the outside of the grid counting as solid.
    double bruteForceClearance(const VoxelGrid &grid, const Eigen::Vector3d &p)
    {
        const errt::Bounds b = grid.bounds();
        double best = std::numeric_limits<double>::infinity();
        for (int a = 0; a < 3; ++a)
            best = std::min({best, p[a] - b.min[a], b.max[a] - p[a]});
        for (std::size_t i = 0; i < grid.size(); ++i)
        {
            if (grid.data()[i] == static_cast<std::uint8_t>(VoxelState::Free))
                continue;
            const Eigen::Vector3d lo = grid.centerOf(grid.voxelAt(i)).array() - 0.5 * grid.resolution();
            const Eigen::Vector3d hi = lo.array() + grid.resolution();
            best = std::min(best, (p - p.cwiseMax(lo).cwiseMin(hi)).norm());
        }
        return best;
    }

    bool allFree(const VoxelGrid &grid, const VoxelBox &box)
    {
        for (int z = box.min.z(); z <= box.max.z(); ++z)
            for (int y = box.min.y(); y <= box.max.y(); ++y)
                for (int x = box.min.x(); x <= box.max.x(); ++x)
                    if (grid.state(Eigen::Vector3i(x, y, z)) != VoxelState::Free)
                        return false;
        return true;
    }

    const VoxelGrid &largeGrid(CaveLayout *layout = nullptr)
    {
        static CaveLayout l;
        static const VoxelGrid g = CaveGenerator(CaveOptions::largeBenchmark(1)).generateGrid(&l);
        if (layout)
            *layout = l;
        return g;
    }
}  // namespace

TEST(CaveGenerator, PaperCaveHasThePapersBoxAndResolution)
{
    const errt::World world = CaveGenerator(CaveOptions::paperCave()).generate();
    EXPECT_EQ(world.resolution(), 1.0);
    EXPECT_EQ(world.bounds().min, Eigen::Vector3d(0, 0, 0));
    EXPECT_EQ(world.bounds().max, Eigen::Vector3d(27, 27, 4));
    EXPECT_EQ(world.dims(), Eigen::Vector3i(27, 27, 4));
    EXPECT_EQ(world.counts().total(), 27u * 27u * 4u);
    EXPECT_EQ(world.counts().unknown, 0u);
    EXPECT_EQ(world.filledUnknownVoxels(), 0u);
    EXPECT_GT(world.counts().free, 300u);
    EXPECT_GT(world.counts().occupied, 300u);
    ASSERT_TRUE(world.start().has_value());
    EXPECT_NE(world.description().find("seed=1"), std::string::npos);
    // Outside the box is solid.
    EXPECT_EQ(world.state(Eigen::Vector3d(-0.5, 5, 1)), VoxelState::Occupied);
    EXPECT_EQ(world.state(Eigen::Vector3d(5, 5, 4.5)), VoxelState::Occupied);
}

TEST(CaveGenerator, StartIsAFreeVoxelCentreWithClearanceInRoomZero)
{
    for (std::uint64_t seed = 1; seed <= 20; ++seed)
    {
        CaveLayout layout;
        const VoxelGrid grid = CaveGenerator(CaveOptions::paperCave(seed)).generateGrid(&layout);
        SCOPED_TRACE("seed " + std::to_string(seed));
        EXPECT_EQ(grid.state(layout.startVoxel), VoxelState::Free);
        EXPECT_EQ(layout.start, grid.centerOf(layout.startVoxel));
        EXPECT_DOUBLE_EQ(layout.start.z(), 1.5);
        EXPECT_TRUE(layout.chambers.front().box.contains(layout.startVoxel));
        EXPECT_FALSE(layout.chambers.front().isVoid);
        EXPECT_GE(bruteForceClearance(grid, layout.start), 0.4);
    }
}

TEST(CaveGenerator, AllFreeSpaceIsConnectedToTheStart)
{
    for (std::uint64_t seed = 1; seed <= 40; ++seed)
    {
        CaveLayout layout;
        const VoxelGrid grid = CaveGenerator(CaveOptions::paperCave(seed)).generateGrid(&layout);
        const std::vector<bool> reached = errt::test::floodFill(grid, layout.startVoxel);
        std::size_t unreached = 0;
        for (std::size_t i = 0; i < grid.size(); ++i)
            if (grid.data()[i] == static_cast<std::uint8_t>(VoxelState::Free) && !reached[i])
                ++unreached;
        EXPECT_EQ(unreached, 0u) << "seed " << seed;
        EXPECT_EQ(layout.removedVoxels, 0u) << "seed " << seed << ": the layout itself should be connected";
    }
}

TEST(CaveGenerator, SameSeedSameWorldDifferentSeedsDiffer)
{
    errt::test::TempDir dir;
    const CaveGenerator a(CaveOptions::paperCave(7)), b(CaveOptions::paperCave(7)), c(CaveOptions::paperCave(8));
    const VoxelGrid ga = a.generateGrid(), gb = b.generateGrid(), gc = c.generateGrid();
    EXPECT_TRUE(ga == gb);
    EXPECT_FALSE(ga == gc);
    a.generate().save(dir.file("a.bt"));
    b.generate().save(dir.file("b.bt"));
    c.generate().save(dir.file("c.bt"));
    const std::string fa = errt::test::readBytes(dir.file("a.bt"));
    EXPECT_FALSE(fa.empty());
    EXPECT_EQ(fa, errt::test::readBytes(dir.file("b.bt")));
    EXPECT_NE(fa, errt::test::readBytes(dir.file("c.bt")));
    // The world built from the grid holds exactly that grid.
    EXPECT_TRUE(a.generate().toGrid() == ga);
}

TEST(CaveGenerator, RoomsVoidNooksAndPassagesFollowTheDocumentedRules)
{
    for (std::uint64_t seed = 1; seed <= 20; ++seed)
    {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const CaveOptions options = CaveOptions::paperCave(seed);
        CaveLayout layout;
        const VoxelGrid grid = CaveGenerator(options).generateGrid(&layout);

        // Chambers: 5 rooms 4-7 m wide and 2-4 m tall, then one void larger than every room.
        ASSERT_EQ(layout.chambers.size(), 6u);
        std::size_t largestRoom = 0;
        for (std::size_t i = 0; i < layout.chambers.size(); ++i)
        {
            const auto &c = layout.chambers[i];
            const Eigen::Vector3i e = c.box.extent();
            EXPECT_EQ(c.isVoid, i == 5);
            if (!c.isVoid)
            {
                EXPECT_TRUE(allFree(grid, c.box));
                EXPECT_GE(e.x(), 4);
                EXPECT_LE(e.x(), 7);
                EXPECT_GE(e.y(), 4);
                EXPECT_LE(e.y(), 7);
                EXPECT_GE(e.z(), 2);
                EXPECT_LE(e.z(), 4);
                largestRoom = std::max(largestRoom, c.box.volume());
            }
        }
        const auto &theVoid = layout.chambers.back();
        EXPECT_EQ(theVoid.box.extent(), Eigen::Vector3i(10, 10, 4));
        EXPECT_GT(theVoid.box.volume(), largestRoom);
        EXPECT_EQ(layout.chambers.front().box.min.z(), 0);

        // Pillars: rock columns inside the void; the rest of the void is free.
        EXPECT_LE(layout.pillars.size(), 2u);
        for (int z = theVoid.box.min.z(); z <= theVoid.box.max.z(); ++z)
            for (int y = theVoid.box.min.y(); y <= theVoid.box.max.y(); ++y)
                for (int x = theVoid.box.min.x(); x <= theVoid.box.max.x(); ++x)
                {
                    const Eigen::Vector3i v(x, y, z);
                    const bool pillar = std::any_of(layout.pillars.begin(), layout.pillars.end(),
                                                    [&](const VoxelBox &p) { return p.contains(v); });
                    EXPECT_EQ(grid.state(v), pillar ? VoxelState::Occupied : VoxelState::Free);
                }

        // Passages: a spanning tree (5 edges) plus 2 extra; every segment free and at least 1 m across.
        EXPECT_EQ(layout.passages.size(), 7u);
        for (const auto &p : layout.passages)
            for (const VoxelBox &s : p.segments)
            {
                EXPECT_TRUE(allFree(grid, s));
                EXPECT_GE(s.extent().minCoeff(), 1);
            }

        // Nooks: 6 pockets (straight, or around a corner where one fits) at the top of a chamber at least 3 m
        // tall, at least 2 m above its floor, entered through one voxel face only.
        ASSERT_EQ(layout.nooks.size(), 6u);
        EXPECT_GE(std::count_if(layout.nooks.begin(), layout.nooks.end(), [](const auto &n) { return n.corner; }), 1);
        for (std::size_t k = 0; k < layout.nooks.size(); ++k)
        {
            const auto &nook = layout.nooks[k];
            ASSERT_EQ(nook.blocks.size(), nook.corner ? 2u : 1u);
            const VoxelBox &room = layout.chambers[static_cast<std::size_t>(nook.chamber)].box;
            auto inNook = [&](const Eigen::Vector3i &v) {
                return std::any_of(nook.blocks.begin(), nook.blocks.end(),
                                   [&](const VoxelBox &b) { return b.contains(v); });
            };
            int openFaces = 0;
            for (std::size_t bi = 0; bi < nook.blocks.size(); ++bi)
            {
                const VoxelBox &b = nook.blocks[bi];
                EXPECT_EQ(b.volume(), 1u);
                EXPECT_TRUE(allFree(grid, b));
                EXPECT_EQ(b.max.z(), room.max.z());
                EXPECT_GE(b.min.z() - room.min.z(), 2);
                EXPECT_FALSE(room.contains(b.min));
                int blockOpen = 0;
                for (int f = 0; f < 6; ++f)
                {
                    Eigen::Vector3i u = b.min;
                    u[f / 2] += (f % 2) ? 1 : -1;
                    if (!inNook(u) && grid.state(u) == VoxelState::Free)
                    {
                        ++blockOpen;
                        EXPECT_TRUE(room.contains(u));
                    }
                }
                if (bi > 0)
                {
                    EXPECT_EQ(blockOpen, 0) << "the corner block must be hidden behind the wall";
                }
                openFaces += blockOpen;
            }
            EXPECT_EQ(openFaces, 1);
        }

        // Every free voxel belongs to a chamber, a passage or a nook; the ring along the vertical faces is rock.
        for (std::size_t i = 0; i < grid.size(); ++i)
        {
            const Eigen::Vector3i v = grid.voxelAt(i);
            const bool ring = v.x() == 0 || v.y() == 0 || v.x() == 26 || v.y() == 26;
            if (grid.state(v) != VoxelState::Free)
                continue;
            EXPECT_FALSE(ring);
            bool covered = false;
            for (const auto &c : layout.chambers)
                covered = covered || c.box.contains(v);
            for (const auto &p : layout.passages)
                for (const VoxelBox &s : p.segments)
                    covered = covered || s.contains(v);
            for (const auto &n : layout.nooks)
                for (const VoxelBox &b : n.blocks)
                    covered = covered || b.contains(v);
            EXPECT_TRUE(covered);
        }
    }
}

TEST(CaveGenerator, LargeBenchmarkWorldHasItsSizeAndIsConnected)
{
    CaveLayout layout;
    const VoxelGrid &grid = largeGrid(&layout);
    EXPECT_EQ(grid.resolution(), 0.5);
    EXPECT_EQ(grid.dims(), Eigen::Vector3i(200, 200, 40));
    EXPECT_EQ(grid.bounds().max, Eigen::Vector3d(100, 100, 20));
    EXPECT_EQ(layout.chambers.size(), 43u);
    EXPECT_EQ(layout.nooks.size(), 40u);
    EXPECT_EQ(layout.removedVoxels, 0u);
    const std::vector<bool> reached = errt::test::floodFill(grid, layout.startVoxel);
    std::size_t free = 0, unreached = 0;
    for (std::size_t i = 0; i < grid.size(); ++i)
        if (grid.data()[i] == static_cast<std::uint8_t>(VoxelState::Free))
        {
            ++free;
            unreached += reached[i] ? 0 : 1;
        }
    EXPECT_GT(free, 100000u);
    EXPECT_EQ(unreached, 0u);
    // At 0.5 m a 0.4 m robot needs passages of 2 voxels across.
    for (const auto &p : layout.passages)
        for (const VoxelBox &s : p.segments)
            EXPECT_GE(s.extent().minCoeff(), 2);
    // Start: centre of a voxel of room 0 with clearance for the robot.
    EXPECT_EQ(grid.state(layout.startVoxel), VoxelState::Free);
    const errt::World world = errt::World::fromGrid(grid, layout.start);
    EXPECT_EQ(world.counts().total(), 200u * 200u * 40u);
    EXPECT_EQ(world.counts().free, free);
    EXPECT_TRUE(world.toGrid() == grid);
}

TEST(CaveGenerator, CustomSizesWork)
{
    CaveOptions o = CaveOptions::paperCave(3);
    o.size = Eigen::Vector3d(40, 30, 6);
    o.rooms = 8;
    const errt::World world = CaveGenerator(o).generate();
    EXPECT_EQ(world.dims(), Eigen::Vector3i(40, 30, 6));
    const VoxelGrid grid = world.toGrid();
    const std::vector<bool> reached = errt::test::floodFill(grid, grid.indexOf(*world.start()));
    for (std::size_t i = 0; i < grid.size(); ++i)
        if (grid.data()[i] == static_cast<std::uint8_t>(VoxelState::Free))
        {
            ASSERT_TRUE(reached[i]);
        }
}

TEST(CaveGenerator, AFullBoxSaysWhatDidNotFitAndWhatToChange)
{
    const auto expectFailure = [](const CaveOptions &o, const std::string &fragment) {
        ASSERT_TRUE(o.isValid());
        try
        {
            CaveGenerator(o).generate();
            ADD_FAILURE() << "no exception for " << fragment;
        }
        catch (const errt::Exception &e)
        {
            EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
        }
    };
    CaveOptions o = CaveOptions::paperCave(1);
    o.size = Eigen::Vector3d(20, 20, 4);
    o.rooms = 40;
    o.voids = 0;
    expectFailure(o, "of the 40 rooms in the 20 x 20 x 4 m box; reduce rooms or roomSizeMax, or enlarge size");
    o = CaveOptions::paperCave(1);
    o.size = Eigen::Vector3d(20, 20, 4);
    o.voids = 6;
    expectFailure(o, "of the 6 voids of ");
    expectFailure(o, "reduce voids or voidSize, or enlarge size");
}

TEST(CaveGenerator, InvalidOptionsNameTheOption)
{
    auto expectInvalid = [](const CaveOptions &o, const std::string &fragment) {
        std::string error;
        EXPECT_FALSE(o.isValid(&error));
        EXPECT_NE(error.find(fragment), std::string::npos) << error;
        try
        {
            CaveGenerator g(o);
            ADD_FAILURE() << "no exception for " << fragment;
        }
        catch (const errt::Exception &e)
        {
            EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
        }
    };
    CaveOptions o = CaveOptions::paperCave();
    EXPECT_TRUE(o.isValid());
    EXPECT_TRUE(CaveOptions::largeBenchmark().isValid());
    o.resolution = -1.0;
    expectInvalid(o, "resolution");
    // Larger than a world may hold: refused by the options, before a grid is allocated.
    o = CaveOptions::paperCave();
    o.resolution = 0.025;
    expectInvalid(o, "186624000 voxels, more than the 67108864 a world may hold");
    o = CaveOptions::paperCave();
    o.resolution = std::numeric_limits<double>::quiet_NaN();
    expectInvalid(o, "resolution");
    o = CaveOptions::paperCave();
    o.size.x() = 27.3;
    expectInvalid(o, "size.x");
    o = CaveOptions::paperCave();
    o.rooms = 0;
    expectInvalid(o, "rooms");
    o = CaveOptions::paperCave();
    o.passageWidthMin = 0.5;
    expectInvalid(o, "passageWidthMin");
    o = CaveOptions::paperCave();
    o.voidSize = 6.0;
    expectInvalid(o, "voidSize");
    o = CaveOptions::paperCave();
    o.roomSizeMax = 3.0;
    expectInvalid(o, "roomSizeMax");
    o = CaveOptions::paperCave();
    o.startHeight = 4.0;
    expectInvalid(o, "startHeight");

    // Valid options that cannot be laid out: a clear error, not a hang.
    o = CaveOptions::paperCave();
    o.rooms = 60;
    try
    {
        CaveGenerator(o).generate();
        ADD_FAILURE() << "60 rooms should not fit in 27 x 27 m";
    }
    catch (const errt::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("rooms"), std::string::npos) << e.what();
    }
}
