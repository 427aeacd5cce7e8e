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

    // Asked, never firing: the same as evaluate() without a condition (which runs with one that never fires).
    std::vector<errt::Candidate> full = planned.candidates;
    std::size_t asked = 0;
    evaluator.evaluate(full, ob::PlannerTerminationCondition([&asked] {
                           ++asked;
                           return false;
                       }));
    EXPECT_FALSE(evaluator.wasInterrupted());
    EXPECT_GT(asked, 0u) << "the condition was never consulted";
    const std::size_t allSolves = evaluator.getSolveCount();
    const int fullSelected = evaluator.getSelected();
    ASSERT_GT(allSolves, 2u);
    std::vector<errt::Candidate> plain = planned.candidates;
    evaluator.evaluate(plain);
    EXPECT_EQ(evaluator.getSelected(), fullSelected);
    EXPECT_EQ(evaluator.getSolveCount(), allSolves);
    for (std::size_t i = 0; i < full.size(); ++i)  // NaN: not reached (no gain, no solve)
        EXPECT_TRUE(plain[i].cost == full[i].cost || (std::isnan(plain[i].cost) && std::isnan(full[i].cost)))
            << "candidate " << i << ": " << plain[i].cost << " vs " << full[i].cost;

    // Reached candidates that the planner could not improve (its condition fired): interrupted, not not_reached,
    // and the evaluation says it was interrupted although its own condition never fired.
    std::vector<errt::Candidate> unimproved = planned.candidates;
    std::size_t dropped = 0;
    for (std::size_t i = 0; i < unimproved.size() && dropped < 3; ++i)
        if (unimproved[i].reached && static_cast<int>(i) != fullSelected)
        {
            unimproved[i].path.reset();
            unimproved[i].interrupted = true;
            ++dropped;
        }
    ASSERT_EQ(dropped, 3u);
    evaluator.evaluate(unimproved);
    EXPECT_TRUE(evaluator.wasInterrupted());
    std::size_t marked = 0;
    for (std::size_t i = 0; i < unimproved.size(); ++i)
        if (unimproved[i].reached && !unimproved[i].path)
        {
            ++marked;
            EXPECT_EQ(evaluator.getEvaluations()[i].state, errt::ExplorationEvaluator::State::Interrupted);
            EXPECT_FALSE(evaluator.getEvaluations()[i].gainComputed);
        }
    EXPECT_EQ(marked, 3u);
    EXPECT_EQ(evaluator.getSelected(), fullSelected);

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

    // Tree: ten million iterations would take minutes; a 0.5 s budget ends the tree and still yields a plan. (With
    // 0.05 s, a loaded machine spent the whole budget on the snapshot and the goals: no tree vertex, no plan.)
    errt::ExplorationProblem::Parameters p;
    p.iter = 10000000;
    const auto t = problem.solve(known, world.bounds(), x0, p, ob::timedPlannerTerminationCondition(0.5));
    EXPECT_EQ(t.outcome, errt::ExplorationProblem::Outcome::Selected) << t.message;
    EXPECT_LT(t.times.total, 5.0);  // generous: ignoring the condition takes minutes
    // The condition had fired when the improvement began: the first candidate is improved, the other reached ones
    // are not evaluated (state interrupted, no gain), not "not reached".
    std::size_t unimproved = 0;
    for (std::size_t i = 0; i < t.candidates.size(); ++i)
        if (t.candidates[i].reached && !t.candidates[i].path)
        {
            ++unimproved;
            EXPECT_TRUE(t.candidates[i].interrupted) << "candidate " << i;
            EXPECT_EQ(t.evaluations[i].state, errt::ExplorationEvaluator::State::Interrupted) << "candidate " << i;
            EXPECT_FALSE(t.evaluations[i].gainComputed) << "candidate " << i;
            EXPECT_TRUE(std::isnan(t.candidates[i].informationGain)) << "candidate " << i;
        }
    EXPECT_GT(unimproved, 0u);

    // NMPC stage, with pruning (the default): a condition that fires in the middle of the NMPC stage. The number of
    // times a call asks its condition is deterministic (one per tree iteration, one per improved candidate, one per
    // round of solves), so a first call counts them and the second one fires a few checks before the end.
    p.iter = 1500;
    std::size_t checks = 0;
    const auto full = problem.solve(known, world.bounds(), x0, p, ob::PlannerTerminationCondition([&checks] {
                                        ++checks;
                                        return false;
                                    }));
    ASSERT_EQ(full.outcome, errt::ExplorationProblem::Outcome::Selected) << full.message;
    ASSERT_GT(full.nmpcSolves, 8u);
    const std::size_t fireAt = checks - 3;  // the last checks are between rounds of NMPC solves
    std::size_t count = 0;
    const auto cut = problem.solve(known, world.bounds(), x0, p,
                                   ob::PlannerTerminationCondition([&count, fireAt] { return ++count >= fireAt; }));
    ASSERT_EQ(cut.outcome, errt::ExplorationProblem::Outcome::Selected) << cut.message;
    EXPECT_GE(cut.nmpcSolves, 2u);
    EXPECT_LT(cut.nmpcSolves, full.nmpcSolves);
    EXPECT_LE(count, fireAt + 1);  // not asked again once it has fired, but for the stage that stops
    using State = errt::ExplorationEvaluator::State;
    std::size_t interrupted = 0;
    ASSERT_EQ(cut.evaluations.size(), full.evaluations.size());
    for (std::size_t i = 0; i < cut.evaluations.size(); ++i)
    {
        const auto &c = cut.evaluations[i], &f = full.evaluations[i];
        // The tree, the improvement and the gains are the same; the stage stops between rounds.
        EXPECT_EQ(c.gain, f.gain) << "candidate " << i;
        if (c.state == State::Solved)
        {
            EXPECT_EQ(f.state, State::Solved) << "candidate " << i;
            EXPECT_EQ(c.actuation, f.actuation) << "candidate " << i;
        }
        if (c.state == State::Pruned)  // pruned against a higher best total: pruned in the full run too
        {
            EXPECT_EQ(f.state, State::Pruned) << "candidate " << i;
        }
        if (c.state == State::Interrupted)
        {
            ++interrupted;
            EXPECT_TRUE(cut.candidates[i].interrupted);
            EXPECT_LT(c.lowerBound, cut.evaluations[static_cast<std::size_t>(cut.selected)].total)
                << "an interrupted candidate could still have won";
        }
    }
    EXPECT_GE(interrupted, 1u);
    EXPECT_EQ(cut.evaluations[static_cast<std::size_t>(cut.selected)].state, State::Solved);
}
