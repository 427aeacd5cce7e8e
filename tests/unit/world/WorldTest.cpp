#include "WorldTestHelpers.h"

#include <errt/Exception.h>
#include <errt/world/CaveGenerator.h>
#include <errt/world/VoxelCounts.h>
#include <errt/world/VoxelGrid.h>
#include <errt/world/World.h>

#include <octomap/OcTree.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using errt::Bounds;
using errt::VoxelGrid;
using errt::VoxelState;
using errt::World;

namespace
{
    VoxelGrid randomGrid(std::uint64_t seed, const Eigen::Vector3d &origin, double res, const Eigen::Vector3i &dims,
                         double pUnknown, double pOccupied, int blockSize = 1)
    {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        VoxelGrid g(origin, res, dims, VoxelState::Free);
        // Blocks of equal voxels make the octree prune; single voxels make it deep.
        for (int z = 0; z < dims.z(); z += blockSize)
            for (int y = 0; y < dims.y(); y += blockSize)
                for (int x = 0; x < dims.x(); x += blockSize)
                {
                    const double r = u(rng);
                    const VoxelState s = r < pUnknown
                                             ? VoxelState::Unknown
                                             : (r < pUnknown + pOccupied ? VoxelState::Occupied : VoxelState::Free);
                    g.fillBox(Eigen::Vector3i(x, y, z), Eigen::Vector3i(x, y, z).array() + (blockSize - 1), s);
                }
        return g;
    }

    const World &paperCave()
    {
        static const World w = errt::CaveGenerator(errt::CaveOptions::paperCave(1)).generate();
        return w;
    }
}  // namespace

TEST(VoxelGrid, OcTreeRoundTripKeepsEveryVoxel)
{
    const std::vector<std::pair<Eigen::Vector3d, double>> frames = {{Eigen::Vector3d(0, 0, 0), 1.0},
                                                                    {Eigen::Vector3d(-3.5, 2.0, -1.0), 0.5},
                                                                    {Eigen::Vector3d(12.3, -7.7, 0.1), 0.1}};
    std::uint64_t seed = 1;
    for (const auto &[origin, res] : frames)
        for (int block : {1, 2, 4})
        {
            const VoxelGrid g = randomGrid(seed++, origin, res, Eigen::Vector3i(23, 17, 9), 0.3, 0.3, block);
            const auto tree = g.toOcTree();
            EXPECT_DOUBLE_EQ(tree->getResolution(), res);
            const VoxelGrid back = VoxelGrid::fromOcTree(*tree, g.bounds());
            EXPECT_EQ(back.dims(), g.dims());
            EXPECT_TRUE(back.origin().isApprox(g.origin(), 1e-12));
            EXPECT_EQ(back.data(), g.data()) << "origin " << origin.transpose() << " block " << block;
            // Per-voxel check through OctoMap's own search.
            for (std::size_t i = 0; i < g.size(); i += 7)
            {
                const Eigen::Vector3d c = g.centerOf(g.voxelAt(i));
                const octomap::OcTreeNode *n = tree->search(c.x(), c.y(), c.z());
                const VoxelState s =
                    !n ? VoxelState::Unknown : (tree->isNodeOccupied(n) ? VoxelState::Occupied : VoxelState::Free);
                ASSERT_EQ(s, g.state(g.voxelAt(i)));
            }
        }
}

TEST(VoxelGrid, OcTreeIsPrunedWithClampedLogOdds)
{
    VoxelGrid g(Eigen::Vector3d::Zero(), 1.0, Eigen::Vector3i(8, 8, 8), VoxelState::Free);
    auto tree = g.toOcTree();
    EXPECT_EQ(tree->getNumLeafNodes(), 1u);
    g.setState(Eigen::Vector3i(3, 4, 5), VoxelState::Occupied);
    tree = g.toOcTree();
    for (auto it = tree->begin_leafs(); it != tree->end_leafs(); ++it)
    {
        const float l = it->getLogOdds();
        EXPECT_TRUE(l == tree->getClampingThresMaxLog() || l == tree->getClampingThresMinLog());
    }
    const std::size_t before = tree->size();
    tree->prune();
    EXPECT_EQ(tree->size(), before) << "toOcTree() must return a pruned tree";
    // All unknown: an empty tree.
    EXPECT_EQ(VoxelGrid(Eigen::Vector3d::Zero(), 1.0, Eigen::Vector3i(4, 4, 4)).toOcTree()->size(), 0u);
    // Misaligned origin.
    EXPECT_THROW(VoxelGrid(Eigen::Vector3d(0.3, 0, 0), 1.0, Eigen::Vector3i(2, 2, 2), VoxelState::Free).toOcTree(),
                 errt::Exception);
    EXPECT_THROW(VoxelGrid(Eigen::Vector3d::Zero(), -1.0, Eigen::Vector3i(2, 2, 2)), errt::Exception);
}

TEST(VoxelCounts, MatchBruteForceOnUnalignedBounds)
{
    const VoxelGrid g = randomGrid(42, Eigen::Vector3d(-2, -1, 0), 0.5, Eigen::Vector3i(20, 16, 10), 0.25, 0.35, 2);
    const auto tree = g.toOcTree();
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-4.0, 10.0);
    for (int trial = 0; trial < 30; ++trial)
    {
        Bounds b;
        for (int a = 0; a < 3; ++a)
        {
            const double p = u(rng), q = u(rng);
            b.min[a] = std::min(p, q);
            b.max[a] = std::max(p, q) + 0.01;
        }
        errt::VoxelCounts expected;
        const double r = tree->getResolution();
        for (double z = std::ceil(b.min.z() / r - 0.5); (z + 0.5) * r <= b.max.z(); ++z)
            for (double y = std::ceil(b.min.y() / r - 0.5); (y + 0.5) * r <= b.max.y(); ++y)
                for (double x = std::ceil(b.min.x() / r - 0.5); (x + 0.5) * r <= b.max.x(); ++x)
                {
                    const octomap::OcTreeNode *n = tree->search((x + 0.5) * r, (y + 0.5) * r, (z + 0.5) * r);
                    if (!n)
                        ++expected.unknown;
                    else if (tree->isNodeOccupied(n))
                        ++expected.occupied;
                    else
                        ++expected.free;
                }
        const errt::VoxelCounts got = errt::countVoxels(*tree, b);
        EXPECT_EQ(got.free, expected.free) << "trial " << trial;
        EXPECT_EQ(got.occupied, expected.occupied) << "trial " << trial;
        EXPECT_EQ(got.unknown, expected.unknown) << "trial " << trial;
    }
    EXPECT_THROW(errt::countVoxels(*tree, Bounds{}), errt::Exception);
}

TEST(World, UnknownVoxelsInsideTheBoundsBecomeSolid)
{
    const VoxelGrid g = randomGrid(3, Eigen::Vector3d::Zero(), 1.0, Eigen::Vector3i(12, 10, 6), 0.3, 0.2, 1);
    const errt::VoxelCounts source = g.counts();
    ASSERT_GT(source.unknown, 0u);
    const World w(g.toOcTree(), g.bounds());
    EXPECT_EQ(w.filledUnknownVoxels(), source.unknown);
    EXPECT_EQ(w.counts().unknown, 0u);
    EXPECT_EQ(w.counts().free, source.free);
    EXPECT_EQ(w.counts().occupied, source.occupied + source.unknown);
    const VoxelGrid wg = w.toGrid();
    for (std::size_t i = 0; i < g.size(); ++i)
    {
        const VoxelState expected =
            g.data()[i] == static_cast<std::uint8_t>(VoxelState::Free) ? VoxelState::Free : VoxelState::Occupied;
        ASSERT_EQ(static_cast<VoxelState>(wg.data()[i]), expected);
        ASSERT_EQ(w.state(g.centerOf(g.voxelAt(i))), expected);
    }
    // fromGrid does the same.
    const World f = World::fromGrid(g);
    EXPECT_EQ(f.filledUnknownVoxels(), source.unknown);
    EXPECT_TRUE(f.toGrid() == wg);
}

TEST(World, StateOutsideTheBoundsIsSolid)
{
    const World &w = paperCave();
    EXPECT_EQ(w.state(*w.start()), VoxelState::Free);
    EXPECT_TRUE(w.isFree(*w.start()));
    EXPECT_EQ(w.state(Eigen::Vector3d(13, 13, -0.1)), VoxelState::Occupied);
    EXPECT_EQ(w.state(Eigen::Vector3d(27.01, 13, 1)), VoxelState::Occupied);
    EXPECT_EQ(w.state(Eigen::Vector3d(1e30, 0, 0)), VoxelState::Occupied);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(w.state(Eigen::Vector3d(nan, 1, 1)), VoxelState::Occupied);
}

TEST(World, ConstructorRejectsBadInput)
{
    const VoxelGrid g(Eigen::Vector3d::Zero(), 1.0, Eigen::Vector3i(4, 4, 4), VoxelState::Free);
    EXPECT_THROW(World(nullptr, g.bounds()), errt::Exception);
    EXPECT_THROW(World(std::make_shared<octomap::OcTree>(1.0), g.bounds()), errt::Exception);
    EXPECT_THROW(World(g.toOcTree(), Bounds{}), errt::Exception);
    Bounds nanBounds = g.bounds();
    nanBounds.max.x() = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(World(g.toOcTree(), nanBounds), errt::Exception);
    Bounds huge = g.bounds();
    huge.max.x() = 1e9;
    EXPECT_THROW(World(g.toOcTree(), huge), errt::Exception);
    EXPECT_THROW(World(g.toOcTree(), g.bounds(), Eigen::Vector3d(5, 1, 1)), errt::Exception);
    // Inside OctoMap's key range but too many voxels (a fuzzed .bt with two far-apart voxels ran out of memory).
    Bounds wide = g.bounds();
    wide.min.x() = -30000.0;
    wide.max.x() = 30000.0;
    wide.max.y() = 400.0;  // 60000 x 400 x 4 = 96 M voxels
    try
    {
        World(g.toOcTree(), wide);
        ADD_FAILURE() << "no exception";
    }
    catch (const errt::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("a world may hold"), std::string::npos) << e.what();
    }
    Bounds justFits = g.bounds();
    justFits.max = Eigen::Vector3d(512, 512, 256);  // exactly 2^26 voxels: accepted (rock around the grid)
    EXPECT_NO_THROW(World(g.toOcTree(), justFits));
    VoxelGrid rock = g;
    rock.setState(Eigen::Vector3i(1, 1, 1), VoxelState::Occupied);
    EXPECT_THROW(World::fromGrid(rock, Eigen::Vector3d(1.5, 1.5, 1.5)), errt::Exception);
    EXPECT_NO_THROW(World::fromGrid(rock, Eigen::Vector3d(2.5, 1.5, 1.5)));
    EXPECT_THROW(World::fromGrid(g, Eigen::Vector3d(std::numeric_limits<double>::infinity(), 1, 1)), errt::Exception);
}

TEST(World, PartiallyKnownSnapshotsHaveTheRequestedFraction)
{
    const World &w = paperCave();
    const VoxelGrid truth = w.toGrid();
    const std::size_t reachable = w.counts().free;
    std::size_t previousFree = 0;
    for (double fraction : {0.1, 0.3, 0.6, 1.0})
    {
        SCOPED_TRACE("fraction " + std::to_string(fraction));
        const auto tree = w.partiallyKnown(fraction);
        const VoxelGrid known = VoxelGrid::fromOcTree(*tree, w.bounds());
        const errt::VoxelCounts c = known.counts();
        EXPECT_EQ(c.free, static_cast<std::size_t>(std::ceil(fraction * double(reachable) - 1e-9)));
        EXPECT_GT(c.free, previousFree);
        previousFree = c.free;
        EXPECT_GT(c.occupied, 0u);
        EXPECT_GT(c.unknown, 0u) << "rock never next to free space stays unknown";
        // Known voxels agree with the ground truth, and the start is known free.
        for (std::size_t i = 0; i < known.size(); ++i)
            if (known.data()[i] != static_cast<std::uint8_t>(VoxelState::Unknown))
            {
                ASSERT_EQ(known.data()[i], truth.data()[i]);
            }
        EXPECT_EQ(known.state(known.indexOf(*w.start())), VoxelState::Free);
        // Deterministic.
        EXPECT_TRUE(VoxelGrid::fromOcTree(*w.partiallyKnown(fraction), w.bounds()) == known);
    }
    EXPECT_THROW(w.partiallyKnown(0.0), errt::Exception);
    EXPECT_THROW(w.partiallyKnown(1.5), errt::Exception);
    EXPECT_THROW(w.partiallyKnown(std::numeric_limits<double>::quiet_NaN()), errt::Exception);
    EXPECT_THROW(w.partiallyKnown(0.5, Eigen::Vector3d(0.5, 0.5, 0.5)), errt::Exception);  // rock
    const World noStart = World::fromGrid(truth);
    EXPECT_THROW(noStart.partiallyKnown(0.5), errt::Exception);
    EXPECT_NO_THROW(noStart.partiallyKnown(0.5, *w.start()));
}

TEST(World, KnownAroundKnowsExactlyTheBall)
{
    const World &w = paperCave();
    const VoxelGrid truth = w.toGrid();
    const double radius = 3.0;
    const VoxelGrid known = VoxelGrid::fromOcTree(*w.knownAround(*w.start(), radius), w.bounds());
    for (std::size_t i = 0; i < known.size(); ++i)
    {
        const bool inside = (known.centerOf(known.voxelAt(i)) - *w.start()).norm() <= radius;
        ASSERT_EQ(known.data()[i], inside ? truth.data()[i] : static_cast<std::uint8_t>(VoxelState::Unknown));
    }
    EXPECT_THROW(w.knownAround(*w.start(), -1.0), errt::Exception);
    EXPECT_EQ(w.knownAround(Eigen::Vector3d(-100, -100, -100), 1.0)->size(), 0u);
}

TEST(WorldPooled, CoarseVoxelIsOccupiedWhenAnyFineVoxelIs)
{
    // 4 x 4 x 4 voxels of 0.5 m, free except one fine voxel in the coarse voxel (1, 1, 1) of 1 m.
    errt::VoxelGrid grid(Eigen::Vector3d::Zero(), 0.5, Eigen::Vector3i(4, 4, 4), errt::VoxelState::Free);
    grid.setState(Eigen::Vector3i(3, 2, 3), errt::VoxelState::Occupied);
    const errt::World fine = errt::World::fromGrid(grid, Eigen::Vector3d(0.25, 0.25, 0.25), "test");
    const errt::World coarse = fine.pooled(1.0);
    EXPECT_DOUBLE_EQ(coarse.resolution(), 1.0);
    EXPECT_EQ(coarse.dims(), Eigen::Vector3i(2, 2, 2));
    EXPECT_EQ(coarse.counts().occupied, 1u);
    EXPECT_EQ(coarse.counts().free, 7u);
    EXPECT_FALSE(coarse.isFree(Eigen::Vector3d(1.5, 1.5, 1.5)));
    EXPECT_TRUE(coarse.isFree(Eigen::Vector3d(0.5, 1.5, 1.5)));
    ASSERT_TRUE(coarse.start().has_value());
    EXPECT_EQ(*coarse.start(), Eigen::Vector3d(0.5, 0.5, 0.5));  // the centre of the start's new voxel
    EXPECT_NE(coarse.description().find("pooled to 1 m"), std::string::npos);
    // Finer: every voxel split in eight.
    const errt::World finer = fine.pooled(0.25);
    EXPECT_EQ(finer.counts().occupied, 8u);
    EXPECT_EQ(finer.counts().free, 8u * 63u);
    // A start that pooling makes solid, and bad resolutions.
    const errt::World blocked = errt::World::fromGrid(grid, Eigen::Vector3d(1.25, 1.25, 1.25), "test");
    EXPECT_THROW(blocked.pooled(1.0), errt::Exception);
    EXPECT_THROW(fine.pooled(0.0), errt::Exception);
    EXPECT_THROW(fine.pooled(std::nan("")), errt::Exception);
    // A grid too large for a World is refused before it is made: 2 m^3 at 0.004 m is 1.25e8 voxels, above
    // kMaxVoxels (2^26) but below the 2^31 checked before (the grid was then made and filled, then refused).
    try
    {
        fine.pooled(0.004);
        ADD_FAILURE() << "a 1.25e8-voxel world accepted";
    }
    catch (const errt::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("more than the 67108864 a world may have"), std::string::npos) << e.what();
    }
    // Coarser than the world: one voxel, which overlaps the space beyond the grid (unknown), so not free. From
    // about 2.2e9 m on, the fine indices overflowed int (undefined behaviour) and the voxel stayed free.
    for (const double huge : {10.0, 1e10, 1e20, 1e300})
    {
        try
        {
            fine.pooled(huge);
            ADD_FAILURE() << "pooled to " << huge << " m: the start's voxel was taken as free";
        }
        catch (const errt::Exception &e)
        {
            EXPECT_NE(std::string(e.what()).find("lies in an occupied voxel"), std::string::npos) << e.what();
        }
    }
}
