// ExplorationProblem::buildSetup(): the problem of one call, built as solve() builds it (what `errt bench planning`
// and the planner benchmarks run every planner on).
#include "planners/PlannerTestSetup.h"

#include <errt/Exception.h>
#include <errt/objectives/ExplorationObjective.h>
#include <errt/planners/ERRT.h>
#include <errt/planners/ExplorationProblem.h>
#include <errt/planners/MultiGoalRegion.h>
#include <errt/world/CaveGenerator.h>
#include <errt/world/CaveOptions.h>
#include <errt/world/World.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include <gtest/gtest.h>

#include <cmath>

#include <memory>
#include <vector>

namespace
{
    using Cave = errt::test::PaperCave;

    /** 800 iterations, 12 goals. */
    errt::ExplorationProblem::Parameters parameters(std::uint64_t seed)
    {
        return errt::test::testParameters(seed, 800, 12);
    }
}  // namespace

TEST(BuildSetup, SameProblemAsSolve)
{
    const Cave cave(1);
    const Eigen::VectorXd x0 = errt::ExplorationProblem::uavState(cave.start);
    errt::ExplorationProblem problem;
    const auto p = parameters(3);
    const errt::ExplorationProblem::Result solved = problem.solve(cave.known, cave.world->bounds(), x0, p);
    const errt::ExplorationProblem::Setup setup = problem.buildSetup(cave.known, cave.world->bounds(), x0, p);
    ASSERT_TRUE(setup.ready) << setup.message;
    ASSERT_TRUE(setup.simpleSetup && setup.goalRegion && setup.objective && setup.evaluator && setup.gain);
    EXPECT_EQ(setup.goals.goals, solved.goals);
    ASSERT_EQ(setup.goalRegion->getGoalCount(), solved.goals.size());
    for (std::size_t i = 0; i < solved.goals.size(); ++i)
    {
        const auto *g = setup.goalRegion->getGoal(i)->as<ompl::base::RealVectorStateSpace::StateType>();
        EXPECT_EQ(Eigen::Vector3d(g->values[0], g->values[1], g->values[2]), solved.goals[i]);
    }
    const ompl::base::ProblemDefinitionPtr &pdef = setup.simpleSetup->getProblemDefinition();
    ASSERT_EQ(pdef->getStartStateCount(), 1u);
    EXPECT_EQ(pdef->getGoal(), setup.goalRegion);
    EXPECT_EQ(pdef->getOptimizationObjective(), setup.objective);
    EXPECT_TRUE(setup.simpleSetup->getSpaceInformation()->isValid(pdef->getStartState(0)));

    // ERRT on the setup, with the setup's evaluator, plans a candidate as solve() does; a second setup of the same
    // seed gives the same plan.
    const auto plan = [&p](const errt::ExplorationProblem::Setup &su) {
        auto planner = std::make_shared<errt::ERRT>(su.simpleSetup->getSpaceInformation());
        planner->setExplorationParameters(p);
        planner->setLocalSeed(static_cast<std::uint_fast32_t>(p.seed));  // the setup seeds only the state sampler
        const auto evaluator = su.evaluator;
        planner->setCandidateEvaluator([evaluator](std::vector<errt::Candidate> &c) { evaluator->evaluate(c); });
        planner->setProblemDefinition(su.simpleSetup->getProblemDefinition());
        planner->setup();
        planner->solve(ompl::base::plannerNonTerminatingCondition());
        return planner;
    };
    const auto first = plan(setup);
    ASSERT_EQ(first->getCandidates().size(), solved.candidates.size());
    ASSERT_GE(solved.selected, 0);
    ASSERT_GE(first->getSelected(), 0);
    EXPECT_TRUE(pdef->hasExactSolution());
    // The same tree, candidates and selection as solve() itself.
    EXPECT_EQ(first->getSelected(), solved.selected);
    for (std::size_t i = 0; i < solved.candidates.size(); ++i)
    {
        EXPECT_EQ(first->getCandidates()[i].reached, solved.candidates[i].reached) << i;
        if (solved.candidates[i].reached)
        {
            EXPECT_EQ(first->getCandidates()[i].length, solved.candidates[i].length) << i;
            const double a = first->getCandidates()[i].cost, b = solved.candidates[i].cost;
            EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << i << ": " << a << " vs " << b;
        }
    }
    const auto again = plan(problem.buildSetup(cave.known, cave.world->bounds(), x0, p));
    EXPECT_EQ(again->getSelected(), first->getSelected());
    for (std::size_t i = 0; i < first->getCandidates().size(); ++i)
    {
        EXPECT_EQ(again->getCandidates()[i].reached, first->getCandidates()[i].reached) << i;
        if (first->getCandidates()[i].reached)
        {
            EXPECT_EQ(again->getCandidates()[i].length, first->getCandidates()[i].length) << i;
        }
    }
}

TEST(BuildSetup, ReportsInvalidStartAndBadInput)
{
    const Cave cave(1);
    errt::ExplorationProblem problem;
    // (0.5, 8.5, 0.5) is unknown space in the 30 % snapshot (as in the `errt plan` tests).
    const auto setup =
        problem.buildSetup(cave.known, cave.world->bounds(),
                           errt::ExplorationProblem::uavState(Eigen::Vector3d(0.5, 8.5, 0.5)), parameters(1));
    EXPECT_FALSE(setup.ready);
    EXPECT_EQ(setup.outcome, errt::ExplorationProblem::Outcome::InvalidStart);
    EXPECT_FALSE(setup.message.empty());
    EXPECT_FALSE(setup.goalRegion);

    auto bad = parameters(1);
    bad.iter = 0;
    EXPECT_THROW(
        problem.buildSetup(cave.known, cave.world->bounds(), errt::ExplorationProblem::uavState(cave.start), bad),
        errt::Exception);
    EXPECT_THROW(problem.buildSetup(nullptr, cave.world->bounds(), errt::ExplorationProblem::uavState(cave.start),
                                    parameters(1)),
                 errt::Exception);
}
