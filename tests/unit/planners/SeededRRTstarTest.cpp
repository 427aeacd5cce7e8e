#include <errt/Exception.h>
#include <errt/planners/SeededRRTstar.h>
#include <errt/planners/SeededRealVectorSampler.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace ob = ompl::base;

TEST(SeededRRTstar, ProgressPropertiesReportRRTstarsCountersAsItsOwnText)
{
    // ompl::tools::Benchmark reads the progress properties from another thread: they read copies that the planning
    // thread refreshes at every iteration, with RRTstar's text (std::to_string).
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(space), goal(space);
    start = std::vector<double>{0.1, 0.1};
    goal = std::vector<double>{0.9, 0.9};
    pdef->setStartAndGoalStates(start, goal, 0.05);
    errt::SeededRRTstar planner(si, 7);
    planner.setProblemDefinition(pdef);
    planner.setup();
    const auto properties = planner.getPlannerProgressProperties();
    const auto iterations = properties.at("iterations INTEGER");
    const auto bestCost = properties.at("best cost REAL");
    EXPECT_EQ(iterations(), "0");

    // During the solve, from the planning thread: the copy lags by at most the iteration under way.
    std::size_t checked = 0;
    const ob::PlannerTerminationCondition ptc([&] {
        const unsigned int n = planner.numIterations();
        const unsigned int reported = static_cast<unsigned int>(std::stoul(iterations()));
        EXPECT_TRUE(reported == n || reported + 1 == n) << reported << " vs " << n;
        ++checked;
        return n >= 500;
    });
    EXPECT_EQ(planner.solve(ptc), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GT(checked, 400u);
    EXPECT_EQ(iterations(), std::to_string(planner.numIterations()));
    EXPECT_EQ(bestCost(), std::to_string(planner.bestCost().value()));
    EXPECT_LT(planner.bestCost().value(), 1.2);  // about the 1.13 of the straight line

    planner.clear();
    EXPECT_EQ(iterations(), "0");
}

TEST(SeededRealVectorSampler, SeedsOnlyARealVectorSpace)
{
    // The sampler reads a RealVectorStateSpace: on SE3 it would read a compound state as a vector.
    EXPECT_THROW(errt::SeededRealVectorSampler::seedSpace(std::make_shared<ompl::base::SE3StateSpace>(), 1),
                 errt::Exception);
    EXPECT_THROW(errt::SeededRealVectorSampler::seedSpace(nullptr, 1), errt::Exception);
    // Two samplers of a seeded space draw the same states.
    auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    errt::SeededRealVectorSampler::seedSpace(space, 5);
    const auto a = space->allocStateSampler(), b = space->allocStateSampler();
    ompl::base::ScopedState<ompl::base::RealVectorStateSpace> x(space), y(space);
    a->sampleUniform(x.get());
    b->sampleUniform(y.get());
    EXPECT_EQ(x[0], y[0]);
    EXPECT_EQ(x[1], y[1]);
}
