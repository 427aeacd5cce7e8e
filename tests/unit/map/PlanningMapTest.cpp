#include "TestMaps.h"

#include <errt/Exception.h>
#include <errt/map/PlanningMap.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

using Eigen::Vector3d;
using Eigen::Vector3i;
using errt::Bounds;
using errt::PlanningMap;
using errt::VoxelState;

namespace
{
    Bounds box(const Vector3d &lo, const Vector3d &hi)
    {
        Bounds b;
        b.min = lo;
        b.max = hi;
        return b;
    }

    PlanningMap::Options opts(double radius, double res = 0.0, bool unknownIsObstacle = true)
    {
        PlanningMap::Options o;
        o.robotRadius = radius;
        o.resolution = res;
        o.unknownIsObstacle = unknownIsObstacle;
        return o;
    }

    double pointBox2(const Vector3d &p, const Vector3d &lo, const Vector3d &hi)
    {
        const Vector3d e = (lo - p).cwiseMax(p - hi).cwiseMax(Vector3d::Zero());
        return e.squaredNorm();
    }

    /** Reference distance: minimum over all blocked voxels (and the outside of the grid) by enumeration. */
    double bruteDistance(const PlanningMap &map, const Vector3d &p)
    {
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < map.voxelCount(); ++i)
        {
            const Vector3i v = map.voxelAt(i);
            if (!map.isBlocked(v))
                continue;
            const Vector3d c = map.centerOf(v);
            const Vector3d h = Vector3d::Constant(map.resolution() / 2);
            best = std::min(best, std::sqrt(pointBox2(p, c - h, c + h)));
        }
        if (map.unknownIsObstacle())
        {
            const Vector3d lo = map.origin(), hi = map.origin() + map.dims().cast<double>() * map.resolution();
            for (int i = 0; i < 3; ++i)
                best = std::min({best, p[i] - lo[i], hi[i] - p[i]});
        }
        return std::max(0.0, best);
    }

    /** Reference segment-box distance: ternary search of the convex squared distance along the segment. */
    double bruteSegmentBox(const Vector3d &a, const Vector3d &b, const Vector3d &lo, const Vector3d &hi)
    {
        double l = 0.0, r = 1.0;
        for (int it = 0; it < 200; ++it)
        {
            const double m1 = l + (r - l) / 3, m2 = r - (r - l) / 3;
            if (pointBox2(a + m1 * (b - a), lo, hi) <= pointBox2(a + m2 * (b - a), lo, hi))
                r = m2;
            else
                l = m1;
        }
        return std::sqrt(pointBox2(a + 0.5 * (l + r) * (b - a), lo, hi));
    }

    /** Reference: does the segment [a, b] intersect the closed box? (slab method) */
    bool segmentHitsBox(const Vector3d &a, const Vector3d &b, const Vector3d &lo, const Vector3d &hi, double &tEnter)
    {
        double t0 = 0.0, t1 = 1.0;
        const Vector3d d = b - a;
        for (int i = 0; i < 3; ++i)
        {
            if (d[i] == 0.0)
            {
                if (a[i] < lo[i] || a[i] > hi[i])
                    return false;
                continue;
            }
            double ta = (lo[i] - a[i]) / d[i], tb = (hi[i] - a[i]) / d[i];
            if (ta > tb)
                std::swap(ta, tb);
            t0 = std::max(t0, ta);
            t1 = std::min(t1, tb);
            if (t0 > t1)
                return false;
        }
        tEnter = t0;
        return true;
    }
}  // namespace

TEST(PlanningMap, SnapshotStatesAndCounts)
{
    auto tree = errt::test::makeTree(1.0);
    errt::test::fillBox(*tree, {0, 0, 0}, {4, 4, 2}, false);
    errt::test::setVoxel(*tree, 1, 1, 1, true);
    PlanningMap map(tree, box({0, 0, 0}, {4, 4, 3}), opts(0.3));
    EXPECT_EQ(map.dims(), Vector3i(4, 4, 3));
    EXPECT_EQ(map.state({1, 1, 1}), VoxelState::Occupied);
    EXPECT_EQ(map.state({2, 1, 1}), VoxelState::Free);
    EXPECT_EQ(map.state({2, 1, 2}), VoxelState::Unknown);
    EXPECT_EQ(map.state({-1, 0, 0}), VoxelState::Unknown);
    EXPECT_EQ(map.stateAt({1.5, 1.5, 1.5}), VoxelState::Occupied);
    EXPECT_EQ(map.count(VoxelState::Occupied), 1u);
    EXPECT_EQ(map.count(VoxelState::Free), 31u);
    EXPECT_EQ(map.count(VoxelState::Unknown), 16u);
    EXPECT_TRUE(map.isBlocked({2, 1, 2}));
    PlanningMap lenient(tree, box({0, 0, 0}, {4, 4, 3}), opts(0.3, 0.0, false));
    EXPECT_FALSE(lenient.isBlocked({2, 1, 2}));
    EXPECT_TRUE(lenient.isBlocked({1, 1, 1}));
}

TEST(PlanningMap, NegativeCoordinatesAndPrunedLeaves)
{
    auto tree = errt::test::makeTree(0.5);
    errt::test::fillBox(*tree, {-8, -8, -8}, {8, 8, 8}, false);  // prunes into large leaves
    tree->prune();
    errt::test::setVoxel(*tree, -3, 2, -1, true);
    PlanningMap map(tree, box({-4, -4, -4}, {4, 4, 4}), opts(0.2));
    EXPECT_EQ(map.dims(), Vector3i(16, 16, 16));
    EXPECT_EQ(map.count(VoxelState::Occupied), 1u);
    EXPECT_EQ(map.count(VoxelState::Unknown), 0u);
    EXPECT_EQ(map.stateAt({-1.25, 1.25, -0.25}), VoxelState::Occupied);
    EXPECT_EQ(map.stateAt({-1.51, 1.25, -0.25}), VoxelState::Free);
}

TEST(PlanningMap, PoolingRules)
{
    // Octree at 0.5 m, grid at 1 m: each coarse voxel pools 2 x 2 x 2 fine voxels.
    auto tree = errt::test::makeTree(0.5);
    errt::test::fillBox(*tree, {0, 0, 0}, {2, 2, 2}, false);  // coarse (0,0,0): all free -> free
    errt::test::fillBox(*tree, {2, 0, 0}, {4, 2, 2}, false);  // coarse (1,0,0): free + one occupied -> occupied
    errt::test::setVoxel(*tree, 3, 1, 1, true);
    errt::test::fillBox(*tree, {4, 0, 0}, {6, 2, 1}, false);  // coarse (2,0,0): half free, half unknown -> unknown
    errt::test::setVoxel(*tree, 6, 0, 0, true);               // coarse (3,0,0): one occupied, rest unknown -> occupied
    PlanningMap map(tree, box({0, 0, 0}, {5, 1, 1}), opts(0.1, 1.0));
    EXPECT_DOUBLE_EQ(map.resolution(), 1.0);
    EXPECT_EQ(map.state({0, 0, 0}), VoxelState::Free);
    EXPECT_EQ(map.state({1, 0, 0}), VoxelState::Occupied);
    EXPECT_EQ(map.state({2, 0, 0}), VoxelState::Unknown);
    EXPECT_EQ(map.state({3, 0, 0}), VoxelState::Occupied);
    EXPECT_EQ(map.state({4, 0, 0}), VoxelState::Unknown);
}

TEST(PlanningMap, BadInput)
{
    auto tree = errt::test::makeTree(0.5);
    errt::test::fillBox(*tree, {0, 0, 0}, {4, 4, 4}, false);
    const Bounds b = box({0, 0, 0}, {2, 2, 2});
    EXPECT_THROW(PlanningMap(nullptr, b, opts(0.2)), errt::Exception);
    EXPECT_THROW(PlanningMap(errt::test::makeTree(0.5), b, opts(0.2)), errt::Exception);  // empty tree
    EXPECT_THROW(PlanningMap(tree, b, opts(-0.1)), errt::Exception);
    EXPECT_THROW(PlanningMap(tree, b, opts(std::nan(""))), errt::Exception);
    EXPECT_THROW(PlanningMap(tree, b, opts(0.2, 0.75)), errt::Exception);  // not a multiple of 0.5
    EXPECT_THROW(PlanningMap(tree, b, opts(0.2, -1.0)), errt::Exception);
    EXPECT_THROW(PlanningMap(tree, box({0, 0, 0}, {0, 2, 2}), opts(0.2)), errt::Exception);
    EXPECT_THROW(PlanningMap(tree, box({0, 0, std::nan("")}, {2, 2, 2}), opts(0.2)), errt::Exception);
    EXPECT_THROW(PlanningMap(tree, box({10, 10, 10}, {12, 12, 12}), opts(0.2)), errt::Exception);  // outside
    // Bounds far beyond the map: rejected before any index is computed (1e300 would overflow an int), and before
    // a grid of more than kMaxVoxels is allocated (1e7 m of 0.5 m voxels by 8 x 8 is 1.3e9).
    for (const double far : {1e300, 1e7})
    {
        try
        {
            PlanningMap(tree, box({0, 0, 0}, {far, 4, 4}), opts(0.2));
            ADD_FAILURE() << "bounds up to " << far << " were accepted";
        }
        catch (const errt::Exception &e)
        {
            EXPECT_NE(std::string(e.what()).find("would make a grid of"), std::string::npos) << e.what();
        }
    }
    EXPECT_NO_THROW(PlanningMap(tree, box({0, 0, 0}, {1000, 4, 4}), opts(0.2)));  // 128 000 voxels: fine
    try
    {
        PlanningMap(tree, b, opts(0.2, 0.75));
    }
    catch (const errt::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("integer multiple"), std::string::npos) << e.what();
    }
}

TEST(PlanningMap, SphereOneCentimetreIntoWall)
{
    auto tree = errt::test::makeTree(1.0);
    errt::test::fillBox(*tree, {0, 0, 0}, {10, 6, 6}, false);
    errt::test::fillBox(*tree, {5, 0, 0}, {6, 6, 6}, true);  // wall occupying x in [5, 6)
    PlanningMap map(tree, box({0, 0, 0}, {10, 6, 6}), opts(0.4));
    EXPECT_FALSE(map.isSphereFree({5.0 - 0.4 + 0.01, 3.0, 3.0}));
    EXPECT_TRUE(map.isSphereFree({5.0 - 0.4 - 0.01, 3.0, 3.0}));
    EXPECT_FALSE(map.isSphereFree({6.0 + 0.4 - 0.01, 3.2, 2.7}));
    EXPECT_TRUE(map.isSphereFree({6.0 + 0.4 + 0.01, 3.2, 2.7}));
    EXPECT_FALSE(map.isSphereFree({5.5, 3.0, 3.0}));
    EXPECT_FALSE(map.isSphereFree({std::nan(""), 3.0, 3.0}));
    EXPECT_NEAR(map.distanceToBlocked({4.0, 3.0, 3.0}), 1.0, 1e-12);
}

TEST(PlanningMap, SphereNearAnEdgeUsesEuclideanDistance)
{
    auto tree = errt::test::makeTree(1.0);
    errt::test::fillBox(*tree, {0, 0, 0}, {6, 6, 6}, false);
    errt::test::setVoxel(*tree, 3, 3, 3, true);  // box [3,4]^3
    PlanningMap map(tree, box({0, 0, 0}, {6, 6, 6}), opts(0.5));
    // Diagonal to the edge x = 3, y = 3: distance sqrt(2) * 0.34 = 0.48 < 0.5 (hit), 0.36 -> 0.509 (free).
    EXPECT_FALSE(map.isSphereFree({3 - 0.34, 3 - 0.34, 3.5}));
    EXPECT_TRUE(map.isSphereFree({3 - 0.36, 3 - 0.36, 3.5}));
    // Corner: sqrt(3) * 0.28 = 0.485 (hit), 0.30 -> 0.52 (free).
    EXPECT_FALSE(map.isSphereFree({3 - 0.28, 3 - 0.28, 3 - 0.28}));
    EXPECT_TRUE(map.isSphereFree({3 - 0.30, 3 - 0.30, 3 - 0.30}));
}

TEST(PlanningMap, OutsideTheGridIsUnknown)
{
    auto tree = errt::test::makeTree(1.0);
    errt::test::fillBox(*tree, {0, 0, 0}, {4, 4, 4}, false);
    PlanningMap strict(tree, box({0, 0, 0}, {4, 4, 4}), opts(0.4));
    EXPECT_FALSE(strict.isSphereFree({0.3, 2, 2}));  // the sphere pokes out of the grid
    EXPECT_TRUE(strict.isSphereFree({0.5, 2, 2}));
    PlanningMap lenient(tree, box({0, 0, 0}, {4, 4, 4}), opts(0.4, 0.0, false));
    EXPECT_TRUE(lenient.isSphereFree({0.3, 2, 2}));
    EXPECT_TRUE(std::isinf(lenient.distanceToBlocked({2, 2, 2})));
}

TEST(PlanningMap, DistanceToBlockedFromOutsideTheGrid)
{
    // A 2 m grid whose x = 0 layer is occupied; unknown space does not block, so a point outside the grid is
    // measured to that layer. The shell search stopped after dims + 1 shells around the point, short of the
    // grid, and returned infinity.
    auto tree = errt::test::makeTree(1.0);
    errt::test::fillBox(*tree, {0, 0, 0}, {2, 2, 2}, false);
    errt::test::fillBox(*tree, {0, 0, 0}, {1, 2, 2}, true);
    PlanningMap lenient(tree, box({0, 0, 0}, {2, 2, 2}), opts(0.1, 0.0, false));
    EXPECT_NEAR(lenient.distanceToBlocked({3, 1, 1}), 2.0, 1e-12);
    EXPECT_NEAR(lenient.distanceToBlocked({7.5, 1, 1}), 6.5, 1e-12);
    EXPECT_NEAR(lenient.distanceToBlocked({1.5, 1, 6}), std::hypot(0.5, 4.0), 1e-12);
    // The shells start at the grid: a point 100 km away is one shell's work, not a million.
    EXPECT_NEAR(lenient.distanceToBlocked({1e5, 1, 1}), 1e5 - 1.0, 1e-6);
}

TEST(PlanningMap, RayThroughAVoxelCornerIsBlockedInBothDirections)
{
    // (0.5, 0.5) -> (1.5, 7.5) passes through the corner (1, 4) of the occupied voxel (1, 3) at t = 0.5 exactly;
    // its crossing time of y = 4, summed in steps of 1/7, came out 0.49999999999999994, so the forward ray missed
    // the corner (not blocked) while the reverse ray hit it.
    auto tree = errt::test::makeTree(1.0);
    errt::test::fillBox(*tree, {0, 0, 0}, {3, 9, 3}, false);
    errt::test::setVoxel(*tree, 1, 3, 1, true);
    PlanningMap map(tree, box({0, 0, 0}, {3, 9, 3}), opts(0.1, 0.0, false));
    const Vector3d a(0.5, 0.5, 1.5), b(1.5, 7.5, 1.5);
    const auto forward = map.castRay(a, b), backward = map.castRay(b, a);
    EXPECT_TRUE(forward.blocked);
    EXPECT_TRUE(backward.blocked);
    EXPECT_EQ(forward.voxel, Vector3i(1, 3, 1));
    EXPECT_EQ(backward.voxel, Vector3i(1, 3, 1));
}

TEST(PlanningMap, RaysBetweenVoxelCentresAreBlockedAlikeInBothDirections)
{
    // Rays between voxel centres pass through edges and corners often; with both end voxels exempt the answer must
    // not depend on the direction. A 0.5 m grid, so that the coordinates are not small integers.
    auto tree = errt::test::randomTree(0.5, {16, 16, 6}, 0.08, 0.08, 5);
    PlanningMap map(tree, box({0, 0, 0}, {8, 8, 3}), opts(0.1, 0.0, false));
    std::mt19937 rng(9);
    std::uniform_int_distribution<int> xy(0, 15), z(0, 5);
    std::size_t blocked = 0, free = 0;
    for (int k = 0; k < 20000; ++k)
    {
        const Vector3d a = map.centerOf(Vector3i(xy(rng), xy(rng), z(rng)));
        const Vector3d b = map.centerOf(Vector3i(xy(rng), xy(rng), z(rng)));
        const bool forward = map.castRay(a, b, true, false).blocked;
        ASSERT_EQ(forward, map.castRay(b, a, true, false).blocked) << a.transpose() << " -> " << b.transpose();
        ++(forward ? blocked : free);
    }
    // Both answers occur often: a ray cast that always said one of them would not pass.
    EXPECT_GT(blocked, 1000u);
    EXPECT_GT(free, 1000u);
}

TEST(PlanningMap, RayBlockedBySingleUnknownVoxel)
{
    auto tree = errt::test::makeTree(1.0);
    errt::test::fillBox(*tree, {0, 0, 0}, {10, 3, 3}, false);
    tree->deleteNode(tree->coordToKey(5.5, 1.5, 1.5));  // one unknown voxel in the corridor
    PlanningMap map(tree, box({0, 0, 0}, {10, 3, 3}), opts(0.4));
    ASSERT_EQ(map.state({5, 1, 1}), VoxelState::Unknown);
    const auto hit = map.castRay({0.5, 1.5, 1.5}, {9.5, 1.5, 1.5});
    EXPECT_TRUE(hit.blocked);
    EXPECT_EQ(hit.voxel, Vector3i(5, 1, 1));
    EXPECT_EQ(hit.state, VoxelState::Unknown);
    EXPECT_FALSE(map.castRay({0.5, 1.5, 1.5}, {9.5, 1.5, 1.5}, false).blocked);
    // A ray slightly off the voxel misses it.
    EXPECT_FALSE(map.castRay({0.5, 1.5, 1.5}, {9.5, 2.9, 1.5}).blocked);
    // The target voxel itself does not block line of sight to it; the sensor's own voxel never blocks.
    EXPECT_TRUE(map.hasLineOfSight({0.5, 1.5, 1.5}, {5, 1, 1}));
    EXPECT_FALSE(map.hasLineOfSight({0.5, 1.5, 1.5}, {6, 1, 1}));
    EXPECT_TRUE(map.castRay({0.5, 1.5, 1.5}, {5.5, 1.5, 1.5}, true, true).blocked);
    EXPECT_FALSE(map.castRay({5.5, 1.5, 1.5}, {9.5, 1.5, 1.5}).blocked);
}

TEST(PlanningMap, RayThroughAnEdgeVisitsBothSides)
{
    auto tree = errt::test::makeTree(1.0);
    errt::test::fillBox(*tree, {0, 0, 0}, {3, 3, 1}, false);
    errt::test::setVoxel(*tree, 1, 0, 0, true);
    PlanningMap map(tree, box({0, 0, 0}, {3, 3, 1}), opts(0.1));
    // From the centre of (0,0) to the centre of (2,2): passes exactly through the corner (1,1); the voxel (1,0)
    // touches the ray there.
    EXPECT_TRUE(map.castRay({0.5, 0.5, 0.5}, {2.5, 2.5, 0.5}).blocked);
}

TEST(PlanningMap, RayAgreesWithBruteForceOnRandomMaps)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 8.0);
    for (std::uint32_t seed = 0; seed < 10; ++seed)
    {
        auto tree = errt::test::randomTree(1.0, {8, 8, 8}, 0.05, 0.05, seed);
        errt::test::setVoxel(*tree, 0, 0, 0, false);
        PlanningMap map(tree, box({0, 0, 0}, {8, 8, 8}), opts(0.1));
        for (int k = 0; k < 300; ++k)
        {
            const Vector3d a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
            const Vector3i first = map.indexOf(a), last = map.indexOf(b);
            // Reference: the blocking voxel intersected first along the segment.
            double bestT = 2.0;
            Vector3i bestV(-1, -1, -1);
            for (std::size_t i = 0; i < map.voxelCount(); ++i)
            {
                const Vector3i v = map.voxelAt(i);
                if (v == first || v == last || map.state(v) == VoxelState::Free)
                    continue;
                const Vector3d lo = map.centerOf(v) - Vector3d::Constant(0.5);
                double t;
                if (segmentHitsBox(a, b, lo, lo + Vector3d::Ones(), t) && t < bestT)
                {
                    bestT = t;
                    bestV = v;
                }
            }
            const auto hit = map.castRay(a, b);
            ASSERT_EQ(hit.blocked, bestT <= 1.0) << "seed " << seed << " ray " << k;
            if (hit.blocked)
            {
                EXPECT_EQ(hit.voxel, bestV);
            }
        }
    }
}

TEST(PlanningMap, ClearanceAndSphereAgreeWithBruteForce)
{
    std::mt19937 rng(3);
    for (std::uint32_t seed = 0; seed < 6; ++seed)
    {
        const double res = seed % 2 ? 0.5 : 1.0;
        auto tree = errt::test::randomTree(res, {10, 10, 6}, 0.08, 0.04, seed);
        const bool unknownBlocks = seed % 3 != 0;
        const double radius = 0.15 + 0.2 * seed;
        const Vector3d hi = Vector3d(10, 10, 6) * res;
        PlanningMap map(tree, box({0, 0, 0}, hi), opts(radius, 0.0, unknownBlocks));
        std::uniform_real_distribution<double> ux(0.0, hi.x()), uz(0.0, hi.z());
        for (int k = 0; k < 400; ++k)
        {
            const Vector3d p(ux(rng), ux(rng), uz(rng));
            const double ref = bruteDistance(map, p);
            ASSERT_NEAR(map.distanceToBlocked(p), ref, 1e-9) << "seed " << seed << " p " << p.transpose();
            if (std::abs(ref - radius) > 1e-9)
            {
                ASSERT_EQ(map.isSphereFree(p), ref >= radius) << "seed " << seed << " p " << p.transpose();
            }
        }
    }
}

TEST(PlanningMap, SegmentAgreesWithBruteForceOnRandomMaps)
{
    std::mt19937 rng(11);
    for (std::uint32_t seed = 0; seed < 6; ++seed)
    {
        auto tree = errt::test::randomTree(1.0, {10, 10, 5}, 0.03, 0.02, seed + 100);
        const double radius = 0.1 + 0.1 * seed;
        PlanningMap map(tree, box({0, 0, 0}, {10, 10, 5}), opts(radius));
        std::uniform_real_distribution<double> ux(0.0, 10.0), uz(0.0, 5.0), step(-2.5, 2.5);
        int free = 0, blocked = 0;
        for (int k = 0; k < 300; ++k)
        {
            const Vector3d a(ux(rng), ux(rng), uz(rng));
            const Vector3d b = (a + Vector3d(step(rng), step(rng), step(rng)))
                                   .cwiseMax(Vector3d::Zero())
                                   .cwiseMin(Vector3d(10, 10, 5));
            double ref = std::numeric_limits<double>::infinity();
            for (std::size_t i = 0; i < map.voxelCount(); ++i)
            {
                const Vector3i v = map.voxelAt(i);
                if (!map.isBlocked(v))
                    continue;
                const Vector3d lo = map.centerOf(v) - Vector3d::Constant(0.5);
                ref = std::min(ref, bruteSegmentBox(a, b, lo, lo + Vector3d::Ones()));
            }
            for (int i = 0; i < 3; ++i)  // the outside of the grid is unknown, hence blocked
                ref = std::min({ref, a[i], b[i], (i == 2 ? 5.0 : 10.0) - a[i], (i == 2 ? 5.0 : 10.0) - b[i]});
            if (std::abs(ref - radius) < 1e-7)
                continue;
            const bool expected = ref >= radius;
            (expected ? free : blocked)++;
            ASSERT_EQ(map.isSegmentFree(a, b), expected)
                << "seed " << seed << " a " << a.transpose() << " b " << b.transpose() << " ref " << ref;
        }
        EXPECT_GT(free, 5);
        EXPECT_GT(blocked, 5);
    }
}

TEST(PlanningMap, UnknownEnumeration)
{
    auto tree = errt::test::randomTree(1.0, {8, 8, 4}, 0.1, 0.3, 5);
    PlanningMap map(tree, box({0, 0, 0}, {8, 8, 4}), opts(0.2));
    const Vector3d lo(1.2, 0.4, 0.5), hi(6.5, 5.5, 2.5);
    std::size_t brute = 0;
    for (std::size_t i = 0; i < map.voxelCount(); ++i)
    {
        const Vector3i v = map.voxelAt(i);
        const Vector3d c = map.centerOf(v);
        if (map.state(v) == VoxelState::Unknown && (c.array() >= lo.array()).all() && (c.array() <= hi.array()).all())
            ++brute;
    }
    EXPECT_EQ(map.unknownInBox(lo, hi).size(), brute);
    EXPECT_GT(brute, 0u);
    std::size_t cyl = 0, cylBrute = 0;
    const Vector3d axis(4.1, 3.7, 0);
    map.forEachUnknownInCylinder(axis, 2.6, 0.5, 2.5, [&](const Vector3i &) { ++cyl; });
    for (std::size_t i = 0; i < map.voxelCount(); ++i)
    {
        const Vector3i v = map.voxelAt(i);
        const Vector3d c = map.centerOf(v);
        if (map.state(v) == VoxelState::Unknown && std::hypot(c.x() - axis.x(), c.y() - axis.y()) <= 2.6 &&
            c.z() >= 0.5 && c.z() <= 2.5)
            ++cylBrute;
    }
    EXPECT_EQ(cyl, cylBrute);
}

TEST(PlanningMap, PoolFactorIsTheIntegerRatioOfTheResolutionsOrZero)
{
    EXPECT_EQ(PlanningMap::poolFactor(0.5, 0.5), 1);
    EXPECT_EQ(PlanningMap::poolFactor(1.0, 0.5), 2);
    EXPECT_EQ(PlanningMap::poolFactor(1.0 + 1e-9, 0.5), 2);
    EXPECT_EQ(PlanningMap::poolFactor(0.75, 0.5), 0);
    EXPECT_EQ(PlanningMap::poolFactor(0.2, 0.5), 0);
    EXPECT_EQ(PlanningMap::poolFactor(1e300, 0.5), 0);
    EXPECT_EQ(PlanningMap::poolFactor(std::nan(""), 0.5), 0);
}

TEST(PlanningMap, ACrossingJustPastTheEndIsNoTie)
{
    // The segment ends 1e-10 before the grid's face y = 3, where its y crossing would come just after its end:
    // counted as a tie, it stepped out of the end voxel and out of the grid (a read past the grid, and a block
    // reported at (1, 3, 0) although the segment is free).
    auto tree = errt::test::makeTree(1.0);
    errt::test::fillBox(*tree, {0, 0, 0}, {3, 3, 2}, false);
    errt::test::setVoxel(*tree, 1, 0, 1, true);
    PlanningMap map(tree, box({0, 0, 0}, {3, 3, 2}), opts(0.1, 0.0, false));
    const Vector3d a(0.5, 1.5, 0.5), b(1.0 + 1e-10, 3.0 - 1e-10, 0.5);
    EXPECT_FALSE(map.castRay(a, b, false, true).blocked);
    EXPECT_TRUE(map.isSegmentFree(a, b));
}

TEST(PlanningMap, FarEndsCostOneGridAndKeepTheAnswer)
{
    // An 8 m grid, free but for voxel (4, 4, 4). Ends up to 1e12 m away used to be traversed voxel by voxel (a
    // segment to 1e7 m took seconds) and their voxel coordinates overflowed an int.
    auto tree = errt::test::makeTree(1.0);
    errt::test::fillBox(*tree, {0, 0, 0}, {8, 8, 8}, false);
    errt::test::setVoxel(*tree, 4, 4, 4, true);
    const PlanningMap strict(tree, box({0, 0, 0}, {8, 8, 8}), opts(0.4));
    const PlanningMap lenient(tree, box({0, 0, 0}, {8, 8, 8}), opts(0.4, 0.0, false));
    const double far = 1e12;

    // Unknown voxels not blocking: only the part in the grid is traversed.
    auto hit = lenient.castRay({-far, 4.5, 4.5}, {far, 4.5, 4.5}, false);
    EXPECT_TRUE(hit.blocked);
    EXPECT_EQ(hit.voxel, Vector3i(4, 4, 4));
    EXPECT_LE(hit.cellsVisited, 6u);
    hit = lenient.castRay({-far, 1.5, 4.5}, {far, 1.5, 4.5}, false);
    EXPECT_FALSE(hit.blocked);
    EXPECT_LE(hit.cellsVisited, 10u);
    EXPECT_EQ(lenient.castRay({-far, 1e9, 4.5}, {far, 1e9, 4.5}, false).cellsVisited, 0u);

    // Unknown voxels blocking: a ray leaving the grid is stopped by the first voxel outside.
    hit = strict.castRay({2.5, 1.5, 4.5}, {far, 1.5, 4.5});
    EXPECT_TRUE(hit.blocked);
    EXPECT_EQ(hit.voxel, Vector3i(8, 1, 4));
    EXPECT_EQ(hit.state, VoxelState::Unknown);
    hit = strict.castRay({2.5, 1.5, 4.5}, {-far, 1.5, 4.5});
    EXPECT_EQ(hit.voxel, Vector3i(-1, 1, 4));
    // From the second ring outward, the first voxel after the ray's own (the third ring) stops it.
    hit = strict.castRay({-1.5, 1.5, 4.5}, {-far, 1.5, 4.5});
    EXPECT_TRUE(hit.blocked);
    EXPECT_EQ(hit.voxel, Vector3i(-3, 1, 4));
    // From farther out, the voxel after the ray's own, as for any ray.
    hit = strict.castRay({-99.5, 1.5, 4.5}, {2.5, 1.5, 4.5});
    EXPECT_EQ(hit.voxel, Vector3i(-99, 1, 4));
    EXPECT_FALSE(strict.castRay({-99.5, 1.5, 4.5}, {-98.5, 1.5, 4.5}).blocked);  // its own voxel and its end's
    // Beyond 2^28 voxels from the grid, blocked as for a non-finite end.
    hit = strict.castRay({-far, 1.5, 4.5}, {2.5, 1.5, 4.5});
    EXPECT_TRUE(hit.blocked);
    EXPECT_EQ(hit.voxel, Vector3i(-1, -1, -1));
    EXPECT_TRUE(strict.castRay({1e300, 1.5, 4.5}, {2.5, 1.5, 4.5}).blocked);

    // Swept spheres: far ends are free when unknown space does not block, and collide when it does.
    EXPECT_TRUE(lenient.isSegmentFree({-far, 1.5, 4.5}, {far, 1.5, 4.5}));
    EXPECT_FALSE(lenient.isSegmentFree({-far, 4.5, 4.5}, {far, 4.5, 4.5}));
    EXPECT_FALSE(lenient.isSegmentFree({-far, 4.5, 3.6}, {far, 4.5, 3.6}));  // 0.4 m radius, 0.4 m below the box
    EXPECT_TRUE(lenient.isSegmentFree({-far, 4.5, 3.55}, {far, 4.5, 3.55}));
    EXPECT_TRUE(lenient.isSegmentFree({-far, 1e9, 4.5}, {far, -1e9, 4.5}));
    EXPECT_TRUE(lenient.isSegmentFree({1e300, 1.5, 4.5}, {2.5, 1.5, 4.5}));
    EXPECT_FALSE(strict.isSegmentFree({2.5, 1.5, 4.5}, {far, 1.5, 4.5}));
    EXPECT_FALSE(strict.isSegmentFree({-far, 1.5, 4.5}, {2.5, 1.5, 4.5}));

    // Points: coordinates saturate, far points are outside (unknown).
    EXPECT_EQ(strict.indexOf({1e300, -1e300, 0.5}), Vector3i(errt::kGridIndexLimit, -errt::kGridIndexLimit, 0));
    EXPECT_EQ(strict.indexOf({std::nan(""), 0.5, 0.5}).x(), -errt::kGridIndexLimit);
    EXPECT_EQ(strict.stateAt({far, 0.5, 0.5}), VoxelState::Unknown);
    EXPECT_FALSE(strict.isSphereFree({far, 0.5, 0.5}));
    EXPECT_TRUE(lenient.isSphereFree({far, 0.5, 0.5}));
    EXPECT_TRUE(lenient.isSphereFree({1e300, 1e300, 1e300}));
    EXPECT_NEAR(lenient.distanceToBlocked({far, 4.5, 4.5}), far - 5.0, 1e-3);
    EXPECT_EQ(strict.unknownInBox({-1e300, -1e300, -1e300}, {1e300, 1e300, 1e300}).size(), 0u);
}

TEST(PlanningMap, RaysAndSegmentsWithEndsOutsideAgreeWithBruteForce)
{
    // Unknown space not blocking: only the grid's voxels matter, wherever the ends lie; ends from 20 voxels before
    // the grid to 20 after it check that clipping the segment to the grid changes no answer.
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(-20.0, 28.0);
    for (std::uint32_t seed = 0; seed < 6; ++seed)
    {
        auto tree = errt::test::randomTree(1.0, {8, 8, 8}, 0.12, 0.05, seed + 40);
        errt::test::setVoxel(*tree, 0, 0, 0, false);
        const double radius = 0.2 + 0.15 * seed;
        PlanningMap map(tree, box({0, 0, 0}, {8, 8, 8}), opts(radius, 0.0, false));
        int blockedRays = 0, freeSegments = 0, blockedSegments = 0;
        for (int k = 0; k < 300; ++k)
        {
            const Vector3d a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
            const Vector3i first = map.indexOf(a), last = map.indexOf(b);
            double bestT = 2.0, nearest = std::numeric_limits<double>::infinity();
            Vector3i bestV(-1, -1, -1);
            for (std::size_t i = 0; i < map.voxelCount(); ++i)
            {
                const Vector3i v = map.voxelAt(i);
                const Vector3d lo = map.centerOf(v) - Vector3d::Constant(0.5);
                if (map.isBlocked(v))
                    nearest = std::min(nearest, bruteSegmentBox(a, b, lo, lo + Vector3d::Ones()));
                if (v == first || v == last || map.state(v) != VoxelState::Occupied)
                    continue;
                double t;
                if (segmentHitsBox(a, b, lo, lo + Vector3d::Ones(), t) && t < bestT)
                {
                    bestT = t;
                    bestV = v;
                }
            }
            const auto hit = map.castRay(a, b, false);
            ASSERT_EQ(hit.blocked, bestT <= 1.0) << "seed " << seed << " ray " << k;
            if (hit.blocked)
            {
                ++blockedRays;
                EXPECT_EQ(hit.voxel, bestV);
            }
            if (std::abs(nearest - radius) > 1e-7)
            {
                (nearest >= radius ? freeSegments : blockedSegments)++;
                ASSERT_EQ(map.isSegmentFree(a, b), nearest >= radius)
                    << "seed " << seed << " a " << a.transpose() << " b " << b.transpose();
            }
        }
        EXPECT_GT(blockedRays, 10);
        EXPECT_GT(freeSegments, 10);
        EXPECT_GT(blockedSegments, 10);
    }
}

TEST(PlanningMap, TiesOnTheGridsFaceStayInsideTheGrid)
{
    // Unknown voxels not blocking, 8 m grid at 1 m. (3, 1) -> (0, 4) ends on the grid's face x = 0 at a voxel corner:
    // the last tie, at t = 1, stepped to (-1, 4, 4) and read the voxel array at its wrapped index, which is voxel
    // (7, 3, 4): occupied, it blocked the ray there.
    auto tree = errt::test::makeTree(1.0);
    errt::test::fillBox(*tree, {0, 0, 0}, {8, 8, 8}, false);
    errt::test::setVoxel(*tree, 7, 3, 4, true);
    const PlanningMap map(tree, box({0, 0, 0}, {8, 8, 8}), opts(0.1, 0.0, false));
    EXPECT_FALSE(map.castRay({3, 1, 4.5}, {0, 4, 4.5}, false).blocked);
    EXPECT_FALSE(map.castRay({1, 0.5, 3}, {4, 0.5, 0}, false).blocked);  // read below the array
    EXPECT_TRUE(map.isSegmentFree({3, 1, 4.5}, {0.1, 3.9, 4.5}));
    // The same line from outside the grid: cut at the face, the traversal started at that corner.
    EXPECT_FALSE(map.castRay({3, 1, 4.5}, {-3, 7, 4.5}, false).blocked);

    // A segment crossing the grid's face at a voxel edge touches the voxel beside the edge: cut exactly at the face,
    // the traversal started past the tie and missed (0, 3, 4).
    auto tree2 = errt::test::makeTree(1.0);
    errt::test::fillBox(*tree2, {0, 0, 0}, {8, 8, 8}, false);
    errt::test::setVoxel(*tree2, 0, 3, 4, true);
    const PlanningMap edge(tree2, box({0, 0, 0}, {8, 8, 8}), opts(0.1, 0.0, false));
    const auto hit = edge.castRay({-3, 1, 4.5}, {3, 7, 4.5}, false);
    EXPECT_TRUE(hit.blocked);
    EXPECT_EQ(hit.voxel, Vector3i(0, 3, 4));
}
