// Bad input to the library's entry points that no area test covers (docs/robustness.md, "Inputs"): every case
// either throws errt::Exception naming the input or returns a status, and none crashes.

#include "OmplLogCapture.h"
#include "TestMaps.h"

#include <errt/Exception.h>
#include <errt/planners/ERRT.h>
#include <errt/planners/ExplorationProblem.h>

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace
{
    const double kNaN = std::numeric_limits<double>::quiet_NaN();
    const double kInf = std::numeric_limits<double>::infinity();

    /** A 10 x 10 x 4 m free room at 1 m with occupied floor and ceiling; everything around it is unknown. */
    std::shared_ptr<octomap::OcTree> room()
    {
        auto tree = errt::test::makeTree(1.0);
        errt::test::fillBox(*tree, Eigen::Vector3i(0, 0, 0), Eigen::Vector3i(10, 10, 1), true);
        errt::test::fillBox(*tree, Eigen::Vector3i(0, 0, 1), Eigen::Vector3i(10, 10, 3), false);
        errt::test::fillBox(*tree, Eigen::Vector3i(0, 0, 3), Eigen::Vector3i(10, 10, 4), true);
        return tree;
    }

    errt::Bounds roomBounds()
    {
        errt::Bounds b;
        b.min = Eigen::Vector3d(0, 0, 0);
        b.max = Eigen::Vector3d(12, 12, 4);
        return b;
    }

    errt::ExplorationProblem::Parameters small()
    {
        errt::ExplorationProblem::Parameters p;
        p.nGoal = 5;
        p.iter = 200;
        p.nP = 10;
        return p;
    }

    /** The message of the errt::Exception thrown by @p f, or "" (a failure) when none is thrown. */
    template <typename F>
    std::string thrown(F f)
    {
        try
        {
            f();
        }
        catch (const errt::Exception &e)
        {
            return e.what();
        }
        ADD_FAILURE() << "no errt::Exception";
        return "";
    }

    bool contains(const std::string &text, const std::string &part)
    {
        return text.find(part) != std::string::npos;
    }
}  // namespace

TEST(Robustness, NonFiniteOrMisshapenStateIsAnException)
{
    errt::ExplorationProblem problem;
    const auto tree = room();
    const Eigen::Vector3d p(5.5, 5.5, 1.5);
    for (const double bad : {kNaN, kInf, -kInf})
    {
        const std::string position = thrown([&] {
            problem.solve(tree, roomBounds(), errt::ExplorationProblem::uavState(Eigen::Vector3d(bad, 5.5, 1.5)),
                          small());
        });
        EXPECT_TRUE(contains(position, "measured state is not finite")) << position;
        const std::string velocity = thrown([&] {
            problem.solve(tree, roomBounds(), errt::ExplorationProblem::uavState(p, Eigen::Vector3d(0, bad, 0)),
                          small());
        });
        EXPECT_TRUE(contains(velocity, "measured state is not finite")) << velocity;
        const std::string pitch = thrown([&] {
            problem.solve(tree, roomBounds(), errt::ExplorationProblem::uavState(p, Eigen::Vector3d::Zero(), 0, bad),
                          small());
        });
        EXPECT_TRUE(contains(pitch, "measured state is not finite")) << pitch;
    }
    const std::string size = thrown([&] { problem.solve(tree, roomBounds(), Eigen::VectorXd::Zero(3), small()); });
    EXPECT_TRUE(contains(size, "has 3 entries")) << size;
    EXPECT_THROW(problem.buildSetup(tree, roomBounds(), Eigen::VectorXd::Constant(8, kNaN), small()), errt::Exception);
}

TEST(Robustness, NonFiniteOrEmptyBoundsAreAnException)
{
    errt::ExplorationProblem problem;
    const auto tree = room();
    const Eigen::VectorXd x0 = errt::ExplorationProblem::uavState(Eigen::Vector3d(5.5, 5.5, 1.5));
    for (const double bad : {kNaN, kInf, 0.0, -1.0})
    {
        errt::Bounds b = roomBounds();
        b.max.y() = bad;  // NaN, infinite, or max <= min
        const std::string m = thrown([&] { problem.solve(tree, b, x0, small()); });
        EXPECT_TRUE(contains(m, "bounds are not finite or empty")) << bad << ": " << m;
    }
}

TEST(Robustness, NonFiniteZeroAndNegativeParametersAreRejectedByName)
{
    errt::ExplorationProblem problem;
    const auto tree = room();
    const Eigen::VectorXd x0 = errt::ExplorationProblem::uavState(Eigen::Vector3d(5.5, 5.5, 1.5));
    auto expectNamed = [&](const errt::ExplorationProblem::Parameters &p, const std::string &name) {
        const std::string m = thrown([&] { problem.solve(tree, roomBounds(), x0, p); });
        EXPECT_TRUE(contains(m, "parameter '" + name + "'")) << name << ": " << m;
    };
    auto p = small();
    p.rS = kNaN;
    expectNamed(p, "r_s");
    p = small();
    p.rS = kInf;
    expectNamed(p, "r_s");
    p = small();
    p.range = -1.0;
    expectNamed(p, "range");
    p = small();
    p.range = 1e-12;  // 0 is RRT*'s automatic range; a positive range must be at least kMinRange
    expectNamed(p, "range");
    p = small();
    p.range = kNaN;
    expectNamed(p, "range");
    p = small();
    p.nP = 0;  // the NMPC horizon
    expectNamed(p, "n_p");
    p = small();
    p.goalRadius = kInf;
    expectNamed(p, "goal_radius");
    p = small();
    p.gRes = -0.5;
    expectNamed(p, "g_res");
    p = small();
    p.lS = kNaN;
    expectNamed(p, "l_s");
    p = small();
    p.kA = -kInf;
    expectNamed(p, "K_a");
    p = small();
    p.interpolationSpacing = 0.0;
    expectNamed(p, "interpolation_spacing");
    p = small();
    p.localBoxHalfExtent.z() = kNaN;
    expectNamed(p, "local_box_half_extent");
    p = small();
    p.seed = 0;
    expectNamed(p, "seed");
}

TEST(Robustness, EmptyMapIsAnException)
{
    errt::ExplorationProblem problem;
    const Eigen::VectorXd x0 = errt::ExplorationProblem::uavState(Eigen::Vector3d(5.5, 5.5, 1.5));
    const std::string m = thrown([&] { problem.solve(errt::test::makeTree(1.0), roomBounds(), x0, small()); });
    EXPECT_TRUE(contains(m, "octree is empty")) << m;
    EXPECT_THROW(problem.buildSetup(errt::test::makeTree(1.0), roomBounds(), x0, small()), errt::Exception);
}

TEST(Robustness, StartOutsideTheBoundsIsAnInvalidStart)
{
    errt::ExplorationProblem problem;
    const auto r = problem.solve(room(), roomBounds(),
                                 errt::ExplorationProblem::uavState(Eigen::Vector3d(50.5, 5.5, 1.5)), small());
    EXPECT_EQ(r.outcome, errt::ExplorationProblem::Outcome::InvalidStart) << r.message;
    EXPECT_TRUE(r.path.empty());
}

TEST(Robustness, SetParamOutOfRangeOrNotANumberIsFalseWithAWarning)
{
    auto space = std::make_shared<ompl::base::RealVectorStateSpace>(3);
    ompl::base::RealVectorBounds b(3);
    b.setLow(0.0);
    b.setHigh(10.0);
    space->setBounds(b);
    errt::ERRT planner(std::make_shared<ompl::base::SpaceInformation>(space));
    planner.setRange(1.5);  // a set range (a fresh planner's is automatic: 0), so that keeping it is checked below
    const errt::ExplorationParameters before = planner.getExplorationParameters();
    ASSERT_EQ(before.range, 1.5);
    const std::vector<std::pair<std::string, std::string>> outOfRange{
        {"r_s", "1e300"},  {"r_s", "-1"},          {"n_p", "0"},
        {"n_p", "5000"},   {"goal_radius", "1e9"}, {"g_res", "-0.5"},
        {"iter", "0"},     {"K_nu", "-1e-9"},      {"local_box_half_extent", "1 nan 1"},
        {"Q_du", "1 -1 1"}};
    for (const auto &[name, value] : outOfRange)
    {
        errt::test::OmplLogCapture capture;
        EXPECT_FALSE(planner.params().setParam(name, value)) << name << " = " << value;
        EXPECT_TRUE(contains(capture.text(), "'" + name + "'")) << name << " = " << value << ": " << capture.text();
    }
    // `range` is RRT*'s own parameter, read strictly: 0 is RRT*'s "automatic" (setup() picks a fraction of the
    // space's extent); a negative one is refused.
    EXPECT_FALSE(planner.params().setParam("range", "-1"));
    EXPECT_EQ(planner.getRange(), 1.5);
    EXPECT_TRUE(planner.params().setParam("range", "0"));
    EXPECT_EQ(planner.getRange(), 0.0);
    EXPECT_TRUE(planner.params().setParam("range", std::to_string(before.range)));
    // ERRT reads every value itself: text that is no number, and nan or inf, fail like an out-of-range value
    // (OMPL 1.5's own parser of double parameters threw on them).
    for (const std::string bad : {"nan", "inf", "-inf", "", "abc", "6 m", "0x6"})
    {
        errt::test::OmplLogCapture capture;
        EXPECT_FALSE(planner.params().setParam("r_s", bad)) << "'" << bad << "'";
        EXPECT_TRUE(contains(capture.text(), "'r_s'")) << "'" << bad << "': " << capture.text();
    }
    const errt::ExplorationParameters after = planner.getExplorationParameters();
    EXPECT_EQ(after.rS, before.rS);
    EXPECT_EQ(after.range, before.range);
    EXPECT_EQ(after.nP, before.nP);
    EXPECT_EQ(after.goalRadius, before.goalRadius);
    EXPECT_EQ(after.iter, before.iter);
    EXPECT_EQ(after.localBoxHalfExtent, before.localBoxHalfExtent);
    // An unknown name is OMPL's: false and a warning.
    errt::test::OmplLogCapture capture;
    EXPECT_FALSE(planner.params().setParam("K_dd", "1"));
    EXPECT_TRUE(contains(capture.text(), "K_dd")) << capture.text();
}

TEST(Robustness, UnreachableGoalsAreNoCandidate)
{
    // Room A (the robot's) is closed on every side; room B, with no way in from A, opens onto unknown space.
    auto tree = errt::test::makeTree(1.0);
    for (int x = 0; x < 12; ++x)
        for (int y = 0; y < 6; ++y)
            for (int z = 0; z < 4; ++z)
            {
                const bool inner = y >= 1 && y < 5 && z >= 1 && z < 3;
                const bool roomA = inner && x >= 1 && x < 4;
                const bool roomB = inner && x >= 6 && x < 9;
                const bool unknown = inner && x >= 9;
                if (!unknown)
                    errt::test::setVoxel(*tree, x, y, z, !(roomA || roomB));
            }
    errt::Bounds bounds;
    bounds.min = Eigen::Vector3d(0, 0, 0);
    bounds.max = Eigen::Vector3d(12, 6, 4);
    errt::ExplorationProblem problem;
    const auto r =
        problem.solve(tree, bounds, errt::ExplorationProblem::uavState(Eigen::Vector3d(2.5, 2.5, 1.5)), small());
    EXPECT_EQ(r.outcome, errt::ExplorationProblem::Outcome::NoCandidate) << r.message;
    EXPECT_FALSE(r.goals.empty());
    for (const Eigen::Vector3d &g : r.goals)
        EXPECT_GT(g.x(), 5.0) << "a goal in the robot's closed room";
    for (const auto &c : r.candidates)
        EXPECT_FALSE(c.reached);
    EXPECT_EQ(r.selected, -1);
    EXPECT_TRUE(r.path.empty());
}
