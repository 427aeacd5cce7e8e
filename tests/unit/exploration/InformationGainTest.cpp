#include "TestMaps.h"
#include "sensor/ReferenceVisibility.h"

#include <errt/Exception.h>
#include <errt/exploration/InformationGain.h>
#include <errt/sensor/LidarModel.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <thread>

using Eigen::Vector3d;
using Eigen::Vector3i;
using errt::Bounds;
using errt::InformationGain;
using errt::LidarModel;
using errt::PlanningMap;
using errt::VoxelState;

namespace
{
    const double kPi = 3.14159265358979323846;
    const double kFov = 32.0 * kPi / 180.0;

    std::shared_ptr<PlanningMap> makeMap(std::shared_ptr<octomap::OcTree> tree, const Vector3d &hi, double radius = 0.2)
    {
        Bounds b;
        b.max = hi;
        PlanningMap::Options o;
        o.robotRadius = radius;
        return std::make_shared<PlanningMap>(tree, b, o);
    }

    /**
     * 9 x 5 x 3 voxels: free at x <= 4, an occupied wall at x = 5 with free windows at (5, y, 1) for y in
     * [yLo, yHi], a room of unknown voxels at x = 6 (15 voxels), free behind it.
     */
    std::shared_ptr<PlanningMap> windowMap(int yLo, int yHi)
    {
        using namespace errt::test;
        auto tree = buildTree(1.0, {9, 5, 3}, [&](int x, int y, int z) {
            if (x == 5)
                return z == 1 && y >= yLo && y <= yHi ? kFree : kOcc;
            return x == 6 ? kUnk : kFree;
        });
        return makeMap(tree, {9, 5, 3});
    }

    std::vector<std::uint32_t> sorted(std::vector<std::uint32_t> v)
    {
        std::sort(v.begin(), v.end());
        return v;
    }
}  // namespace

TEST(InformationGain, RoomBehindAWallSeenThroughOneWindow)
{
    auto map = windowMap(2, 2);
    ASSERT_EQ(map->count(VoxelState::Unknown), 15u);
    InformationGain gain(map, std::make_shared<LidarModel>(6.0, kFov, 0.1));
    // Level with the window: only the room voxel straight behind it; the others are hidden by the wall.
    auto r = gain.evaluate({Vector3d(2.5, 2.5, 1.5)});
    EXPECT_EQ(r.gain, 1u);
    ASSERT_EQ(r.voxels.size(), 1u);
    EXPECT_EQ(map->voxelAt(r.voxels[0]), Vector3i(6, 2, 1));
    // In the window: the neighbours of the voxel behind it are reached through an edge, blocked by that voxel.
    EXPECT_EQ(gain.gain({Vector3d(5.5, 2.5, 1.5)}), 1u);
    // A wider window (y = 1 .. 3) shows three room voxels from the same place.
    auto wide = windowMap(1, 3);
    InformationGain wideGain(wide, std::make_shared<LidarModel>(6.0, kFov, 0.1));
    r = wideGain.evaluate({Vector3d(2.5, 2.5, 1.5)});
    EXPECT_EQ(r.gain, 3u);
    for (const auto i : r.voxels)
    {
        EXPECT_EQ(wide->voxelAt(i).x(), 6);
        EXPECT_EQ(wide->voxelAt(i).z(), 1);
    }
    // Out of range: nothing.
    InformationGain shortGain(wide, std::make_shared<LidarModel>(3.9, kFov, 0.1));
    EXPECT_EQ(shortGain.gain({Vector3d(2.5, 2.5, 1.5)}), 0u);
}

TEST(InformationGain, VoxelsAboveTheFieldOfViewAreNotCounted)
{
    // Free 8 x 3 x 7 world with unknown voxels at (4, 1, z), z = 3, 4, 5; the sensor level with z = 3, 3 m away.
    using namespace errt::test;
    auto tree = buildTree(1.0, {8, 3, 7},
                          [](int x, int y, int z) { return x == 4 && y == 1 && z >= 3 && z <= 5 ? kUnk : kFree; });
    auto map = makeMap(tree, {8, 3, 7});
    ASSERT_EQ(map->count(VoxelState::Unknown), 3u);
    const Vector3d s(1.5, 1.5, 3.5);
    // 32 deg: the view reaches 3 tan(16 deg) + 0.05 = 0.91 m above the sensor: only z = 3.
    EXPECT_EQ(InformationGain(map, std::make_shared<LidarModel>(6.0, kFov, 0.1)).gain({s}), 1u);
    // 60 deg: 3 tan(30 deg) + 0.05 = 1.78 m: z = 3 and z = 4 (z = 5 is 2 m up).
    EXPECT_EQ(InformationGain(map, std::make_shared<LidarModel>(6.0, 60.0 * kPi / 180.0, 0.1)).gain({s}), 2u);
    // 120 deg: all three.
    EXPECT_EQ(InformationGain(map, std::make_shared<LidarModel>(6.0, 120.0 * kPi / 180.0, 0.1)).gain({s}), 3u);
}

TEST(InformationGain, ArraySizeWidensTheViewNearTheSensor)
{
    using namespace errt::test;
    auto tree =
        buildTree(1.0, {5, 5, 5}, [](int x, int y, int z) { return x == 3 && y == 2 && z == 2 ? kUnk : kFree; });
    auto map = makeMap(tree, {5, 5, 5});
    // rho = 1, dz = 0.3: tan(16 deg) = 0.287 < 0.3 without the array, 0.337 with l_s = 0.1.
    const Vector3d s(2.5, 2.5, 2.2);
    EXPECT_EQ(InformationGain(map, std::make_shared<LidarModel>(6.0, kFov, 0.0)).gain({s}), 0u);
    EXPECT_EQ(InformationGain(map, std::make_shared<LidarModel>(6.0, kFov, 0.1)).gain({s}), 1u);
}

TEST(InformationGain, PassingTheSameWindowTwiceCountsItOnce)
{
    auto map = windowMap(1, 3);
    InformationGain gain(map, std::make_shared<LidarModel>(6.0, kFov, 0.1));
    const std::vector<Vector3d> path{
        {2.5, 2.5, 1.5}, {3.5, 1.5, 1.5}, {2.5, 3.5, 1.5}, {2.5, 2.5, 1.5}, {2.6, 2.4, 1.5}};
    const auto r = gain.evaluate(path);
    std::vector<std::uint32_t> refVoxels;
    std::vector<std::size_t> refPerPoint;
    const auto ref =
        errt::test::referenceGain(*map, errt::test::ReferenceLidar{6.0, kFov, 0.1}, path, refVoxels, refPerPoint);
    EXPECT_EQ(r.gain, ref);
    EXPECT_EQ(r.newPerPoint, refPerPoint);
    EXPECT_EQ(sorted(r.voxels), refVoxels);
    EXPECT_EQ(r.newPerPoint[3], 0u);  // back where it started
    EXPECT_EQ(std::accumulate(r.newPerPoint.begin(), r.newPerPoint.end(), std::size_t{0}), r.gain);
    std::size_t sumOfSingles = 0;
    for (const auto &p : path)
        sumOfSingles += gain.gain({p});
    EXPECT_GT(sumOfSingles, r.gain);
    EXPECT_LE(r.gain, 5u);  // at most the room voxels behind the three windows and their neighbours
}

TEST(InformationGain, SensorInsideUnknownSpace)
{
    // A 3 x 3 x 3 block of unknown voxels in free space; the sensor at the centre of the block.
    using namespace errt::test;
    auto tree = buildTree(1.0, {7, 7, 7}, [](int x, int y, int z) {
        return std::abs(x - 3) <= 1 && std::abs(y - 3) <= 1 && std::abs(z - 3) <= 1 ? kUnk : kFree;
    });
    auto map = makeMap(tree, {7, 7, 7});
    InformationGain gain(map, std::make_shared<LidarModel>(6.0, kFov, 0.1));
    // Its own voxel and the four horizontal face neighbours; the rest of the block is hidden behind them
    // (edge and corner neighbours are reached through ties, blocked by the face neighbours), and the vertical
    // neighbours are outside the view.
    const auto r = gain.evaluate({Vector3d(3.5, 3.5, 3.5)});
    EXPECT_EQ(r.gain, 5u);
    std::vector<Vector3i> seen;
    for (const auto i : r.voxels)
        seen.push_back(map->voxelAt(i) - Vector3i(3, 3, 3));
    for (const Vector3i &o :
         {Vector3i(0, 0, 0), Vector3i(1, 0, 0), Vector3i(-1, 0, 0), Vector3i(0, 1, 0), Vector3i(0, -1, 0)})
        EXPECT_NE(std::find(seen.begin(), seen.end(), o), seen.end()) << o.transpose();
    // Outside the block, level with it: the face of the block towards the sensor.
    std::vector<std::uint32_t> v;
    std::vector<std::size_t> pp;
    const std::vector<Vector3d> outside{{0.5, 3.5, 3.5}};
    EXPECT_EQ(gain.gain(outside),
              errt::test::referenceGain(*map, errt::test::ReferenceLidar{6.0, kFov, 0.1}, outside, v, pp));
}

TEST(InformationGain, UnknownVoxelsHiddenBehindUnknownVoxelsAreNotCounted)
{
    using namespace errt::test;
    auto tree = buildTree(1.0, {9, 5, 5},
                          [](int x, int y, int z) { return x >= 4 && x <= 6 && y == 2 && z == 2 ? kUnk : kFree; });
    auto map = makeMap(tree, {9, 5, 5});
    InformationGain gain(map, std::make_shared<LidarModel>(6.0, kFov, 0.1));
    const auto r = gain.evaluate({Vector3d(1.5, 2.5, 2.5)});
    EXPECT_EQ(r.gain, 1u);
    EXPECT_EQ(map->voxelAt(r.voxels.at(0)), Vector3i(4, 2, 2));
    // From the side, all three.
    EXPECT_EQ(gain.gain({Vector3d(5.5, 0.5, 2.5)}), 3u);
}

TEST(InformationGain, AgreesWithBruteForceOnRandomMapsAndPaths)
{
    std::mt19937 rng(23);
    std::size_t totalGain = 0;
    for (std::uint32_t seed = 0; seed < 30; ++seed)
    {
        const double res = seed % 3 == 1 ? 0.5 : 1.0;
        const Vector3i n(10, 9, 5);
        auto tree = errt::test::randomTree(res, n, 0.1, 0.3, seed + 7);
        const Vector3d hi = n.cast<double>() * res;
        auto map = makeMap(tree, hi);
        const double rs = (2.5 + seed % 4) * res, fov = (25.0 + 20.0 * (seed % 3)) * kPi / 180.0,
                     ls = 0.05 * (seed % 4);
        InformationGain gain(map, std::make_shared<LidarModel>(rs, fov, ls));
        const errt::test::ReferenceLidar ref{rs, fov, ls};
        std::uniform_real_distribution<double> ux(0.0, hi.x()), uy(0.0, hi.y()), uz(0.0, hi.z()), step(-1.0, 1.0);
        std::vector<std::vector<Vector3d>> paths;
        for (int k = 0; k < 6; ++k)
        {
            // A random walk of 8 points; some paths share a prefix with the previous one, like tree branches.
            std::vector<Vector3d> path;
            if (k % 2 == 1)
                path.assign(paths.back().begin(), paths.back().begin() + 4);
            else
                path.push_back(Vector3d(ux(rng), uy(rng), uz(rng)));
            while (path.size() < 8)
                path.push_back((path.back() + res * Vector3d(step(rng), step(rng), step(rng)))
                                   .cwiseMax(Vector3d::Constant(1e-3))
                                   .cwiseMin(hi - Vector3d::Constant(1e-3)));
            paths.push_back(path);
        }
        const auto batch = gain.evaluateAll(paths);
        const auto gains = gain.gains(paths);
        for (std::size_t k = 0; k < paths.size(); ++k)
        {
            std::vector<std::uint32_t> refVoxels;
            std::vector<std::size_t> refPerPoint;
            const std::size_t expected = errt::test::referenceGain(*map, ref, paths[k], refVoxels, refPerPoint);
            const auto single = gain.evaluate(paths[k]);
            ASSERT_EQ(single.gain, expected) << "seed " << seed << " path " << k;
            ASSERT_EQ(sorted(single.voxels), refVoxels);
            ASSERT_EQ(single.newPerPoint, refPerPoint);
            ASSERT_EQ(batch[k].gain, expected);
            ASSERT_EQ(batch[k].voxels, single.voxels);
            ASSERT_EQ(batch[k].newPerPoint, single.newPerPoint);
            ASSERT_EQ(gains[k], expected);
            totalGain += expected;
        }
        const auto stats = gain.stats();
        EXPECT_EQ(stats.pointsEvaluated, 3 * 6 * 8u);
        EXPECT_EQ(stats.pointsComputed, gain.cacheSize());
        EXPECT_EQ(stats.pointsComputed + stats.cacheHits, stats.pointsEvaluated);
        EXPECT_LT(stats.pointsComputed, 6 * 8u - 6);  // the shared prefixes were not recomputed
    }
    EXPECT_GT(totalGain, 100u);
}

TEST(InformationGain, CacheCanBeDisabledOrClearedWithoutChangingResults)
{
    auto tree = errt::test::randomTree(1.0, {10, 10, 5}, 0.1, 0.3, 99);
    auto map = makeMap(tree, {10, 10, 5});
    auto sensor = std::make_shared<LidarModel>(4.0, kFov, 0.1);
    InformationGain::Options noCache;
    noCache.cacheCapacity = 0;
    InformationGain::Options tiny;
    tiny.cacheCapacity = 3;
    InformationGain a(map, sensor), b(map, sensor, noCache), c(map, sensor, tiny);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(0.1, 4.9);
    std::vector<Vector3d> path;
    for (int k = 0; k < 12; ++k)
        path.push_back(Vector3d(2 * u(rng), 2 * u(rng), u(rng)));
    const auto ra = a.evaluate(path);
    EXPECT_EQ(b.evaluate(path).voxels, ra.voxels);
    EXPECT_EQ(c.evaluate(path).voxels, ra.voxels);
    EXPECT_EQ(b.cacheSize(), 0u);
    EXPECT_EQ(c.cacheSize(), 3u);
    a.clearCache();
    EXPECT_EQ(a.cacheSize(), 0u);
    EXPECT_EQ(a.evaluate(path).voxels, ra.voxels);
    EXPECT_EQ(a.visibleFrom(path[0]).size(), ra.newPerPoint[0]);
    a.resetStats();
    EXPECT_EQ(a.stats().pointsEvaluated, 0u);
}

TEST(InformationGain, ConcurrentEvaluationIsExact)
{
    auto tree = errt::test::randomTree(1.0, {14, 14, 5}, 0.1, 0.3, 5);
    auto map = makeMap(tree, {14, 14, 5});
    InformationGain gain(map, std::make_shared<LidarModel>(5.0, kFov, 0.1));
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> u(0.1, 13.9), uz(0.1, 4.9);
    std::vector<std::vector<Vector3d>> paths(40);
    for (auto &p : paths)
        for (int k = 0; k < 10; ++k)
            p.push_back(Vector3d(u(rng), u(rng), uz(rng)));
    InformationGain::Options noCache;
    noCache.cacheCapacity = 0;
    const auto expected = InformationGain(map, gain.visibility().sensorPtr(), noCache).gains(paths);
    std::vector<std::size_t> got1, got2;
    std::thread t1([&] {
        for (int rep = 0; rep < 3; ++rep)
            got1 = gain.gains(paths);
    });
    std::thread t2([&] {
        for (int rep = 0; rep < 3; ++rep)
        {
            got2.clear();
            for (const auto &p : paths)
                got2.push_back(gain.evaluate(p).gain);
            gain.clearCache();
        }
    });
    t1.join();
    t2.join();
    EXPECT_EQ(got1, expected);
    EXPECT_EQ(got2, expected);
}

TEST(InformationGain, EdgeCasesAndBadInput)
{
    auto tree = errt::test::randomTree(1.0, {6, 6, 4}, 0.1, 0.3, 3);
    auto map = makeMap(tree, {6, 6, 4});
    InformationGain gain(map, std::make_shared<LidarModel>());
    const auto empty = gain.evaluate({});
    EXPECT_EQ(empty.gain, 0u);
    EXPECT_TRUE(empty.newPerPoint.empty());
    try
    {
        gain.evaluate({Vector3d(1, 1, 1), Vector3d(std::nan(""), 1, 1)});
        ADD_FAILURE() << "no exception";
    }
    catch (const errt::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("path point 1"), std::string::npos) << e.what();
    }
    EXPECT_THROW(InformationGain(std::shared_ptr<const errt::SensorVisibility>()), errt::Exception);
    EXPECT_THROW(InformationGain(map, nullptr), errt::Exception);
    // -0.0 and 0.0 are the same cache key.
    const Vector3d p(1.5, 0.0, 1.5), q(1.5, -0.0, 1.5);
    gain.clearCache();
    gain.evaluate({p});
    gain.evaluate({q});
    EXPECT_EQ(gain.cacheSize(), 1u);
}
