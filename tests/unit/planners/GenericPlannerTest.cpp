// Generic planner tests in the manner of OMPL's own: ERRT and OMPL's RRTstar run through the same fixture on a
// 2D problem with circular obstacles and on SE3 with a box obstacle, with plain GoalState goals.

#include <errt/Exception.h>
#include <errt/planners/ERRT.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Time.h>

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <limits>
#include <string>
#include <tuple>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    struct Problem
    {
        ob::SpaceInformationPtr si;
        ob::ProblemDefinitionPtr pdef;
        std::shared_ptr<ob::GoalState> goal;
    };

    /** [0, 10]^2 with three discs; start (1, 1), goal (9, 9). */
    Problem circles2d()
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(0.0, 10.0);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([](const ob::State *s) {
            const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
            const double discs[3][3] = {{5, 5, 2}, {2, 7, 1}, {7, 2, 1}};
            for (const auto &c : discs)
                if (std::hypot(v[0] - c[0], v[1] - c[1]) < c[2])
                    return false;
            return true;
        });
        si->setup();
        Problem p{si, std::make_shared<ob::ProblemDefinition>(si), nullptr};
        ob::ScopedState<ob::RealVectorStateSpace> start(si), goal(si);
        start[0] = start[1] = 1.0;
        goal[0] = goal[1] = 9.0;
        p.pdef->addStartState(start);
        p.goal = std::make_shared<ob::GoalState>(si);
        p.goal->setState(goal);
        return p;
    }

    /** SE3 over [-5, 5]^3 with the box [-1, 1] x [-3, 3] x [-3, 3] in the middle; start (-3,0,0), goal (3,0,0). */
    Problem se3Box()
    {
        auto space = std::make_shared<ob::SE3StateSpace>();
        ob::RealVectorBounds b(3);
        b.setLow(-5.0);
        b.setHigh(5.0);
        space->setBounds(b);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([](const ob::State *s) {
            const auto *se3 = s->as<ob::SE3StateSpace::StateType>();
            return !(std::abs(se3->getX()) <= 1.0 && std::abs(se3->getY()) <= 3.0 && std::abs(se3->getZ()) <= 3.0);
        });
        si->setup();
        Problem p{si, std::make_shared<ob::ProblemDefinition>(si), nullptr};
        ob::ScopedState<ob::SE3StateSpace> start(si), goal(si);
        start->setXYZ(-3, 0, 0);
        start->rotation().setIdentity();
        goal->setXYZ(3, 0, 0);
        goal->rotation().setIdentity();
        p.pdef->addStartState(start);
        p.goal = std::make_shared<ob::GoalState>(si);
        p.goal->setState(goal);
        return p;
    }

    class GenericPlanner : public ::testing::TestWithParam<std::tuple<std::string, std::string>>
    {
    protected:
        void SetUp() override { problem_ = std::get<1>(GetParam()) == "circles2d" ? circles2d() : se3Box(); }

        /** A planner of the parametrised kind on the fixture's problem (goal threshold @p threshold). */
        std::shared_ptr<og::RRTstar> makePlanner(double threshold, double costThreshold)
        {
            problem_.goal->setThreshold(threshold);
            problem_.pdef->setGoal(problem_.goal);
            auto obj = std::make_shared<ob::PathLengthOptimizationObjective>(problem_.si);
            obj->setCostThreshold(ob::Cost(costThreshold));
            problem_.pdef->setOptimizationObjective(obj);
            std::shared_ptr<og::RRTstar> planner;
            if (std::get<0>(GetParam()) == "ERRT")
            {
                auto errt = std::make_shared<errt::ERRT>(problem_.si);
                errt->setIterations(100000000);  // time-bounded, as RRT*
                planner = errt;
            }
            else
                planner = std::make_shared<og::RRTstar>(problem_.si);
            planner->setProblemDefinition(problem_.pdef);
            planner->setup();
            return planner;
        }

        Problem problem_;
    };

    constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

TEST_P(GenericPlanner, GoalBiasReachesATinyGoal)
{
    auto planner = makePlanner(1e-3, kInf);
    ASSERT_EQ(planner->ob::Planner::solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    auto path = problem_.pdef->getSolutionPath()->as<og::PathGeometric>();
    EXPECT_LE(problem_.si->distance(path->getStates().back(), problem_.goal->getState()), 1e-3);
    EXPECT_TRUE(path->check());
}

TEST_P(GenericPlanner, StopsAtTheFirstSolutionWithAnInfiniteCostThreshold)
{
    auto planner = makePlanner(0.2, kInf);
    ASSERT_EQ(planner->ob::Planner::solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
    // Running on would have taken the whole 30 s, millions of iterations.
    EXPECT_LT(planner->numIterations(), 100000u);
    EXPECT_TRUE(problem_.pdef->hasExactSolution());
}

TEST_P(GenericPlanner, HonoursTheTerminationCondition)
{
    auto planner = makePlanner(0.2, 0.0);  // a zero cost threshold is never met: runs until terminated
    // Within 0.1 s of the 0.1 s budget (the bound); measured: 0.10-0.14 s in Release. A wall-clock bound on
    // a shared machine: the best of three calls must meet it (a planner that overruns fails all three).
    double best = std::numeric_limits<double>::infinity();
    for (int attempt = 0; attempt < 3 && best >= 0.2; ++attempt)
    {
        planner->clear();
        const ompl::time::point start = ompl::time::now();
        planner->ob::Planner::solve(0.1);
        best = std::min(best, ompl::time::seconds(ompl::time::now() - start));
    }
    EXPECT_LT(best, 0.2);
}

TEST_P(GenericPlanner, SurvivesRepeatedSolveAndClear)
{
    auto planner = makePlanner(0.2, kInf);
    for (int k = 0; k < 5; ++k)
    {
        problem_.pdef->clearSolutionPaths();
        EXPECT_EQ(planner->ob::Planner::solve(10.0), ob::PlannerStatus::EXACT_SOLUTION) << "round " << k;
        EXPECT_TRUE(problem_.pdef->getSolutionPath()->as<og::PathGeometric>()->check());
        ob::PlannerData data(problem_.si);
        planner->getPlannerData(data);
        EXPECT_GT(data.numVertices(), 1u);
        planner->clear();
    }
}

TEST_P(GenericPlanner, CostNeverRisesAcrossRepeatedSolves)
{
    auto planner = makePlanner(0.2, 0.0);
    double previous = kInf;
    int compared = 0;
    for (int k = 0; k < 5; ++k)
    {
        planner->ob::Planner::solve(0.05);
        const double cost = planner->bestCost().value();
        if (std::isfinite(previous))
        {
            EXPECT_LE(cost, previous) << "round " << k;
            ++compared;
        }
        previous = cost;
    }
    EXPECT_TRUE(std::isfinite(previous));
    // The first solution comes in the first rounds: at least two later rounds are compared with an earlier one.
    EXPECT_GE(compared, 2);
}

INSTANTIATE_TEST_SUITE_P(Planners, GenericPlanner,
                         ::testing::Combine(::testing::Values("RRTstar", "ERRT"),
                                            ::testing::Values("circles2d", "se3")),
                         [](const auto &info) { return std::get<0>(info.param) + "_" + std::get<1>(info.param); });

TEST(ERRTGeneric, IterationsParameterBoundsTheTree)
{
    Problem p = circles2d();
    p.goal->setThreshold(0.2);
    p.pdef->setGoal(p.goal);
    errt::ERRT planner(p.si);
    EXPECT_EQ(planner.getIterations(), 1500u);
    EXPECT_EQ(planner.params().getParam("iterations")->getValue(), "1500");
    EXPECT_EQ(planner.params().getParam("interpolation_spacing")->getRangeSuggestion(), "0.01:0.01:100.");
    planner.params().setParam("iterations", "300");
    EXPECT_EQ(planner.getIterations(), 300u);
    planner.setProblemDefinition(p.pdef);
    planner.ob::Planner::solve(30.0);
    EXPECT_EQ(planner.numIterations(), 300u);
    // The next solve continues the same tree for another 300.
    planner.ob::Planner::solve(30.0);
    EXPECT_EQ(planner.numIterations(), 600u);
    EXPECT_EQ(planner.getPlannerProgressProperties().at("iterations INTEGER")(), "600");
    EXPECT_EQ(planner.getOutcome(), errt::ERRT::Outcome::Selected);
    EXPECT_TRUE(planner.getCandidates().empty());
    EXPECT_THROW(planner.setIterations(0), errt::Exception);
    EXPECT_THROW(planner.setInterpolationSpacing(0.0), errt::Exception);
    EXPECT_THROW(planner.setInterpolationSpacing(std::nan("")), errt::Exception);
}

TEST(ERRTGeneric, InvalidStart)
{
    Problem p = circles2d();
    ob::ScopedState<ob::RealVectorStateSpace> bad(p.si);
    bad[0] = bad[1] = 5.0;  // in the central disc
    p.pdef->clearStartStates();
    p.pdef->addStartState(bad);
    p.pdef->setGoal(p.goal);
    errt::ERRT planner(p.si);
    planner.setProblemDefinition(p.pdef);
    EXPECT_EQ(planner.ob::Planner::solve(1.0), ob::PlannerStatus::INVALID_START);
    EXPECT_EQ(planner.getOutcome(), errt::ERRT::Outcome::InvalidStart);
}
