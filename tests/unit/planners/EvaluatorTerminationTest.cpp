#include <errt/planners/ExplorationEvaluator.h>
#include <errt/planners/ExplorationProblem.h>
#include <errt/world/CaveGenerator.h>
#include <errt/world/CaveOptions.h>
#include <errt/world/World.h>

#include <octomap/OcTree.h>

#include <gtest/gtest.h>

#include <cmath>

namespace ob = ompl::base;

TEST(ExplorationEvaluator, StopsSolvingOnceTheTerminationConditionFires)
{
    const errt::World world = errt::CaveGenerator(errt::CaveOptions::paperCave(1)).generate();
    const std::shared_ptr<const octomap::OcTree> known = world.partiallyKnown(0.3);
    const Eigen::VectorXd x0 = errt::ExplorationProblem::uavState(*world.start());
    errt::ExplorationProblem::Parameters p;
    p.iter = 1000;
    p.nGoal = 20;
    p.nP = 20;
    p.seed = 5;
    p.pruning = false;  // every candidate with gain would be solved
    errt::ExplorationProblem problem;
    const auto planned = problem.solve(known, world.bounds(), x0, p);
    ASSERT_EQ(planned.outcome, errt::ExplorationProblem::Outcome::Selected) << planned.message;
    const auto setup = problem.buildSetup(known, world.bounds(), x0, p);
    ASSERT_TRUE(setup.ready) << setup.message;
    errt::ExplorationEvaluator &evaluator = *setup.evaluator;

    // Never firing: the same as evaluate() without a condition.
    std::vector<errt::Candidate> full = planned.candidates;
    evaluator.evaluate(full, ob::plannerNonTerminatingCondition());
    EXPECT_FALSE(evaluator.wasInterrupted());
    const std::size_t allSolves = evaluator.getSolveCount();
    const int fullSelected = evaluator.getSelected();
    ASSERT_GT(allSolves, 2u);
    std::vector<errt::Candidate> plain = planned.candidates;
    evaluator.evaluate(plain);
    EXPECT_EQ(evaluator.getSelected(), fullSelected);
    EXPECT_EQ(evaluator.getSolveCount(), allSolves);

    // Already fired: one round of solves, the rest interrupted, the choice among those solved.
    std::vector<errt::Candidate> cut = planned.candidates;
    evaluator.evaluate(cut, ob::PlannerTerminationCondition([] { return true; }));
    EXPECT_TRUE(evaluator.wasInterrupted());
    EXPECT_GE(evaluator.getSolveCount(), 1u);
    EXPECT_LT(evaluator.getSolveCount(), allSolves);
    std::size_t interrupted = 0, solved = 0;
    for (std::size_t i = 0; i < cut.size(); ++i)
    {
        const auto &e = evaluator.getEvaluations()[i];
        if (e.state == errt::ExplorationEvaluator::State::Interrupted)
        {
            ++interrupted;
            EXPECT_TRUE(cut[i].interrupted);
            EXPECT_TRUE(std::isnan(cut[i].cost));
        }
        if (e.state == errt::ExplorationEvaluator::State::Solved)
            ++solved;
    }
    EXPECT_EQ(solved, evaluator.getSolveCount());
    EXPECT_EQ(solved + interrupted, allSolves);
    ASSERT_GE(evaluator.getSelected(), 0);
    EXPECT_EQ(evaluator.getEvaluations()[static_cast<std::size_t>(evaluator.getSelected())].state,
              errt::ExplorationEvaluator::State::Solved);
}

TEST(ExplorationProblem, HonoursTheTerminationConditionInTheTreeAndInTheNmpcStage)
{
    const errt::World world = errt::CaveGenerator(errt::CaveOptions::paperCave(1)).generate();
    const std::shared_ptr<const octomap::OcTree> known = world.partiallyKnown(0.3);
    const Eigen::VectorXd x0 = errt::ExplorationProblem::uavState(*world.start());
    errt::ExplorationProblem problem;

    // Tree: ten million iterations would take minutes; a 0.05 s budget ends the tree and still yields a plan.
    errt::ExplorationProblem::Parameters p;
    p.iter = 10000000;
    const auto t = problem.solve(known, world.bounds(), x0, p, ob::timedPlannerTerminationCondition(0.05));
    EXPECT_EQ(t.outcome, errt::ExplorationProblem::Outcome::Selected) << t.message;
    EXPECT_LT(t.times.total, 5.0);  // generous: ignoring the condition takes minutes

    // NMPC stage: without pruning every candidate with gain is solved; an expired condition stops after a round.
    p.iter = 1500;
    p.pruning = false;
    const auto full = problem.solve(known, world.bounds(), x0, p);
    const auto cut = problem.solve(known, world.bounds(), x0, p, ob::PlannerTerminationCondition([] { return true; }));
    ASSERT_EQ(full.outcome, errt::ExplorationProblem::Outcome::Selected) << full.message;
    EXPECT_GT(full.nmpcSolves, 4u);
    EXPECT_LT(cut.nmpcSolves, full.nmpcSolves);
}
