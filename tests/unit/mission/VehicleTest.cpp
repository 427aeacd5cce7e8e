// The simulated vehicle (RK4, noise, contact) and the reference-tracking controller.

#include <errt/Exception.h>
#include <errt/mission/PathFollower.h>
#include <errt/mission/VehicleSimulator.h>
#include <errt/nmpc/UavModel.h>
#include <errt/world/VoxelGrid.h>
#include <errt/world/World.h>

#include <gtest/gtest.h>

#include "ExpectThrow.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace
{
    /** An open world of free voxels (1 m) over [0, size], optionally with a rock slab x in [wallX, wallX + 1). */
    errt::World openWorld(const Eigen::Vector3i &size, int wallX = -1)
    {
        errt::VoxelGrid grid(Eigen::Vector3d::Zero(), 1.0, size, errt::VoxelState::Free);
        if (wallX >= 0)
            grid.fillBox(Eigen::Vector3i(wallX, 0, 0), Eigen::Vector3i(wallX, size.y() - 1, size.z() - 1),
                         errt::VoxelState::Occupied);
        return errt::World::fromGrid(grid);
    }

    std::shared_ptr<const errt::UavModel> model()
    {
        return std::make_shared<errt::UavModel>();
    }

    Eigen::VectorXd rest(const Eigen::Vector3d &p)
    {
        Eigen::VectorXd x = Eigen::VectorXd::Zero(8);
        x.head<3>() = p;
        return x;
    }

    /** Points from a to b every at most @p spacing metres (both ends included), as OMPL's interpolate gives. */
    void appendInterpolated(std::vector<Eigen::Vector3d> &out, const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                            double spacing)
    {
        const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing - 1e-9)));
        for (int i = out.empty() ? 0 : 1; i <= n; ++i)
            out.push_back(a + (b - a) * (static_cast<double>(i) / n));
    }

    double distanceToSegment(const Eigen::Vector3d &p, const Eigen::Vector3d &a, const Eigen::Vector3d &b)
    {
        const Eigen::Vector3d d = b - a;
        const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
        return (a + t * d - p).norm();
    }

    double distanceToPath(const Eigen::Vector3d &p, const std::vector<Eigen::Vector3d> &path)
    {
        double best = (p - path.front()).norm();
        for (std::size_t i = 0; i + 1 < path.size(); ++i)
            best = std::min(best, distanceToSegment(p, path[i], path[i + 1]));
        return best;
    }

    struct Tracking
    {
        double maxPathError{0.0};       // largest distance of the true position from the polyline
        double maxReferenceError{0.0};  // largest distance of the true position from the reference point
        double finalError{0.0};         // distance from the last point when finished
        double time{0.0};               // simulated time to finish
        bool finished{false};
    };

    /** Fly @p path from rest at its first point with the default follower at a 0.05 s control period. */
    Tracking fly(const std::vector<Eigen::Vector3d> &path, std::uint64_t seed = 1)
    {
        const errt::World world = openWorld(Eigen::Vector3i(30, 30, 8));
        errt::VehicleSimulator::Options vo;
        vo.seed = seed;
        errt::VehicleSimulator vehicle(model(), world, vo, rest(path.front()));
        errt::PathFollower follower(model(), errt::PathFollower::Options());
        follower.setPath(path);
        Tracking t;
        const double dt = 0.05;
        while (vehicle.time() < 60.0)
        {
            const Eigen::VectorXd x = vehicle.measuredState();
            if (follower.finished(x))
            {
                t.finished = true;
                break;
            }
            const Eigen::Vector3d u = follower.control(x, dt);
            vehicle.step(u, dt);
            const Eigen::Vector3d p = vehicle.truePosition();
            t.maxPathError = std::max(t.maxPathError, distanceToPath(p, path));
            t.maxReferenceError = std::max(t.maxReferenceError, (p - follower.reference()).norm());
        }
        t.time = vehicle.time();
        t.finalError = (vehicle.truePosition() - path.back()).norm();
        EXPECT_EQ(vehicle.contactCount(), 0u);
        return t;
    }

    using errt::test::expectThrowMentioning;
}  // namespace

TEST(VehicleSimulator, HoverInputKeepsTheVehicleInPlace)
{
    const errt::World world = openWorld(Eigen::Vector3i(10, 10, 6));
    auto m = model();
    errt::VehicleSimulator vehicle(m, world, errt::VehicleSimulator::Options(), rest(Eigen::Vector3d(5, 5, 3)));
    for (int i = 0; i < 200; ++i)
        vehicle.step(m->hoverInput(), 0.05);
    EXPECT_NEAR(vehicle.time(), 10.0, 1e-9);
    EXPECT_LT((vehicle.truePosition() - Eigen::Vector3d(5, 5, 3)).norm(), 1e-9);
    EXPECT_LT(vehicle.distance(), 1e-9);
    EXPECT_FALSE(vehicle.inContact());
    EXPECT_EQ(vehicle.contactCount(), 0u);
}

TEST(VehicleSimulator, DragDecaysVelocityAsTheModelSays)
{
    // Hover thrust, level attitude, initial v_x = 1: v_x(t) = e^(-A_x t), x(t) = x0 + (1 - e^(-A_x t)) / A_x.
    const errt::World world = openWorld(Eigen::Vector3i(20, 10, 6));
    auto m = model();
    Eigen::VectorXd x0 = rest(Eigen::Vector3d(2, 5, 3));
    x0[errt::UavModel::VX] = 1.0;
    errt::VehicleSimulator vehicle(m, world, errt::VehicleSimulator::Options(), x0);
    vehicle.step(m->hoverInput(), 3.005);  // the last sub-step is 0.005 s
    const double a = m->getParameters().drag.x(), t = 3.005;
    const double expected = (1.0 - std::exp(-a * t)) / a;
    EXPECT_NEAR(vehicle.time(), t, 1e-12);
    EXPECT_NEAR(vehicle.trueState()[errt::UavModel::PX], 2.0 + expected, 1e-9);
    EXPECT_NEAR(vehicle.trueState()[errt::UavModel::VX], std::exp(-a * t), 1e-9);
    EXPECT_NEAR(vehicle.distance(), expected, 1e-9);
}

TEST(VehicleSimulator, FlyingIntoAWallCountsAContact)
{
    // Rock slab at x in [8, 9): with body radius 0.3 contact begins when x > 7.7.
    const errt::World world = openWorld(Eigen::Vector3i(20, 10, 6), 8);
    auto m = model();
    Eigen::VectorXd x0 = rest(Eigen::Vector3d(5, 5, 3));
    x0[errt::UavModel::VX] = 1.0;
    errt::VehicleSimulator vehicle(m, world, errt::VehicleSimulator::Options(), x0);
    EXPECT_FALSE(vehicle.isContact(Eigen::Vector3d(7.69, 5, 3)));
    EXPECT_TRUE(vehicle.isContact(Eigen::Vector3d(7.71, 5, 3)));
    EXPECT_TRUE(vehicle.isContact(Eigen::Vector3d(5, 5, 6.5)));  // outside the world box
    vehicle.step(m->hoverInput(), 2.0);                          // reaches x = 5 + (1 - e^-0.2) / 0.1 = 6.81
    EXPECT_EQ(vehicle.contactCount(), 0u);
    vehicle.step(m->hoverInput(), 2.0);  // x = 5 + (1 - e^-0.4) / 0.1 = 8.30: inside the slab's margin
    EXPECT_TRUE(vehicle.inContact());
    EXPECT_EQ(vehicle.contactCount(), 1u);
    vehicle.step(m->hoverInput(), 1.0);  // still in the slab: the same contact
    EXPECT_EQ(vehicle.contactCount(), 1u);
}

TEST(VehicleSimulator, LeavingTheWorldBoxIsContactAndCountsOncePerEpisode)
{
    const errt::World world = openWorld(Eigen::Vector3i(10, 10, 6));
    auto m = model();
    Eigen::VectorXd x0 = rest(Eigen::Vector3d(5, 5, 5.5));
    x0[errt::UavModel::VZ] = 1.0;  // climbing through the ceiling of the box
    errt::VehicleSimulator::Options o;
    o.bodyRadius = 0.0;
    errt::VehicleSimulator vehicle(m, world, o, x0);
    EXPECT_FALSE(vehicle.inContact());
    vehicle.step(m->hoverInput(), 1.0);
    EXPECT_TRUE(vehicle.inContact());
    EXPECT_EQ(vehicle.contactCount(), 1u);
    // Descend back inside, then out again: a second contact.
    vehicle.step(Eigen::Vector3d(5.0, 0.0, 0.0), 1.0);
    EXPECT_FALSE(vehicle.inContact());
    vehicle.step(Eigen::Vector3d(13.5, 0.0, 0.0), 3.0);
    EXPECT_TRUE(vehicle.inContact());
    EXPECT_EQ(vehicle.contactCount(), 2u);
}

TEST(VehicleSimulator, NoiseIsSeededAndPerObject)
{
    const errt::World world = openWorld(Eigen::Vector3i(10, 10, 6));
    auto m = model();
    errt::VehicleSimulator::Options o;
    o.seed = 7;
    errt::VehicleSimulator a(m, world, o, rest(Eigen::Vector3d(5, 5, 3)));
    errt::VehicleSimulator b(m, world, o, rest(Eigen::Vector3d(5, 5, 3)));
    o.seed = 8;
    errt::VehicleSimulator c(m, world, o, rest(Eigen::Vector3d(5, 5, 3)));
    double sum = 0.0, sumSq = 0.0;
    bool differs = false;
    const int n = 2000;
    for (int i = 0; i < n; ++i)
    {
        const Eigen::VectorXd ma = a.measuredState(), mb = b.measuredState(), mc = c.measuredState();
        EXPECT_EQ(ma, mb);
        differs = differs || ma != mc;
        EXPECT_EQ(ma.tail<2>(), a.trueState().tail<2>());  // attitude is exact
        const double e = ma[0] - 5.0;
        sum += e;
        sumSq += e * e;
    }
    EXPECT_TRUE(differs);
    EXPECT_NEAR(sum / n, 0.0, 0.003);
    EXPECT_NEAR(std::sqrt(sumSq / n), 0.02, 0.003);
    o.positionNoise = o.velocityNoise = 0.0;
    errt::VehicleSimulator exact(m, world, o, rest(Eigen::Vector3d(5, 5, 3)));
    EXPECT_EQ(exact.measuredState(), exact.trueState());
}

TEST(VehicleSimulator, RejectsBadInputByName)
{
    const errt::World world = openWorld(Eigen::Vector3i(10, 10, 6));
    auto m = model();
    const Eigen::VectorXd x0 = rest(Eigen::Vector3d(5, 5, 3));
    errt::VehicleSimulator::Options o;
    o.integrationStep = 0.0;
    expectThrowMentioning([&] { errt::VehicleSimulator(m, world, o, x0); }, "integrationStep");
    o = {};
    o.positionNoise = -1.0;
    expectThrowMentioning([&] { errt::VehicleSimulator(m, world, o, x0); }, "positionNoise");
    o = {};
    o.bodyRadius = NAN;
    expectThrowMentioning([&] { errt::VehicleSimulator(m, world, o, x0); }, "bodyRadius");
    expectThrowMentioning([&] { errt::VehicleSimulator(nullptr, world, {}, x0); }, "model");
    expectThrowMentioning([&] { errt::VehicleSimulator(m, world, {}, Eigen::VectorXd::Zero(6)); }, "8");
    Eigen::VectorXd bad = x0;
    bad[3] = INFINITY;
    expectThrowMentioning([&] { errt::VehicleSimulator(m, world, {}, bad); }, "finite");
    errt::VehicleSimulator v(m, world, {}, x0);
    expectThrowMentioning([&] { v.step(Eigen::Vector3d(NAN, 0, 0), 0.1); }, "input");
    expectThrowMentioning([&] { v.step(m->hoverInput(), -0.1); }, "duration");
}

TEST(PathFollower, TracksAStraightPathAtCruiseSpeed)
{
    std::vector<Eigen::Vector3d> path;
    appendInterpolated(path, Eigen::Vector3d(2, 5, 3), Eigen::Vector3d(14, 5, 3), 0.75);
    ASSERT_EQ(path.size(), 17u);
    const Tracking t = fly(path);
    ASSERT_TRUE(t.finished);
    EXPECT_LT(t.maxPathError, 0.1);
    EXPECT_LT(t.maxReferenceError, 0.1);
    EXPECT_LT(t.finalError, 0.2);
    // 12 m at 1.2 m/s with 1 m/s^2 ramps: 10 s + 1.2 s of ramps, plus settling.
    EXPECT_GT(t.time, 11.0);
    EXPECT_LT(t.time, 14.0);
}

TEST(PathFollower, TurnsACornerWithoutOvershoot)
{
    std::vector<Eigen::Vector3d> path;
    appendInterpolated(path, Eigen::Vector3d(2, 2, 3), Eigen::Vector3d(10, 2, 3), 0.75);
    appendInterpolated(path, Eigen::Vector3d(10, 2, 3), Eigen::Vector3d(10, 10, 3), 0.75);
    for (std::uint64_t seed = 1; seed <= 3; ++seed)
    {
        const Tracking t = fly(path, seed);
        ASSERT_TRUE(t.finished);
        EXPECT_LT(t.maxPathError, 0.2) << "seed " << seed;
        EXPECT_LT(t.finalError, 0.2) << "seed " << seed;
    }
}

TEST(PathFollower, ClimbsAndTurnsInThreeDimensions)
{
    std::vector<Eigen::Vector3d> path;
    appendInterpolated(path, Eigen::Vector3d(3, 3, 1.5), Eigen::Vector3d(8, 6, 4.5), 0.75);
    appendInterpolated(path, Eigen::Vector3d(8, 6, 4.5), Eigen::Vector3d(4, 12, 2.0), 0.75);
    const Tracking t = fly(path);
    ASSERT_TRUE(t.finished);
    EXPECT_LT(t.maxPathError, 0.2);
}

TEST(PathFollower, HoversWithoutAPathAndStaysWithinBounds)
{
    const errt::World world = openWorld(Eigen::Vector3i(10, 10, 6));
    auto m = model();
    Eigen::VectorXd x0 = rest(Eigen::Vector3d(5, 5, 3));
    x0[errt::UavModel::VY] = 0.5;  // drifting at the start
    errt::VehicleSimulator vehicle(m, world, {}, x0);
    errt::PathFollower::Options o;
    errt::PathFollower follower(m, o);
    EXPECT_TRUE(follower.finished(x0));
    EXPECT_EQ(follower.remainingLength(), 0.0);
    for (int i = 0; i < 200; ++i)
    {
        const Eigen::Vector3d u = follower.control(vehicle.measuredState(), 0.05);
        EXPECT_TRUE((u.array() >= o.inputLower.array()).all() && (u.array() <= o.inputUpper.array()).all());
        vehicle.step(u, 0.05);
    }
    // Holds the first measured position (within noise) after stopping the drift.
    EXPECT_LT((vehicle.truePosition() - follower.reference()).norm(), 0.1);
    EXPECT_LT((follower.reference() - Eigen::Vector3d(5, 5, 3)).norm(), 0.1);
    EXPECT_LT(vehicle.trueState().segment<3>(3).norm(), 0.1);
}

TEST(PathFollower, InputsStayWithinBoundsForLargeErrors)
{
    errt::PathFollower::Options o;
    errt::PathFollower follower(model(), o);
    follower.setPath({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(100, -50, 30)});
    Eigen::VectorXd x = rest(Eigen::Vector3d(-20, 40, -10));
    x.segment<3>(3) = Eigen::Vector3d(5, -5, 5);
    const Eigen::Vector3d u = follower.control(x, 0.05);
    EXPECT_TRUE((u.array() >= o.inputLower.array()).all() && (u.array() <= o.inputUpper.array()).all()) << u;
}

TEST(PathFollower, ReferenceAndRemainingLength)
{
    errt::PathFollower follower(model(), errt::PathFollower::Options());
    follower.setPath({Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(4, 0, 1), Eigen::Vector3d(4, 3, 1)});
    EXPECT_DOUBLE_EQ(follower.remainingLength(), 7.0);
    EXPECT_EQ(follower.reference(), Eigen::Vector3d(0, 0, 1));
    EXPECT_FALSE(follower.finished(rest(Eigen::Vector3d(0, 0, 1))));
    // The reference (not the vehicle) is moved by control(); a vehicle kept on it lets it run to the end.
    for (int i = 0; i < 400; ++i)
    {
        Eigen::VectorXd x = rest(follower.reference());
        x.segment<3>(3) = follower.referenceVelocity();
        follower.control(x, 0.05);
    }
    EXPECT_NEAR(follower.remainingLength(), 0.0, 1e-12);
    EXPECT_EQ(follower.reference(), Eigen::Vector3d(4, 3, 1));
    EXPECT_TRUE(follower.finished(rest(Eigen::Vector3d(4, 3.1, 1))));
    EXPECT_FALSE(follower.finished(rest(Eigen::Vector3d(4, 3.3, 1))));  // outside goalTolerance
    Eigen::VectorXd moving = rest(Eigen::Vector3d(4, 3, 1));
    moving[errt::UavModel::VX] = 0.5;
    EXPECT_FALSE(follower.finished(moving));  // not slow
    // A single-point path is finished once the vehicle is there.
    follower.setPath({Eigen::Vector3d(1, 1, 1)});
    EXPECT_EQ(follower.remainingLength(), 0.0);
    EXPECT_TRUE(follower.finished(rest(Eigen::Vector3d(1, 1, 1))));
}

TEST(PathFollower, RejectsBadInputByName)
{
    auto m = model();
    errt::PathFollower::Options o;
    o.speed = 0.0;
    expectThrowMentioning([&] { errt::PathFollower(m, o); }, "speed");
    o = {};
    o.positionGain = -1.0;
    expectThrowMentioning([&] { errt::PathFollower(m, o); }, "positionGain");
    o = {};
    o.inputUpper[1] = -0.8;
    expectThrowMentioning([&] { errt::PathFollower(m, o); }, "phi_ref");
    expectThrowMentioning([&] { errt::PathFollower(nullptr, {}); }, "model");
    errt::PathFollower f(m, {});
    expectThrowMentioning([&] { f.setPath({}); }, "empty");
    expectThrowMentioning([&] { f.setPath({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(NAN, 0, 0)}); }, "point 1");
    expectThrowMentioning([&] { f.control(Eigen::VectorXd::Zero(3), 0.05); }, "8");
    expectThrowMentioning([&] { f.control(Eigen::VectorXd::Zero(8), -1.0); }, "dt");
}
