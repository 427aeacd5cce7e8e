#include <errt/Exception.h>
#include <errt/planners/TrajectoryImprover.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    /** 2D map [0,10]^2; free space is the union of axis-aligned boxes (x0, y0, x1, y1). */
    struct Corridors
    {
        ob::SpaceInformationPtr si;
        std::vector<std::array<double, 4>> boxes;
        std::vector<ob::State *> states;

        explicit Corridors(std::vector<std::array<double, 4>> freeBoxes) : boxes(std::move(freeBoxes))
        {
            auto space = std::make_shared<ob::RealVectorStateSpace>(2);
            space->setBounds(0.0, 10.0);
            si = std::make_shared<ob::SpaceInformation>(space);
            si->setStateValidityChecker([this](const ob::State *s) {
                const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
                for (const auto &b : boxes)
                    if (v[0] >= b[0] && v[0] <= b[2] && v[1] >= b[1] && v[1] <= b[3])
                        return true;
                return false;
            });
            si->setStateValidityCheckingResolution(0.001);
            si->setup();
        }
        ~Corridors()
        {
            for (ob::State *s : states)
                si->freeState(s);
        }
        const ob::State *pt(double x, double y)
        {
            ob::State *s = si->allocState();
            s->as<ob::RealVectorStateSpace::StateType>()->values[0] = x;
            s->as<ob::RealVectorStateSpace::StateType>()->values[1] = y;
            states.push_back(s);
            return s;
        }
    };

    double x(const ob::State *s)
    {
        return s->as<ob::RealVectorStateSpace::StateType>()->values[0];
    }
    double y(const ob::State *s)
    {
        return s->as<ob::RealVectorStateSpace::StateType>()->values[1];
    }
}  // namespace

TEST(TrajectoryImprover, StraightCorridorCollapsesToTwoVertices)
{
    Corridors map({{0, 4, 10, 6}});
    errt::TrajectoryImprover imp(map.si, 0.75);
    // A zig-zag tree chain along the corridor; its goal is at the far end.
    std::vector<const ob::State *> chain{map.pt(0.5, 5), map.pt(2, 4.5), map.pt(4, 5.5),
                                         map.pt(6, 4.2), map.pt(8, 5.8), map.pt(9.1, 5.1)};
    const ob::State *goal = map.pt(9.5, 5);
    bool connected = false;
    const auto joined = imp.connectGoal(chain, goal, &connected);
    EXPECT_TRUE(connected);
    // The root itself sees the goal: everything after it is discarded.
    ASSERT_EQ(joined.size(), 2u);
    EXPECT_EQ(joined[0], chain[0]);
    EXPECT_EQ(joined[1], goal);
    // Redundancy removal alone on the raw chain also collapses it.
    const auto reduced = imp.removeRedundant(chain);
    ASSERT_EQ(reduced.size(), 2u);
    EXPECT_EQ(reduced.front(), chain.front());
    EXPECT_EQ(reduced.back(), chain.back());
}

TEST(TrajectoryImprover, LShapedCorridorKeepsTheCorner)
{
    // Horizontal corridor y in [0, 2], x in [0, 10]; vertical corridor x in [8, 10], y in [0, 10].
    Corridors map({{0, 0, 10, 2}, {8, 0, 10, 10}});
    errt::TrajectoryImprover imp(map.si, 0.75);
    std::vector<const ob::State *> chain{map.pt(1, 1),   map.pt(3, 1.5), map.pt(5, 0.5), map.pt(7, 1.2), map.pt(9, 1),
                                         map.pt(9.2, 3), map.pt(8.8, 5), map.pt(9.1, 7), map.pt(9, 8.5)};
    const ob::State *goal = map.pt(9, 9.5);
    bool connected = false;
    const auto joined = imp.connectGoal(chain, goal, &connected);
    EXPECT_TRUE(connected);
    // The first vertex from the root that sees (9, 9.5) is (9, 1) (index 4).
    ASSERT_EQ(joined.size(), 6u);
    EXPECT_EQ(joined[4], chain[4]);
    EXPECT_EQ(joined[5], goal);
    const auto reduced = imp.removeRedundant(joined);
    ASSERT_EQ(reduced.size(), 3u);
    EXPECT_EQ(reduced[0], chain[0]);
    EXPECT_EQ(reduced[1], chain[4]);  // the corner
    EXPECT_EQ(reduced[2], goal);
    for (std::size_t k = 0; k + 1 < reduced.size(); ++k)
        EXPECT_TRUE(map.si->checkMotion(reduced[k], reduced[k + 1]));
}

TEST(TrajectoryImprover, InterpolationSpacingAndExactEndpoints)
{
    Corridors map({{0, 0, 10, 10}});
    errt::TrajectoryImprover imp(map.si, 0.75);
    std::vector<const ob::State *> path{map.pt(0.3, 0.7), map.pt(5.3, 0.7), map.pt(5.3, 2.0)};
    const og::PathGeometric out = imp.interpolate(path);
    // 5 m -> 0.75 * 1..6 then the corner (7 points incl. start), 1.3 m -> 0.75 then the end.
    ASSERT_EQ(out.getStateCount(), 1u + 7u + 2u);
    EXPECT_EQ(x(out.getState(0)), 0.3);
    EXPECT_EQ(y(out.getState(0)), 0.7);
    EXPECT_EQ(x(out.getState(7)), 5.3);  // the corner, exact
    EXPECT_EQ(y(out.getState(7)), 0.7);
    EXPECT_EQ(x(out.getState(out.getStateCount() - 1)), 5.3);
    EXPECT_EQ(y(out.getState(out.getStateCount() - 1)), 2.0);
    for (std::size_t k = 0; k + 1 < out.getStateCount(); ++k)
    {
        const double d = map.si->distance(out.getState(k), out.getState(k + 1));
        EXPECT_LE(d, 0.75 + 1e-12);
        EXPECT_GT(d, 0.0);
        if (k < 6 || k == 7)
        {
            EXPECT_NEAR(d, 0.75, 1e-12) << k;
        }
    }
    EXPECT_NEAR(out.length(), 6.3, 1e-12);

    // A segment that is an exact multiple of the spacing gives no near-duplicate point at its end.
    std::vector<const ob::State *> exact{map.pt(1, 1), map.pt(2.5, 1)};
    EXPECT_EQ(imp.interpolate(exact).getStateCount(), 3u);
}

TEST(TrajectoryImprover, UnreachableGoalKeepsTheChain)
{
    Corridors map({{0, 0, 4, 10}, {6, 0, 10, 10}});  // a wall x in (4, 6)
    errt::TrajectoryImprover imp(map.si, 0.5);
    std::vector<const ob::State *> chain{map.pt(1, 1), map.pt(3, 3)};
    bool connected = true;
    const auto out = imp.connectGoal(chain, map.pt(8, 8), &connected);
    EXPECT_FALSE(connected);
    EXPECT_EQ(out, chain);
    // An invalid goal state is not joined either.
    EXPECT_EQ(imp.connectGoal(chain, map.pt(5, 5), &connected), chain);
    EXPECT_FALSE(connected);
}

TEST(TrajectoryImprover, EdgeCasesOfTheChainAndTheGoal)
{
    Corridors map({{0, 0, 10, 10}});
    errt::TrajectoryImprover imp(map.si, 0.5);
    bool connected = true;
    // An empty chain or a null goal: nothing to join, the chain is returned as it is.
    EXPECT_TRUE(imp.connectGoal({}, map.pt(5, 5), &connected).empty());
    EXPECT_FALSE(connected);
    const std::vector<const ob::State *> chain{map.pt(1, 1), map.pt(3, 1), map.pt(3, 3)};
    connected = true;
    EXPECT_EQ(imp.connectGoal(chain, nullptr, &connected), chain);
    EXPECT_FALSE(connected);
    EXPECT_EQ(imp.improve({}, map.pt(5, 5)).getStateCount(), 0u);
    // A vertex on the goal: the goal replaces it, no zero-length segment.
    const ob::State *goal = map.pt(1, 1);
    const auto joined = imp.connectGoal(chain, goal, &connected);
    EXPECT_TRUE(connected);
    ASSERT_EQ(joined.size(), 1u);
    EXPECT_EQ(joined.back(), goal);
    // A repeated state in the path adds no point, so no zero-length segment.
    const auto path = imp.interpolate({map.pt(1, 1), map.pt(2, 1), map.pt(2, 1), map.pt(3, 1)});
    ASSERT_EQ(path.getStateCount(), 5u);  // 1, 1.5, 2, 2.5, 3
    for (std::size_t k = 1; k < path.getStateCount(); ++k)
        EXPECT_NEAR(map.si->distance(path.getState(k - 1), path.getState(k)), 0.5, 1e-12) << k;
}

TEST(TrajectoryImprover, RejectsBadSpacing)
{
    Corridors map({{0, 0, 10, 10}});
    EXPECT_THROW(errt::TrajectoryImprover(map.si, 0.0), errt::Exception);
    EXPECT_THROW(errt::TrajectoryImprover(map.si, std::nan("")), errt::Exception);
    errt::TrajectoryImprover imp(map.si, 1.0);
    EXPECT_THROW(imp.setSpacing(-1.0), errt::Exception);
    EXPECT_DOUBLE_EQ(imp.getSpacing(), 1.0);
}
