#include <errt/Exception.h>
#include <errt/planners/MultiGoalRegion.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ob = ompl::base;

namespace
{
    ob::SpaceInformationPtr makeSpace()
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(0.0, 10.0);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([](const ob::State *) { return true; });
        si->setup();
        return si;
    }

    ob::ScopedState<ob::RealVectorStateSpace> point(const ob::SpaceInformationPtr &si, double x, double y)
    {
        ob::ScopedState<ob::RealVectorStateSpace> s(si);
        s[0] = x;
        s[1] = y;
        return s;
    }
}  // namespace

TEST(MultiGoalRegion, MembershipAndDistance)
{
    auto si = makeSpace();
    errt::MultiGoalRegion region(si);
    EXPECT_EQ(region.getGoalCount(), 0u);
    EXPECT_FALSE(region.isSatisfied(point(si, 1, 1).get()));
    EXPECT_EQ(region.distanceGoal(point(si, 1, 1).get()), std::numeric_limits<double>::infinity());
    EXPECT_EQ(region.maxSampleCount(), 0u);
    EXPECT_FALSE(region.canSample());

    EXPECT_EQ(region.addGoal(point(si, 2, 2).get(), 1.0), 0u);
    EXPECT_EQ(region.addGoal(point(si, 3, 2).get(), 0.5), 1u);
    EXPECT_EQ(region.addGoal(point(si, 8, 8).get(), 0.5), 2u);
    EXPECT_EQ(region.getGoalCount(), 3u);
    EXPECT_EQ(region.maxSampleCount(), 3000u);
    EXPECT_DOUBLE_EQ(region.getGoalRadius(1), 0.5);

    // (2.8, 2) is in goals 0 and 1.
    EXPECT_EQ(region.satisfiedGoals(point(si, 2.8, 2).get()), (std::vector<std::size_t>{0, 1}));
    EXPECT_EQ(region.satisfiedGoals(point(si, 8, 8.4).get()), (std::vector<std::size_t>{2}));
    EXPECT_TRUE(region.satisfiedGoals(point(si, 5, 5).get()).empty());
    EXPECT_TRUE(region.isSatisfied(point(si, 2.8, 2).get()));
    EXPECT_FALSE(region.isSatisfied(point(si, 5, 5).get()));

    double d = -1.0;
    EXPECT_TRUE(region.isSatisfied(point(si, 2, 2.5).get(), &d));
    EXPECT_EQ(d, 0.0);
    // (6, 8): 2 from goal 2 centre -> 1.5 from its ball; farther from the others.
    EXPECT_FALSE(region.isSatisfied(point(si, 6, 8).get(), &d));
    EXPECT_NEAR(d, 1.5, 1e-12);
    EXPECT_NEAR(region.distanceGoal(point(si, 6, 8).get()), 1.5, 1e-12);
    EXPECT_TRUE(region.isInGoal(point(si, 2, 2.9).get(), 0));
    EXPECT_FALSE(region.isInGoal(point(si, 2, 2.9).get(), 1));
}

TEST(MultiGoalRegion, AddGoalCopiesTheState)
{
    auto si = makeSpace();
    errt::MultiGoalRegion region(si);
    auto s = point(si, 4, 4);
    region.addGoal(s.get(), 1.0);
    s[0] = 9.0;
    EXPECT_DOUBLE_EQ(region.getGoal(0)->as<ob::RealVectorStateSpace::StateType>()->values[0], 4.0);
}

TEST(MultiGoalRegion, SamplingCyclesDeterministically)
{
    auto si = makeSpace();
    errt::MultiGoalRegion region(si);
    for (int i = 0; i < 3; ++i)
        region.addGoal(point(si, 1 + i, 1).get(), 0.1);
    ob::ScopedState<ob::RealVectorStateSpace> s(si);
    for (int k = 0; k < 7; ++k)
    {
        region.sampleGoal(s.get());
        EXPECT_DOUBLE_EQ(s[0], 1 + k % 3) << "sample " << k;
    }
    region.resetSampling();
    region.sampleGoal(s.get());
    EXPECT_DOUBLE_EQ(s[0], 1.0);
    region.clearGoals();
    EXPECT_EQ(region.getGoalCount(), 0u);
    s[0] = 7.0;
    region.sampleGoal(s.get());  // no goal: state unchanged
    EXPECT_DOUBLE_EQ(s[0], 7.0);
}

TEST(MultiGoalRegion, RejectsBadInput)
{
    auto si = makeSpace();
    errt::MultiGoalRegion region(si);
    const auto ok = point(si, 5, 5);
    EXPECT_THROW(region.addGoal(ok.get(), 0.0), errt::Exception);
    EXPECT_THROW(region.addGoal(ok.get(), -1.0), errt::Exception);
    EXPECT_THROW(region.addGoal(ok.get(), std::nan("")), errt::Exception);
    EXPECT_THROW(region.addGoal(ok.get(), std::numeric_limits<double>::infinity()), errt::Exception);
    EXPECT_THROW(region.addGoal(nullptr, 1.0), errt::Exception);
    EXPECT_THROW(region.addGoal(point(si, std::nan(""), 5).get(), 1.0), errt::Exception);
    EXPECT_THROW(region.addGoal(point(si, 11, 5).get(), 1.0), errt::Exception);
    EXPECT_EQ(region.getGoalCount(), 0u);
    EXPECT_THROW(region.getGoal(0), errt::Exception);
    EXPECT_THROW(region.getGoalRadius(0), errt::Exception);
    EXPECT_THROW(region.isInGoal(ok.get(), 0), errt::Exception);  // it was false, unlike getGoal()
    try
    {
        region.addGoal(ok.get(), -2.0);
        FAIL();
    }
    catch (const errt::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("radius"), std::string::npos) << e.what();
    }
}
