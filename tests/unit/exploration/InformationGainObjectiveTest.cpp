#include "TestMaps.h"
#include "sensor/ReferenceVisibility.h"

#include <errt/Exception.h>
#include <errt/exploration/InformationGain.h>
#include <errt/map/OctoMapValidityChecker.h>
#include <errt/objectives/InformationGainObjective.h>
#include <errt/sensor/LidarModel.h>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Eigen::Vector3d;
using errt::InformationGain;
using errt::InformationGainObjective;

namespace
{
    std::shared_ptr<errt::PlanningMap> windowWorld()
    {
        // Free at x < 5, a wall at x = 5 with a window at (5, 2, 1), a room of unknown voxels at x = 6.
        using namespace errt::test;
        auto tree = buildTree(1.0, {9, 5, 3}, [](int x, int y, int z) {
            if (x == 5)
                return y == 2 && z == 1 ? kFree : kOcc;
            return x == 6 ? kUnk : kFree;
        });
        errt::Bounds b;
        b.max = Vector3d(9, 5, 3);
        errt::PlanningMap::Options o;
        o.robotRadius = 0.2;
        return std::make_shared<errt::PlanningMap>(tree, b, o);
    }

    ob::SpaceInformationPtr realVectorSpace()
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(3);
        ob::RealVectorBounds bounds(3);
        bounds.setLow(0.0);
        bounds.setHigh(0, 9.0);
        bounds.setHigh(1, 5.0);
        bounds.setHigh(2, 3.0);
        space->setBounds(bounds);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        return si;
    }

    og::PathGeometric makePath(const ob::SpaceInformationPtr &si, const std::vector<Vector3d> &points)
    {
        og::PathGeometric path(si);
        ob::State *s = si->allocState();
        for (const auto &p : points)
        {
            auto *v = s->as<ob::RealVectorStateSpace::StateType>();
            v->values[0] = p.x();
            v->values[1] = p.y();
            v->values[2] = p.z();
            path.append(s);
        }
        si->freeState(s);
        return path;
    }
}  // namespace

TEST(InformationGainObjective, TreeCostsAreZeroAndPathGainIsExact)
{
    auto map = windowWorld();
    auto gain = std::make_shared<InformationGain>(map, std::make_shared<errt::LidarModel>());
    auto si = realVectorSpace();
    InformationGainObjective obj(si, gain, 0.75, 2.0);
    EXPECT_EQ(obj.getDescription(), "Information gain");
    const auto path = makePath(si, {{1.5, 0.5, 1.5}, {1.5, 2.5, 1.5}, {4.5, 2.5, 1.5}});
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    {
        EXPECT_EQ(obj.motionCost(path.getState(i), path.getState(i + 1)).value(), 0.0);
        EXPECT_EQ(obj.stateCost(path.getState(i)).value(), 0.0);
    }
    EXPECT_EQ(path.cost(std::make_shared<InformationGainObjective>(si, gain)).value(), 0.0);
    // Segments of 2 m and 3 m at 0.75 m: 3 and 4 pieces.
    const auto points = obj.pathPoints(path);
    ASSERT_EQ(points.size(), 3u + 4u + 1u);
    EXPECT_TRUE(points[0].isApprox(Vector3d(1.5, 0.5, 1.5)));
    EXPECT_TRUE(points[1].isApprox(Vector3d(1.5, 0.5 + 2.0 / 3, 1.5)));
    EXPECT_EQ(points[3], Vector3d(1.5, 2.5, 1.5));  // vertices are exact
    EXPECT_EQ(points.back(), Vector3d(4.5, 2.5, 1.5));
    for (std::size_t i = 0; i + 1 < points.size(); ++i)
        EXPECT_LE((points[i + 1] - points[i]).norm(), 0.75 + 1e-12);
    const std::size_t nu = obj.pathGain(path);
    EXPECT_EQ(nu, gain->gain(points));
    EXPECT_EQ(nu, 1u);  // the room voxel behind the window
    EXPECT_EQ(obj.evaluatePath(path).gain, nu);
    EXPECT_EQ(obj.explorationCost(path).value(), -2.0 * nu);
    EXPECT_EQ(obj.pathGains({path, path}), (std::vector<std::size_t>{nu, nu}));
    // Spacing 0: the states as they are.
    InformationGainObjective raw(si, gain, 0.0);
    EXPECT_EQ(raw.pathPoints(path).size(), 3u);
    EXPECT_TRUE(obj.pathPoints(og::PathGeometric(si)).empty());
}

TEST(InformationGainObjective, Se3Paths)
{
    auto map = windowWorld();
    auto gain = std::make_shared<InformationGain>(map, std::make_shared<errt::LidarModel>());
    auto space = std::make_shared<ob::SE3StateSpace>();
    ob::RealVectorBounds bounds(3);
    bounds.setLow(0.0);
    bounds.setHigh(9.0);
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    InformationGainObjective obj(si, gain, 0.5);
    og::PathGeometric path(si);
    ob::State *s = si->allocState();
    auto *se3 = s->as<ob::SE3StateSpace::StateType>();
    se3->rotation().setIdentity();
    se3->setXYZ(2.5, 2.5, 1.5);
    path.append(s);
    se3->setXYZ(4.5, 2.5, 1.5);
    path.append(s);
    si->freeState(s);
    EXPECT_EQ(obj.pathPoints(path).size(), 5u);
    EXPECT_EQ(obj.pathGain(path), 1u);
}

TEST(InformationGainObjective, BadInput)
{
    auto map = windowWorld();
    auto gain = std::make_shared<InformationGain>(map, std::make_shared<errt::LidarModel>());
    auto si = realVectorSpace();
    EXPECT_THROW(InformationGainObjective(si, nullptr), errt::Exception);
    EXPECT_THROW(InformationGainObjective(si, gain, -0.1), errt::Exception);
    EXPECT_THROW(InformationGainObjective(si, gain, std::nan("")), errt::Exception);
    EXPECT_THROW(InformationGainObjective(si, gain, 0.75, -1.0), errt::Exception);
    EXPECT_THROW(InformationGainObjective(si, gain, 0.75, 2e6), errt::Exception);
    auto se2 = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::SE2StateSpace>());
    EXPECT_THROW(InformationGainObjective(se2, gain), errt::Exception);
}

TEST(InformationGainObjective, RrtStarWithLengthPlusGainTermTerminates)
{
    // With the zero per-motion term beside the path length, RRT* rewires normally (no negative costs).
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto map = windowWorld();
    auto gain = std::make_shared<InformationGain>(map, std::make_shared<errt::LidarModel>());
    auto si = realVectorSpace();
    si->setStateValidityChecker([&](const ob::State *s) {
        const auto *v = s->as<ob::RealVectorStateSpace::StateType>();
        return map->isSphereFree(Vector3d(v->values[0], v->values[1], v->values[2]));
    });
    si->setStateValidityCheckingResolution(0.01);
    si->setup();
    auto multi = std::make_shared<ob::MultiOptimizationObjective>(si);
    multi->addObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si), 1.0);
    auto infoObj = std::make_shared<InformationGainObjective>(si, gain);
    multi->addObjective(infoObj, 1.0);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
    start[0] = 1.5;
    start[1] = 0.5;
    start[2] = 1.5;
    goal[0] = 4.5;
    goal[1] = 4.5;
    goal[2] = 1.5;
    pdef->setStartAndGoalStates(start, goal, 0.1);
    pdef->setOptimizationObjective(multi);
    ompl::RNG::setSeed(5);  // before the planner and its sampler are made
    og::RRTstar planner(si);
    planner.setProblemDefinition(pdef);
    planner.setup();
    // 3000 iterations (the window is found in a few hundred), or 30 s if the iterations never end.
    const auto status = planner.solve(ob::plannerOrTerminationCondition(
        ob::PlannerTerminationCondition([&] { return planner.numIterations() >= 3000; }),
        ob::timedPlannerTerminationCondition(30.0)));
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(planner.numIterations(), 3000u);
    auto path = pdef->getSolutionPath()->as<og::PathGeometric>();
    EXPECT_NEAR(path->cost(multi).value(), path->length(), 1e-9);
}
