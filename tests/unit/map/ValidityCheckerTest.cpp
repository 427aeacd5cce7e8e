#include "TestMaps.h"

#include <errt/Exception.h>
#include <errt/map/OctoMapValidityChecker.h>
#include <errt/map/PlanningMap.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ob = ompl::base;

namespace
{
    std::shared_ptr<octomap::OcTree> wallWorld()
    {
        auto tree = errt::test::makeTree(1.0);
        errt::test::fillBox(*tree, {0, 0, 0}, {10, 6, 6}, false);
        errt::test::fillBox(*tree, {5, 0, 0}, {6, 6, 6}, true);
        return tree;
    }

    ob::SpaceInformationPtr rv3(double lo, double hi)
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(3);
        space->setBounds(lo, hi);
        return std::make_shared<ob::SpaceInformation>(space);
    }
}  // namespace

TEST(OctoMapValidityChecker, RealVectorStates)
{
    auto si = rv3(0.0, 6.0);
    auto checker = std::make_shared<errt::OctoMapValidityChecker>(si, wallWorld(), 0.4);
    ob::ScopedState<ob::RealVectorStateSpace> s(si);
    s[0] = 5.0 - 0.4 + 0.01;
    s[1] = 3.0;
    s[2] = 3.0;
    EXPECT_FALSE(checker->isValid(s.get()));
    EXPECT_NEAR(checker->clearance(s.get()), -0.01, 1e-12);
    s[0] = 5.0 - 0.4 - 0.01;
    EXPECT_TRUE(checker->isValid(s.get()));
    EXPECT_NEAR(checker->clearance(s.get()), 0.01, 1e-12);
    s[0] = std::nan("");
    EXPECT_FALSE(checker->isValid(s.get()));
    EXPECT_EQ(checker->clearance(s.get()), -std::numeric_limits<double>::infinity());
    s[0] = -1.0;  // outside the state space bounds
    EXPECT_FALSE(checker->isValid(s.get()));
    // Minus the distance to the bounds (it was the distance to the wall, 5.6 m, as if the state were valid).
    EXPECT_NEAR(checker->clearance(s.get()), -1.0, 1e-12);
    s[0] = -3.0;
    s[2] = 8.0;
    EXPECT_NEAR(checker->clearance(s.get()), -std::hypot(3.0, 2.0), 1e-12);
}

TEST(OctoMapValidityChecker, AGivenMapOverLargerBoundsStillKeepsTheSpaceBounds)
{
    // The map covers [0, 10] x [0, 6] x [0, 6], the space only [0, 4]^3: (4.5, 3, 3) is free in the map but outside
    // the space (it was reported valid).
    errt::Bounds mapBounds;
    mapBounds.min = Eigen::Vector3d(0, 0, 0);
    mapBounds.max = Eigen::Vector3d(10, 6, 6);
    errt::PlanningMap::Options options;
    options.robotRadius = 0.4;
    const auto map = std::make_shared<const errt::PlanningMap>(wallWorld(), mapBounds, options);
    const auto si = rv3(0.0, 4.0);
    const errt::OctoMapValidityChecker checker(si, map);
    ob::ScopedState<ob::RealVectorStateSpace> s(si);
    s[0] = 4.5;
    s[1] = 3.0;
    s[2] = 3.0;
    EXPECT_TRUE(map->isSphereFree(Eigen::Vector3d(4.5, 3.0, 3.0)));
    EXPECT_FALSE(si->satisfiesBounds(s.get()));
    EXPECT_FALSE(checker.isValid(s.get()));
    EXPECT_NEAR(checker.clearance(s.get()), -0.5, 1e-12);  // outside the space, inside the map
    s[0] = 3.0;
    EXPECT_TRUE(checker.isValid(s.get()));
    EXPECT_GT(checker.clearance(s.get()), 0.0);
    // A map over exactly the space's bounds: the same answers.
    errt::Bounds spaceBounds;
    spaceBounds.min = Eigen::Vector3d::Zero();
    spaceBounds.max = Eigen::Vector3d::Constant(4.0);
    const errt::OctoMapValidityChecker same(
        si, std::make_shared<const errt::PlanningMap>(wallWorld(), spaceBounds, options));
    EXPECT_TRUE(same.isValid(s.get()));
    s[0] = 4.5;
    EXPECT_FALSE(same.isValid(s.get()));
}

TEST(OctoMapValidityChecker, SE3UsesThePosition)
{
    auto space = std::make_shared<ob::SE3StateSpace>();
    ob::RealVectorBounds b(3);
    b.setLow(0.0);
    b.setHigh(6.0);
    space->setBounds(b);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    errt::OctoMapValidityChecker checker(si, wallWorld(), 0.4);
    ob::ScopedState<ob::SE3StateSpace> s(si);
    s->setXYZ(4.7, 3.0, 3.0);
    s->rotation().setAxisAngle(0, 0, 1, 1.0);
    EXPECT_FALSE(checker.isValid(s.get()));
    s->setXYZ(2.0, 3.0, 3.0);
    EXPECT_TRUE(checker.isValid(s.get()));
}

TEST(OctoMapValidityChecker, SettersRebuildTheSnapshot)
{
    auto si = rv3(0.0, 6.0);
    errt::OctoMapValidityChecker checker(si, wallWorld(), 0.4);
    ob::ScopedState<ob::RealVectorStateSpace> s(si);
    s[0] = 4.3;
    s[1] = 3.0;
    s[2] = 3.0;
    EXPECT_TRUE(checker.isValid(s.get()));
    checker.setRobotRadius(0.8);
    EXPECT_FALSE(checker.isValid(s.get()));
    EXPECT_DOUBLE_EQ(checker.getMap()->robotRadius(), 0.8);
    checker.setResolution(2.0);
    EXPECT_DOUBLE_EQ(checker.getMap()->resolution(), 2.0);
    EXPECT_THROW(checker.setRobotRadius(0.0), errt::Exception);
}

TEST(OctoMapValidityChecker, BadInput)
{
    auto si = rv3(0.0, 6.0);
    EXPECT_THROW(errt::OctoMapValidityChecker(si, nullptr, 0.4), errt::Exception);
    EXPECT_THROW(errt::OctoMapValidityChecker(si, wallWorld(), 0.0), errt::Exception);
    EXPECT_THROW(errt::OctoMapValidityChecker(si, wallWorld(), -0.4), errt::Exception);
    EXPECT_THROW(errt::OctoMapValidityChecker(si, errt::test::makeTree(1.0), 0.4), errt::Exception);
    EXPECT_THROW(errt::OctoMapValidityChecker(rv3(20.0, 30.0), wallWorld(), 0.4), errt::Exception);
    auto se2 = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::SE2StateSpace>());
    EXPECT_THROW(errt::OctoMapValidityChecker(se2, wallWorld(), 0.4), errt::Exception);
}
