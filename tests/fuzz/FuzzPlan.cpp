// libFuzzer target: ExplorationProblem::solve() on random small maps. The bytes decode into a 6 x 6 x 3 grid of
// free / occupied / unknown voxels (2 bits each), the bounds, the robot's state and a few small parameters (the
// planner among ERRT, RRT*, NBVP and Frontier). solve() must return or throw errt::Exception, and a Selected
// result's path must lie inside the bounds and in known free voxels (sampled finely along every segment).

#include "FuzzCommon.h"

#include <errt/Exception.h>
#include <errt/map/Bounds.h>
#include <errt/planners/ExplorationProblem.h>

#include <octomap/OcTree.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>

namespace
{
    constexpr int kNx = 6, kNy = 6, kNz = 3;
    constexpr double kRes = 0.5;

    /** Reads bytes one by one; zeros once they run out. */
    class Bytes
    {
    public:
        Bytes(const std::uint8_t *data, std::size_t size) : data_(data), size_(size) {}
        unsigned next() { return pos_ < size_ ? data_[pos_++] : 0u; }
        /** A value in [lo, hi] from one byte. */
        double unit(double lo, double hi) { return lo + (hi - lo) * next() / 255.0; }

    private:
        const std::uint8_t *data_;
        std::size_t size_;
        std::size_t pos_{0};
    };

    bool knownFree(const octomap::OcTree &tree, const errt::Bounds &bounds, const Eigen::Vector3d &p)
    {
        for (int a = 0; a < 3; ++a)
            if (!(p[a] >= bounds.min[a] - 1e-9 && p[a] <= bounds.max[a] + 1e-9))
                return false;
        const octomap::OcTreeNode *node = tree.search(p.x(), p.y(), p.z());
        return node != nullptr && !tree.isNodeOccupied(node);
    }

    /** A finding: the reason and the result on stderr, then a crash for libFuzzer. */
    [[noreturn]] void fail(const char *reason, const errt::ExplorationProblem::Result &result)
    {
        std::fprintf(stderr, "fuzz_plan: %s (outcome %s, %zu path points)\n", reason, errt::toString(result.outcome),
                     result.path.size());
        for (const Eigen::Vector3d &q : result.path)
            std::fprintf(stderr, "  %.17g %.17g %.17g\n", q.x(), q.y(), q.z());
        __builtin_trap();
    }
}  // namespace

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
    errt::fuzz::quietOmpl();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    Bytes in(data, size);
    // The map: codes 0 and 1 free, 2 occupied, 3 unknown (absent from the tree).
    auto tree = std::make_shared<octomap::OcTree>(kRes);
    unsigned bits = 0, held = 0;
    for (int z = 0; z < kNz; ++z)
        for (int y = 0; y < kNy; ++y)
            for (int x = 0; x < kNx; ++x)
            {
                if (held == 0)
                {
                    bits = in.next();
                    held = 4;
                }
                const unsigned code = bits & 3u;
                bits >>= 2;
                --held;
                if (code == 3u)
                    continue;
                const octomap::OcTreeKey key = tree->coordToKey((x + 0.5) * kRes, (y + 0.5) * kRes, (z + 0.5) * kRes);
                tree->setNodeValue(key, code == 2u ? tree->getClampingThresMaxLog() : tree->getClampingThresMinLog());
            }

    // Bounds: the grid, optionally grown into unknown space or shrunk by up to a voxel on each side.
    errt::Bounds bounds;
    bounds.min = Eigen::Vector3d::Zero();
    bounds.max = Eigen::Vector3d(kNx * kRes, kNy * kRes, kNz * kRes);
    const unsigned boundsMode = in.next();
    if (boundsMode & 1u)
        bounds.min -= Eigen::Vector3d::Constant(in.unit(0.0, kRes));
    if (boundsMode & 2u)
        bounds.max += Eigen::Vector3d::Constant(in.unit(-kRes, kRes));

    // The robot: a point of the grid's box, a small velocity and attitude.
    Eigen::Vector3d position(in.unit(0.0, kNx * kRes), in.unit(0.0, kNy * kRes), in.unit(0.0, kNz * kRes));
    Eigen::Vector3d velocity(in.unit(-1.0, 1.0), in.unit(-1.0, 1.0), in.unit(-0.5, 0.5));
    const double roll = in.unit(-0.3, 0.3), pitch = in.unit(-0.3, 0.3);

    errt::ExplorationProblem::Parameters p;
    const unsigned flags = in.next();
    static const errt::ExplorationPlanner kPlanners[] = {
        errt::ExplorationPlanner::ERRT, errt::ExplorationPlanner::RRTstar, errt::ExplorationPlanner::NBVP,
        errt::ExplorationPlanner::Frontier};
    p.planner = kPlanners[flags & 3u];
    p.pruning = (flags & 4u) != 0;
    p.localBox = (flags & 8u) != 0;
    p.gRes = (flags & 16u) != 0 ? kRes : 0.0;
    p.nGoal = 1 + in.next() % 6;
    p.iter = 1 + in.next() % 150;
    p.nP = 1 + in.next() % 12;
    p.rS = in.unit(0.1, 5.0);
    p.thetaS = in.unit(0.01, 3.14);
    p.lS = in.unit(0.0, 0.5);
    p.robotRadius = in.unit(0.01, 0.6);
    p.range = in.unit(0.01, 3.0);
    p.goalRadius = in.unit(0.01, 1.0);
    p.interpolationSpacing = in.unit(0.05, 1.0);
    p.localBoxHalfExtent = Eigen::Vector3d::Constant(in.unit(0.1, 3.0));
    p.minGoalDistance = in.unit(0.0, 1.0) * ((flags & 32u) != 0);
    p.kD = in.unit(0.0, 3.0);
    p.kNu = in.unit(0.0, 3.0);
    p.kA = in.unit(0.0, 3.0);
    p.seed = 1 + in.next();

    errt::ExplorationProblem problem;
    errt::ExplorationProblem::Result result;
    try
    {
        result = problem.solve(tree, bounds, errt::ExplorationProblem::uavState(position, velocity, roll, pitch), p);
    }
    catch (const errt::Exception &)
    {
        return 0;
    }
    if (result.outcome != errt::ExplorationProblem::Outcome::Selected)
    {
        if (!result.path.empty())
            fail("a path without a selection", result);
        return 0;
    }
    // The baselines (NBVP, Frontier) choose their path without candidates: selected stays -1 for them.
    const bool candidates =
        p.planner == errt::ExplorationPlanner::ERRT || p.planner == errt::ExplorationPlanner::RRTstar;
    if (result.path.size() < 2 ||
        (candidates && (result.selected < 0 || result.selected >= static_cast<int>(result.candidates.size()))))
        fail("a selection without a path or candidate", result);
    for (std::size_t i = 0; i < result.path.size(); ++i)
    {
        const Eigen::Vector3d &a = result.path[i];
        if (!a.allFinite() || !knownFree(*tree, bounds, a))
            fail("a path point outside the bounds or not in a known free voxel", result);
        if (i + 1 == result.path.size())
            break;
        const Eigen::Vector3d &b = result.path[i + 1];
        const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (kRes / 8.0))));
        for (int s = 1; s < steps; ++s)
            if (!knownFree(*tree, bounds, a + (b - a) * (static_cast<double>(s) / steps)))
                fail("a path segment leaves the known free voxels or the bounds", result);
    }
    return 0;
}
