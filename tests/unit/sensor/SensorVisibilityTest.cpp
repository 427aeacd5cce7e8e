#include "TestMaps.h"
#include "sensor/ReferenceVisibility.h"

#include <errt/Exception.h>
#include <errt/sensor/LidarModel.h>
#include <errt/sensor/SensorVisibility.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using Eigen::Vector3d;
using Eigen::Vector3i;
using errt::Bounds;
using errt::LidarModel;
using errt::PlanningMap;
using errt::SensorVisibility;
using errt::VoxelState;

namespace
{
    const double kPi = 3.14159265358979323846;

    Bounds box(const Vector3d &lo, const Vector3d &hi)
    {
        Bounds b;
        b.min = lo;
        b.max = hi;
        return b;
    }

    std::shared_ptr<PlanningMap> makeMap(std::shared_ptr<octomap::OcTree> tree, const Vector3d &hi, double radius = 0.2)
    {
        PlanningMap::Options o;
        o.robotRadius = radius;
        return std::make_shared<PlanningMap>(tree, box(Vector3d::Zero(), hi), o);
    }

    /** A sensor that sees a ball: a model that only implements the required part of the interface. */
    class BallModel : public errt::SensorModel
    {
    public:
        explicit BallModel(double r) : r_(r) {}
        std::string name() const override { return "ball"; }
        double range() const override { return r_; }
        bool inView(const Vector3d &s, const Vector3d &p) const override { return (p - s).norm() <= r_; }
        Bounds viewExtent() const override { return box(Vector3d::Constant(-r_), Vector3d::Constant(r_)); }

    private:
        double r_;
    };

    std::vector<std::uint32_t> sorted(std::vector<std::uint32_t> v)
    {
        std::sort(v.begin(), v.end());
        return v;
    }
}  // namespace

TEST(SensorVisibility, NullInputThrows)
{
    auto tree = errt::test::makeTree(1.0);
    errt::test::fillBox(*tree, {0, 0, 0}, {4, 4, 4}, false);
    auto map = makeMap(tree, {4, 4, 4});
    EXPECT_THROW(SensorVisibility(nullptr, std::make_shared<LidarModel>()), errt::Exception);
    EXPECT_THROW(SensorVisibility(map, nullptr), errt::Exception);
}

TEST(SensorVisibility, FrontierVoxelsHaveAFreeFaceNeighbour)
{
    // 6 x 3 x 3: free at x < 3, occupied wall at x = 3 except a free window at (3,1,1), unknown at x > 3.
    using namespace errt::test;
    auto tree = buildTree(1.0, {6, 3, 3}, [](int x, int y, int z) {
        if (x < 3 || (x == 3 && y == 1 && z == 1))
            return kFree;
        return x == 3 ? kOcc : kUnk;
    });
    auto map = makeMap(tree, {6, 3, 3});
    SensorVisibility vis(map, std::make_shared<LidarModel>());
    EXPECT_EQ(vis.frontierCount(), 1u);
    EXPECT_TRUE(vis.isFrontier({4, 1, 1}));
    EXPECT_FALSE(vis.isFrontier({4, 1, 2}));  // only an edge neighbour of the window
    EXPECT_FALSE(vis.isFrontier({5, 1, 1}));
    EXPECT_FALSE(vis.isFrontier({-1, 1, 1}));
}

TEST(SensorVisibility, AgreesWithBruteForceOnRandomMaps)
{
    std::mt19937 rng(17);
    int nonEmpty = 0, total = 0;
    for (std::uint32_t seed = 0; seed < 40; ++seed)
    {
        const double res = seed % 3 == 2 ? 0.5 : 1.0;
        const Vector3i n(9, 8, 5);
        auto tree = errt::test::randomTree(res, n, 0.12, 0.25 + 0.05 * (seed % 4), seed + 1);
        errt::test::setVoxel(*tree, 0, 0, 0, false);
        const Vector3d hi = n.cast<double>() * res;
        auto map = makeMap(tree, hi);
        std::shared_ptr<errt::SensorModel> model;
        errt::test::ViewRule rule;
        if (seed % 4 == 3)
        {
            model = std::make_shared<BallModel>(3.0 * res);
            rule = [r = 3.0 * res](const Vector3d &s, const Vector3d &p) { return (p - s).norm() <= r; };
        }
        else
        {
            const double rs = (2.0 + seed % 5) * res, fov = (20.0 + 25.0 * (seed % 4)) * kPi / 180.0,
                         ls = 0.1 * (seed % 3);
            model = std::make_shared<LidarModel>(rs, fov, ls);
            rule = errt::test::ReferenceLidar{rs, fov, ls};
        }
        SensorVisibility vis(map, model);
        std::uniform_real_distribution<double> ux(0.0, hi.x()), uy(0.0, hi.y()), uz(0.0, hi.z());
        for (int k = 0; k < 100; ++k)
        {
            const Vector3d s(ux(rng), uy(rng), uz(rng));  // anywhere: free, occupied or unknown space
            const auto ref = errt::test::referenceVisible(*map, rule, s);
            std::vector<std::uint32_t> got;
            SensorVisibility::Stats stats;
            const std::size_t appended = vis.visibleFrom(s, got, &stats);
            EXPECT_EQ(appended, got.size());
            const auto gotSorted = sorted(got);
            ASSERT_EQ(gotSorted, ref) << "seed " << seed << " point " << s.transpose() << " state "
                                      << errt::toString(map->stateAt(s));
            ASSERT_TRUE(std::adjacent_find(gotSorted.begin(), gotSorted.end()) == gotSorted.end());
            EXPECT_EQ(vis.seesAnyUnknown(s), !ref.empty());
            EXPECT_GE(stats.rays, got.size());
            for (const auto i : ref)
                EXPECT_TRUE(vis.sees(s, map->voxelAt(i)));
            nonEmpty += !ref.empty();
            ++total;
        }
    }
    EXPECT_GT(nonEmpty, total / 3);  // the maps are not degenerate
}

TEST(SensorVisibility, AgreesWithBruteForceFromEveryVoxelCentre)
{
    // Voxel centres (goals found by the exhaustive scan are centres) make rays pass exactly through voxel edges
    // and corners: the traversal's tie rule must match the closed-box reference there too.
    for (std::uint32_t seed = 0; seed < 4; ++seed)
    {
        const double res = seed % 2 ? 0.5 : 1.0;
        const Vector3i n(10, 9, 5);
        auto tree = errt::test::randomTree(res, n, 0.1, 0.3, seed + 7);
        auto map = makeMap(tree, n.cast<double>() * res, 0.1);
        const double rs = 4 * res, fov = 1.2, ls = 0.1;
        SensorVisibility vis(map, std::make_shared<LidarModel>(rs, fov, ls));
        const errt::test::ReferenceLidar ref{rs, fov, ls};
        for (std::size_t i = 0; i < map->voxelCount(); ++i)
        {
            const Vector3d s = map->centerOf(map->voxelAt(i));
            std::vector<std::uint32_t> got;
            vis.visibleFrom(s, got);
            ASSERT_EQ(sorted(got), errt::test::referenceVisible(*map, ref, s))
                << "seed " << seed << " centre " << s.transpose();
        }
    }
}

TEST(SensorVisibility, ViewpointMaskContainsEveryFreeCentreThatSeesUnknown)
{
    for (std::uint32_t seed = 0; seed < 5; ++seed)
    {
        auto tree = errt::test::randomTree(1.0, {12, 10, 5}, 0.15, 0.12, seed + 40);
        auto map = makeMap(tree, {12, 10, 5});
        SensorVisibility vis(map, std::make_shared<LidarModel>(2.5 + seed, 0.6, 0.1));
        const auto mask = vis.viewpointCandidateMask();
        ASSERT_EQ(mask.size(), map->voxelCount());
        std::size_t seeing = 0, masked = 0;
        for (std::size_t i = 0; i < map->voxelCount(); ++i)
        {
            const Vector3i v = map->voxelAt(i);
            if (mask[i])
            {
                ++masked;
                EXPECT_EQ(map->state(v), VoxelState::Free);
            }
            if (map->state(v) != VoxelState::Free || !vis.seesAnyUnknown(map->centerOf(v)))
                continue;
            ++seeing;
            EXPECT_TRUE(mask[i]) << "seed " << seed << " voxel " << v.transpose();
        }
        EXPECT_GT(seeing, 0u);
        EXPECT_GE(masked, seeing);
    }
}

TEST(SensorVisibility, ViewpointMaskOfAHugeRangeIsThatOfARangeSpanningTheGrid)
{
    // The view extent in voxels was converted to int unclamped: from 1e10 m on it overflowed, the mask came out
    // empty and goal generation reported "no goal exists" (exploration complete).
    auto tree = errt::test::randomTree(1.0, {12, 10, 5}, 0.15, 0.12, 44);
    auto map = makeMap(tree, {12, 10, 5});
    const auto spanning = SensorVisibility(map, std::make_shared<LidarModel>(100.0, 0.6, 0.1)).viewpointCandidateMask();
    ASSERT_GT(std::count(spanning.begin(), spanning.end(), std::uint8_t{1}), 0);
    for (const double range : {1e9, 1e10, 1e300})
        EXPECT_EQ(SensorVisibility(map, std::make_shared<LidarModel>(range, 0.6, 0.1)).viewpointCandidateMask(),
                  spanning)
            << range;
}

TEST(SensorVisibility, NonFiniteSensorSeesNothing)
{
    auto tree = errt::test::randomTree(1.0, {6, 6, 4}, 0.1, 0.3, 3);
    auto map = makeMap(tree, {6, 6, 4});
    SensorVisibility vis(map, std::make_shared<LidarModel>());
    std::vector<std::uint32_t> out;
    EXPECT_EQ(vis.visibleFrom(Vector3d(std::nan(""), 1, 1), out), 0u);
    EXPECT_FALSE(vis.seesAnyUnknown(Vector3d(1, std::nan(""), 1)));
    EXPECT_FALSE(vis.sees(Vector3d(1, 1, std::nan("")), {2, 2, 2}));
}
