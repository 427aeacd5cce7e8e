#include "TestMaps.h"

#include <errt/Exception.h>
#include <errt/map/OctoMapValidityChecker.h>
#include <errt/map/PlanningMap.h>
#include <errt/map/VoxelMotionValidator.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace ob = ompl::base;

namespace
{
    struct Fixture
    {
        ob::SpaceInformationPtr si;
        std::shared_ptr<errt::VoxelMotionValidator> mv;

        explicit Fixture(double radius)
        {
            auto tree = errt::test::makeTree(1.0);
            errt::test::fillBox(*tree, {0, 0, 0}, {8, 8, 3}, false);
            errt::test::setVoxel(*tree, 4, 4, 1, true);  // a pillar voxel [4,5] x [4,5] x [1,2]
            auto space = std::make_shared<ob::RealVectorStateSpace>(3);
            space->setBounds(0.0, 8.0);
            space->setBounds(0.0, 8.0);
            ob::RealVectorBounds b(3);
            b.setLow(0.0);
            b.setHigh(8.0);
            b.setHigh(2, 3.0);
            space->setBounds(b);
            si = std::make_shared<ob::SpaceInformation>(space);
            si->setStateValidityChecker(std::make_shared<errt::OctoMapValidityChecker>(si, tree, radius));
            mv = std::make_shared<errt::VoxelMotionValidator>(si);
            si->setMotionValidator(mv);
            si->setup();
        }

        bool check(const Eigen::Vector3d &a, const Eigen::Vector3d &b) const
        {
            ob::ScopedState<ob::RealVectorStateSpace> s1(si), s2(si);
            for (int i = 0; i < 3; ++i)
            {
                s1[i] = a[i];
                s2[i] = b[i];
            }
            return mv->checkMotion(s1.get(), s2.get());
        }
    };
}  // namespace

TEST(VoxelMotionValidator, MotionGrazingACorner)
{
    Fixture f(0.4);
    // A horizontal diagonal motion in the plane z = 1.5 that passes the vertical edge (x=4, y=4) of the
    // pillar voxel. The line x + y = 8 - c passes the edge at distance c / sqrt(2).
    const double hit = 0.39 * std::sqrt(2.0), miss = 0.41 * std::sqrt(2.0);
    EXPECT_FALSE(f.check({1.0, 7.0 - hit, 1.5}, {7.0 - hit, 1.0, 1.5}));
    EXPECT_TRUE(f.check({1.0, 7.0 - miss, 1.5}, {7.0 - miss, 1.0, 1.5}));
    // Past the top corner (4, 4, 2): the line x + y = 8 - c in the plane z = 2 + c / sqrt(2) is nearest to the
    // voxel at that corner, at distance c (c / sqrt(2) across and as much above).
    const auto pastTheCorner = [&](double c) {
        const double z = 2.0 + c / std::sqrt(2.0);
        return f.check({1.0, 7.0 - c, z}, {7.0 - c, 1.0, z});
    };
    EXPECT_FALSE(pastTheCorner(0.39));
    EXPECT_TRUE(pastTheCorner(0.41));
    EXPECT_EQ(f.mv->getValidMotionCount(), 2u);
    EXPECT_EQ(f.mv->getInvalidMotionCount(), 2u);
}

TEST(VoxelMotionValidator, LastValidState)
{
    Fixture f(0.4);
    ob::ScopedState<ob::RealVectorStateSpace> s1(f.si), s2(f.si), last(f.si);
    s1[0] = 1.0;
    s1[1] = 4.5;
    s1[2] = 1.5;
    s2[0] = 7.0;
    s2[1] = 4.5;
    s2[2] = 1.5;
    std::pair<ob::State *, double> lastValid{last.get(), -1.0};
    EXPECT_FALSE(f.mv->checkMotion(s1.get(), s2.get(), lastValid));
    // The sphere touches the pillar face x = 4 when its centre reaches x = 3.6: fraction 2.6 / 6.
    EXPECT_NEAR(lastValid.second, 2.6 / 6.0, 1e-5);
    EXPECT_NEAR(last[0], 3.6, 1e-5);
    EXPECT_LE(lastValid.second, 2.6 / 6.0);
}

TEST(VoxelMotionValidator, EndOutsideBoundsOrNaN)
{
    Fixture f(0.4);
    EXPECT_FALSE(f.check({1.0, 1.0, 1.5}, {1.0, 1.0, 3.5}));
    EXPECT_FALSE(f.check({1.0, 1.0, 1.5}, {1.0, std::nan(""), 1.5}));
    EXPECT_TRUE(f.check({1.0, 1.0, 1.5}, {2.0, 2.0, 1.5}));
}

TEST(VoxelMotionValidator, AMapOverLargerBoundsStillKeepsTheSpaceBounds)
{
    // The map covers [0, 8]^2 x [0, 3], the space only [0, 4]^3: a motion ending at x = 6 is refused, as the checker
    // refuses its end state (it was valid with a map given explicitly, or a checker given one).
    auto tree = errt::test::makeTree(1.0);
    errt::test::fillBox(*tree, {0, 0, 0}, {8, 8, 3}, false);
    errt::Bounds mapBounds;
    mapBounds.max = Eigen::Vector3d(8, 8, 3);
    errt::PlanningMap::Options options;
    options.robotRadius = 0.4;
    const auto map = std::make_shared<const errt::PlanningMap>(tree, mapBounds, options);
    auto space = std::make_shared<ob::RealVectorStateSpace>(3);
    space->setBounds(0.0, 4.0);
    const auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<errt::OctoMapValidityChecker>(si, map));
    const errt::VoxelMotionValidator explicitMap(si, map), followed(si);
    ob::ScopedState<ob::RealVectorStateSpace> a(si), b(si), c(si);
    a = std::vector<double>{1.0, 1.0, 1.5};
    b = std::vector<double>{6.0, 1.0, 1.5};
    c = std::vector<double>{3.5, 1.0, 1.5};
    EXPECT_FALSE(si->isValid(b.get()));
    for (const errt::VoxelMotionValidator *mv : {&explicitMap, &followed})
    {
        EXPECT_FALSE(mv->checkMotion(a.get(), b.get()));
        EXPECT_TRUE(mv->checkMotion(a.get(), c.get()));
        std::pair<ob::State *, double> last{c.get(), -1.0};
        EXPECT_FALSE(mv->checkMotion(a.get(), b.get(), last));
        EXPECT_NEAR(last.second, 3.0 / 5.0, 1e-5);  // x = 4, the space's face
    }
}

TEST(VoxelMotionValidator, NeedsAnOctoMapChecker)
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(3);
    space->setBounds(0.0, 1.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    EXPECT_THROW(errt::VoxelMotionValidator mv(si), errt::Exception);
}

TEST(VoxelMotionValidator, FollowsTheCheckersSetters)
{
    // A motion passing the pillar's edge at 0.35 m: clear for a 0.3 m robot, blocked for a 0.4 m one. The validator
    // built from the checker used the map it had at construction, so after setRobotRadius(0.4) the fatter robot
    // still squeezed past.
    Fixture f(0.3);
    const double c = 0.35 * std::sqrt(2.0);
    const Eigen::Vector3d a(1.0, 7.0 - c, 1.5), b(7.0 - c, 1.0, 1.5);
    EXPECT_TRUE(f.check(a, b));
    auto checker = std::dynamic_pointer_cast<errt::OctoMapValidityChecker>(f.si->getStateValidityChecker());
    ASSERT_TRUE(checker);
    checker->setRobotRadius(0.4);
    EXPECT_EQ(f.mv->getMap(), checker->getMap());
    EXPECT_FALSE(f.check(a, b));
    checker->setRobotRadius(0.3);
    EXPECT_TRUE(f.check(a, b));

    // A validator given its map keeps it.
    auto fixed = std::make_shared<errt::VoxelMotionValidator>(f.si, checker->getMap());
    const auto before = fixed->getMap();
    checker->setRobotRadius(0.4);
    EXPECT_EQ(fixed->getMap(), before);
}
