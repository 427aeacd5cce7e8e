// ExplorationEvaluator (paper cost, exact pruning) and ExplorationProblem (one exploration call) on the paper cave.

#include "PlannerTestSetup.h"
#include "TestMaps.h"

#include <errt/Exception.h>
#include <errt/exploration/InformationGain.h>
#include <errt/map/OctoMapValidityChecker.h>
#include <errt/map/PlanningMap.h>
#include <errt/map/VoxelMotionValidator.h>
#include <errt/nmpc/NmpcSolver.h>
#include <errt/nmpc/UavModel.h>
#include <errt/planners/ExplorationEvaluator.h>
#include <errt/objectives/ExplorationObjective.h>
#include <errt/planners/ExplorationProblem.h>
#include <errt/sensor/LidarModel.h>
#include <errt/sensor/SensorVisibility.h>
#include <errt/world/CaveGenerator.h>
#include <errt/world/World.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <octomap/OcTree.h>

#include <gtest/gtest.h>
#include <array>
#include <thread>
#include <utility>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    using Cave = errt::test::PaperCave;
    using errt::test::testParameters;

    std::vector<Eigen::Vector3d> positions(const errt::Candidate &c)
    {
        std::vector<Eigen::Vector3d> out;
        for (const ob::State *s : c.path->getStates())
        {
            const auto *r = s->as<ob::RealVectorStateSpace::StateType>();
            out.emplace_back(r->values[0], r->values[1], r->values[2]);
        }
        return out;
    }

    /** Gain and NMPC on the same snapshot as ExplorationProblem builds (defaults: g_res = octree's, r = 0.4). */
    struct EvaluationSetup
    {
        std::shared_ptr<const errt::InformationGain> gain;
        errt::NmpcSolverPtr solver;

        EvaluationSetup(const Cave &cave, unsigned int horizon)
        {
            gain = std::make_shared<const errt::InformationGain>(
                errt::test::makeScene(cave.known, cave.world->bounds()).visibility);
            errt::NmpcOptions n;
            n.horizon = horizon;
            solver = std::make_shared<errt::NmpcSolver>(std::make_shared<const errt::UavModel>(), n);
        }
    };

    /** Candidates of one ERRT call (paths with their points). */
    std::vector<errt::Candidate> candidatesOf(const Cave &cave, std::uint64_t seed)
    {
        errt::ExplorationProblem problem;
        const auto r = problem.solve(cave.known, cave.world->bounds(), errt::ExplorationProblem::uavState(cave.start),
                                     testParameters(seed));
        EXPECT_EQ(r.outcome, errt::ExplorationProblem::Outcome::Selected) << r.message;
        return r.candidates;
    }

    /** Brute force: index of the least K_a J_a + K_d length - K_nu nu over candidates with nu > 0 (ties: least). */
    int bruteForce(const std::vector<errt::Candidate> &candidates, const errt::InformationGain &gain,
                   errt::NmpcSolver &solver, const Eigen::VectorXd &x0, double kD, double kNu, double kA)
    {
        int best = -1;
        double bestTotal = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < candidates.size(); ++i)
        {
            if (!candidates[i].reached)
                continue;
            const std::vector<Eigen::Vector3d> p = positions(candidates[i]);
            const std::size_t nu = gain.gain(p);
            if (nu == 0)
                continue;
            solver.clearWarmStart();
            const double ja = solver.solve(p, x0).actuationCost;
            const double total = (kD * candidates[i].length - kNu * static_cast<double>(nu)) + kA * ja;
            if (total < bestTotal)
            {
                bestTotal = total;
                best = static_cast<int>(i);
            }
        }
        return best;
    }
}  // namespace

TEST(ExplorationEvaluator, PrunedSelectsExactlyWhatFullEvaluationSelects)
{
    std::size_t prunedSolves = 0, fullSolves = 0;
    for (const std::uint64_t seed : {1u, 2u, 3u})
    {
        const Cave cave(seed);
        const std::vector<errt::Candidate> base = candidatesOf(cave, seed);
        ASSERT_FALSE(base.empty());
        EvaluationSetup setup(cave, 20);
        const Eigen::VectorXd x0 = errt::ExplorationProblem::uavState(cave.start, Eigen::Vector3d(0.3, -0.2, 0.0));
        for (const double kNu : {0.05, 0.5, 5.0})
        {
            errt::ExplorationEvaluator::Options o;
            o.gainWeight = kNu;
            o.pruning = true;
            errt::ExplorationEvaluator pruned(setup.gain, setup.solver, x0, o);
            o.pruning = false;
            errt::ExplorationEvaluator full(setup.gain, setup.solver, x0, o);
            std::vector<errt::Candidate> a = base, b = base;
            pruned.evaluate(a);
            full.evaluate(b);
            ASSERT_GE(full.getSelected(), 0);
            EXPECT_EQ(pruned.getSelected(), full.getSelected()) << "seed " << seed << " K_nu " << kNu;
            EXPECT_EQ(pruned.getSelected(),
                      bruteForce(base, *setup.gain, *setup.solver, x0, o.distanceWeight, kNu, o.actuationWeight));
            prunedSolves += pruned.getSolveCount();
            fullSolves += full.getSolveCount();
            const auto &ea = pruned.getEvaluations();
            const auto &eb = full.getEvaluations();
            ASSERT_EQ(ea.size(), base.size());
            for (std::size_t i = 0; i < base.size(); ++i)
            {
                EXPECT_EQ(ea[i].state == errt::ExplorationEvaluator::State::NotReached, !base[i].reached);
                EXPECT_EQ(ea[i].gain, eb[i].gain);
                if (base[i].reached)
                {
                    EXPECT_EQ(ea[i].lowerBound, eb[i].lowerBound);
                }
                if (ea[i].solved())
                {
                    // Order-independent solves: the same J_a bit for bit.
                    EXPECT_EQ(ea[i].actuation, eb[i].actuation);
                    EXPECT_EQ(ea[i].total, eb[i].total);
                    EXPECT_EQ(a[i].cost, ea[i].total);
                }
                else if (ea[i].state == errt::ExplorationEvaluator::State::Pruned)
                {
                    // A pruned candidate could not have won: its full total exceeds the best strictly.
                    EXPECT_GT(eb[i].total, eb[static_cast<std::size_t>(full.getSelected())].total);
                    EXPECT_GT(ea[i].lowerBound, ea[static_cast<std::size_t>(pruned.getSelected())].total);
                    EXPECT_TRUE(std::isinf(a[i].cost));
                }
                if (eb[i].state != errt::ExplorationEvaluator::State::NotReached && eb[i].gain > 0)
                {
                    EXPECT_TRUE(eb[i].solved());
                    EXPECT_GE(eb[i].actuation, 0.0);
                    EXPECT_GE(eb[i].total, eb[i].lowerBound);
                }
                if (eb[i].gain == 0 && base[i].reached)
                {
                    EXPECT_EQ(eb[i].state, errt::ExplorationEvaluator::State::NoGain);
                    EXPECT_TRUE(std::isnan(b[i].cost));
                }
            }
        }
    }
    EXPECT_LT(prunedSolves, fullSolves);  // pruning does skip solves on these maps
    std::cout << "[ info     ] NMPC solves over 9 evaluations: " << prunedSolves << " pruned, " << fullSolves << " full"
              << std::endl;
}

TEST(ExplorationEvaluator, ParallelRoundsSelectExactlyWhatOneThreadSelects)
{
    // Rounds of two concurrent solves (NmpcOptions::threads = 2) against one solve at a time, with and without
    // pruning, and with MUMPS: the same selection, and the same J_a bit for bit wherever both solved (the
    // frontal solver) or within the stated tolerance (frontal against MUMPS).
    for (const std::uint64_t seed : {1u, 2u})
    {
        const Cave cave(seed);
        const std::vector<errt::Candidate> base = candidatesOf(cave, seed);
        ASSERT_FALSE(base.empty());
        EvaluationSetup setup(cave, 20);
        const Eigen::VectorXd x0 = errt::ExplorationProblem::uavState(cave.start, Eigen::Vector3d(0.3, -0.2, 0.0));
        errt::NmpcOptions n;
        n.horizon = 20;
        n.threads = 1;
        auto single = std::make_shared<errt::NmpcSolver>(std::make_shared<const errt::UavModel>(), n);
        n.linearSolver = errt::NmpcOptions::LinearSolver::Mumps;
        auto mumps = std::make_shared<errt::NmpcSolver>(std::make_shared<const errt::UavModel>(), n);
        for (const bool pruning : {true, false})
        {
            errt::ExplorationEvaluator::Options o;
            o.gainWeight = 0.5;
            o.pruning = pruning;
            errt::ExplorationEvaluator two(setup.gain, setup.solver, x0, o);
            errt::ExplorationEvaluator one(setup.gain, single, x0, o);
            errt::ExplorationEvaluator viaMumps(setup.gain, mumps, x0, o);
            std::vector<errt::Candidate> a = base, b = base, c = base;
            two.evaluate(a);
            one.evaluate(b);
            viaMumps.evaluate(c);
            ASSERT_GE(one.getSelected(), 0);
            EXPECT_EQ(two.getSelected(), one.getSelected()) << "seed " << seed << " pruning " << pruning;
            EXPECT_EQ(viaMumps.getSelected(), one.getSelected()) << "seed " << seed << " pruning " << pruning;
            if (!pruning)
            {
                EXPECT_EQ(two.getSolveCount(), one.getSolveCount());
            }
            for (std::size_t i = 0; i < base.size(); ++i)
            {
                const auto &ea = two.getEvaluations()[i], &eb = one.getEvaluations()[i],
                           &ec = viaMumps.getEvaluations()[i];
                if (ea.solved() && eb.solved())
                {
                    EXPECT_EQ(ea.actuation, eb.actuation) << "candidate " << i;
                }
                if (eb.solved() && ec.solved())
                {
                    EXPECT_NEAR(ec.actuation, eb.actuation, 1e-6 * eb.actuation + 1e-6) << "candidate " << i;
                }
            }
        }
    }
}

TEST(ExplorationEvaluator, WithoutGainAndActuationWeightsTheShortestPathWins)
{
    const Cave cave(1);
    const std::vector<errt::Candidate> base = candidatesOf(cave, 5);
    EvaluationSetup setup(cave, 20);
    errt::ExplorationEvaluator::Options o;
    o.gainWeight = 0.0;
    o.actuationWeight = 0.0;
    errt::ExplorationEvaluator evaluator(setup.gain, setup.solver, errt::ExplorationProblem::uavState(cave.start), o);
    std::vector<errt::Candidate> c = base;
    evaluator.evaluate(c);
    int shortest = -1;
    for (std::size_t i = 0; i < c.size(); ++i)
        if (c[i].reached && setup.gain->gain(positions(c[i])) > 0 &&
            (shortest < 0 || c[i].length < c[static_cast<std::size_t>(shortest)].length))
            shortest = static_cast<int>(i);
    ASSERT_GE(shortest, 0);
    EXPECT_EQ(evaluator.getSelected(), shortest);
    EXPECT_LE(evaluator.getSolveCount(), 2u);  // J_a = 0 weight: the first total equals its bound
}

TEST(ExplorationEvaluator, TakesTheLengthFromThePathNotFromTheCandidate)
{
    // A caller's candidates with `length` left at its default (infinity): the bound was K_d * inf, and with K_d = 0 a
    // NaN that broke the sort's ordering. The evaluator measures the path itself and selects as with lengths set.
    const Cave cave(1);
    const std::vector<errt::Candidate> base = candidatesOf(cave, 5);
    EvaluationSetup setup(cave, 20);
    for (const double kD : {1.0, 0.0})
    {
        errt::ExplorationEvaluator::Options o;
        o.distanceWeight = kD;
        errt::ExplorationEvaluator evaluator(setup.gain, setup.solver, errt::ExplorationProblem::uavState(cave.start),
                                             o);
        std::vector<errt::Candidate> withLengths = base, without = base;
        for (errt::Candidate &c : without)
            c.length = std::numeric_limits<double>::infinity();
        evaluator.evaluate(withLengths);
        const int expected = evaluator.getSelected();
        const std::vector<errt::ExplorationEvaluator::Evaluation> reference = evaluator.getEvaluations();
        evaluator.evaluate(without);
        ASSERT_GE(expected, 0);
        EXPECT_EQ(evaluator.getSelected(), expected) << "K_d " << kD;
        for (std::size_t i = 0; i < base.size(); ++i)
        {
            if (base[i].reached && base[i].path)
            {
                EXPECT_EQ(evaluator.getEvaluations()[i].lowerBound, reference[i].lowerBound) << "candidate " << i;
                EXPECT_EQ(without[i].length, base[i].length) << "candidate " << i;
            }
        }
    }
}

TEST(ExplorationEvaluator, WithALargeGainWeightTheHighestGainPathWins)
{
    const Cave cave(2);
    const std::vector<errt::Candidate> base = candidatesOf(cave, 7);
    EvaluationSetup setup(cave, 20);
    errt::ExplorationEvaluator::Options o;
    o.gainWeight = 1e6;
    errt::ExplorationEvaluator evaluator(setup.gain, setup.solver, errt::ExplorationProblem::uavState(cave.start), o);
    std::vector<errt::Candidate> c = base;
    evaluator.evaluate(c);
    std::size_t most = 0;
    for (const errt::Candidate &k : c)
        if (k.reached)
            most = std::max(most, setup.gain->gain(positions(k)));
    ASSERT_GT(most, 0u);
    ASSERT_GE(evaluator.getSelected(), 0);
    EXPECT_EQ(evaluator.getEvaluations()[static_cast<std::size_t>(evaluator.getSelected())].gain, most);
}

TEST(ExplorationEvaluator, SolvesThatDoNotConvergeAreExcluded)
{
    // One Ipopt iteration cannot converge: every solve ends at the iteration limit with the last iterate's J_a, a
    // number that is not the optimal actuation. Such candidates are Failed (cost NaN), never selected.
    const Cave cave(1);
    std::vector<errt::Candidate> candidates = candidatesOf(cave, 3);
    const Eigen::VectorXd x0 = errt::ExplorationProblem::uavState(cave.start);
    EvaluationSetup setup(cave, 20);
    errt::NmpcOptions one = setup.solver->getOptions();
    one.maxIterations = 1;
    const auto limited = std::make_shared<errt::NmpcSolver>(std::make_shared<const errt::UavModel>(), one);
    errt::ExplorationEvaluator evaluator(setup.gain, limited, x0);
    evaluator.evaluate(candidates);
    std::size_t failed = 0;
    for (std::size_t i = 0; i < candidates.size(); ++i)
    {
        const auto &e = evaluator.getEvaluations()[i];
        EXPECT_NE(e.state, errt::ExplorationEvaluator::State::Solved) << "candidate " << i;
        if (e.state == errt::ExplorationEvaluator::State::Failed)
        {
            ++failed;
            EXPECT_EQ(e.nmpcStatus, errt::NmpcSummary::Status::IterationLimit) << "candidate " << i;
            EXPECT_TRUE(std::isnan(candidates[i].cost)) << "candidate " << i;
        }
    }
    EXPECT_GT(failed, 0u);
    EXPECT_EQ(evaluator.getSelected(), -1);
}

TEST(ExplorationEvaluator, APathThatDoesNotLeaveTheStartIsNeverACandidate)
{
    // The start inside a goal's ball, and no vertex there that sees the goal: the improved path is the start alone.
    // Where the start sees unknown space it costs no length and no actuation (total -K_nu nu), so it won before. Here
    // a path of one state (and one of two coincident states) at a candidate's end, which sees unknown space: both
    // are excluded (no_motion), and the choice is among the paths that move.
    const Cave cave(1);
    const std::vector<errt::Candidate> base = candidatesOf(cave, 5);
    EvaluationSetup setup(cave, 20);
    const Eigen::VectorXd x0 = errt::ExplorationProblem::uavState(cave.start);
    errt::ExplorationEvaluator evaluator(setup.gain, setup.solver, x0);
    std::vector<errt::Candidate> reference = base;
    evaluator.evaluate(reference);
    const int expected = evaluator.getSelected();
    ASSERT_GE(expected, 0);

    std::vector<errt::Candidate> c = base;
    std::size_t stay = 0, still = 0;
    for (std::size_t i = 0; i < c.size(); ++i)
        if (c[i].reached && c[i].path && static_cast<int>(i) != expected)
        {
            const auto si = c[i].path->getSpaceInformation();
            const ob::State *end = c[i].path->getState(c[i].path->getStateCount() - 1);
            ASSERT_GT(setup.gain->gain(std::vector<Eigen::Vector3d>{positions(c[i]).back()}), 0u) << "candidate " << i;
            auto start = std::make_shared<og::PathGeometric>(si, end);
            if (stay == 0)
                stay = i;
            else if (still == 0)
            {
                start->append(end);  // two states, length 0
                still = i;
            }
            else
                break;
            c[i].path = start;
            c[i].length = 0.0;
        }
    ASSERT_GT(still, 0u);
    evaluator.evaluate(c);
    for (const std::size_t i : {stay, still})
    {
        const auto &e = evaluator.getEvaluations()[i];
        EXPECT_EQ(e.state, errt::ExplorationEvaluator::State::NoMotion) << "candidate " << i;
        EXPECT_STREQ(errt::toString(e.state), "no_motion");
        EXPECT_FALSE(e.gainComputed);
        EXPECT_TRUE(std::isnan(c[i].cost));
        EXPECT_EQ(e.length, 0.0);
    }
    EXPECT_EQ(evaluator.getSelected(), expected);
}

TEST(ExplorationEvaluator, RejectsBadInput)
{
    const Cave cave(1);
    EvaluationSetup setup(cave, 5);
    errt::ExplorationEvaluator::Options o;
    o.gainWeight = std::nan("");
    try
    {
        errt::ExplorationEvaluator e(setup.gain, setup.solver, errt::ExplorationProblem::uavState(cave.start), o);
        FAIL() << "NaN K_nu accepted";
    }
    catch (const errt::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("K_nu"), std::string::npos) << e.what();
    }
    EXPECT_THROW(errt::ExplorationEvaluator(setup.gain, setup.solver, Eigen::VectorXd::Zero(3)), errt::Exception);
    EXPECT_THROW(errt::ExplorationEvaluator(nullptr, setup.solver, Eigen::VectorXd::Zero(8)), errt::Exception);
    EXPECT_THROW(errt::ExplorationEvaluator(setup.gain, nullptr, Eigen::VectorXd::Zero(8)), errt::Exception);
    Eigen::VectorXd nanState = errt::ExplorationProblem::uavState(cave.start);
    nanState[4] = std::nan("");
    EXPECT_THROW(errt::ExplorationEvaluator(setup.gain, setup.solver, nanState), errt::Exception);
    // Each weight by name: NaN, infinite and negative are refused.
    const std::pair<const char *, double errt::ExplorationEvaluator::Options::*> weights[] = {
        {"K_d", &errt::ExplorationEvaluator::Options::distanceWeight},
        {"K_nu", &errt::ExplorationEvaluator::Options::gainWeight},
        {"K_a", &errt::ExplorationEvaluator::Options::actuationWeight}};
    for (const auto &[name, member] : weights)
        for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity(), -1.0, 1e308,
                                 std::nextafter(errt::ExplorationObjective::kMaxWeight, 2e6)})
        {
            errt::ExplorationEvaluator::Options w;
            w.*member = bad;
            try
            {
                errt::ExplorationEvaluator e(setup.gain, setup.solver, errt::ExplorationProblem::uavState(cave.start),
                                             w);
                ADD_FAILURE() << name << " = " << bad << " accepted";
            }
            catch (const errt::Exception &e)
            {
                EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
            }
        }
}

TEST(ExplorationProblem, PlansACollisionFreePathThatSeesUnknownSpace)
{
    const Cave cave(1);
    errt::ExplorationProblem problem;
    const auto params = testParameters(3);
    const auto r =
        problem.solve(cave.known, cave.world->bounds(), errt::ExplorationProblem::uavState(cave.start), params);
    ASSERT_EQ(r.outcome, errt::ExplorationProblem::Outcome::Selected) << r.message;
    EXPECT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_GE(r.selected, 0);
    ASSERT_EQ(r.candidates.size(), r.goals.size());
    ASSERT_EQ(r.evaluations.size(), r.candidates.size());
    const auto &e = r.evaluations[static_cast<std::size_t>(r.selected)];
    EXPECT_GT(e.gain, 0u);
    EXPECT_TRUE(e.solved());
    EXPECT_EQ(r.candidates[static_cast<std::size_t>(r.selected)].cost, e.total);
    for (const auto &k : r.evaluations)
    {
        if (k.solved())
        {
            EXPECT_GE(k.total, e.total);
        }
    }
    ASSERT_GE(r.path.size(), 2u);
    EXPECT_EQ(r.path.front(), cave.start);

    // Collision free on an independently built checker and motion validator.
    errt::PlanningMap::Options o;
    o.robotRadius = params.robotRadius;
    auto map = std::make_shared<const errt::PlanningMap>(cave.known, cave.world->bounds(), o);
    auto space = std::make_shared<ob::RealVectorStateSpace>(3);
    ob::RealVectorBounds b(3);
    for (unsigned int i = 0; i < 3; ++i)
    {
        b.setLow(i, cave.world->bounds().min[i]);
        b.setHigh(i, cave.world->bounds().max[i]);
    }
    space->setBounds(b);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<errt::OctoMapValidityChecker>(si, map));
    si->setMotionValidator(std::make_shared<errt::VoxelMotionValidator>(si, map));
    si->setup();
    ob::ScopedState<ob::RealVectorStateSpace> s1(si), s2(si);
    for (std::size_t k = 1; k < r.path.size(); ++k)
    {
        for (unsigned int i = 0; i < 3; ++i)
        {
            s1[i] = r.path[k - 1][i];
            s2[i] = r.path[k][i];
        }
        EXPECT_TRUE(si->isValid(s2.get())) << "point " << k;
        EXPECT_TRUE(si->checkMotion(s1.get(), s2.get())) << "segment " << k;
        EXPECT_LE((r.path[k] - r.path[k - 1]).norm(), params.interpolationSpacing + 1e-9);
    }
    EXPECT_GT(r.times.total, 0.0);
    EXPECT_GE(r.times.total, r.times.goals + r.times.tree);
    EXPECT_GE(r.nmpcSolves, 1u);
}

TEST(ExplorationProblem, SameSeedSamePlan)
{
    const Cave cave(2);
    errt::ExplorationProblem problem;
    const auto x0 = errt::ExplorationProblem::uavState(cave.start);
    const auto a = problem.solve(cave.known, cave.world->bounds(), x0, testParameters(11));
    const auto b = problem.solve(cave.known, cave.world->bounds(), x0, testParameters(11));
    ASSERT_EQ(a.outcome, errt::ExplorationProblem::Outcome::Selected) << a.message;
    EXPECT_EQ(a.selected, b.selected);
    EXPECT_EQ(a.goals, b.goals);
    ASSERT_EQ(a.path.size(), b.path.size());
    for (std::size_t i = 0; i < a.path.size(); ++i)
        EXPECT_EQ(a.path[i], b.path[i]) << "point " << i;  // bit-identical
    ASSERT_EQ(a.evaluations.size(), b.evaluations.size());
    for (std::size_t i = 0; i < a.evaluations.size(); ++i)
    {
        const double ca = a.candidates[i].cost, cb = b.candidates[i].cost;
        EXPECT_TRUE((std::isnan(ca) && std::isnan(cb)) || ca == cb) << i << ": " << ca << " vs " << cb;
    }
    const auto c = problem.solve(cave.known, cave.world->bounds(), x0, testParameters(12));
    EXPECT_NE(a.goals, c.goals);  // the seed matters
}

TEST(ExplorationProblem, NbvpHistoryIsExplicitAndResettable)
{
    // An NBVP call seeds its tree with the rest of the previous NBVP call's best branch (the receding horizon):
    // the same NBVP call on the same object plans from that history, resetHistory() makes it plan as a fresh
    // object does, and ERRT calls in between neither use nor change it.
    const Cave cave(2);
    const auto x0 = errt::ExplorationProblem::uavState(cave.start);
    auto nbvp = testParameters(5);
    nbvp.planner = errt::ExplorationProblem::Planner::NBVP;
    errt::ExplorationProblem fresh;
    const auto reference = fresh.solve(cave.known, cave.world->bounds(), x0, nbvp);
    ASSERT_EQ(reference.outcome, errt::ExplorationProblem::Outcome::Selected) << reference.message;

    errt::ExplorationProblem problem;
    EXPECT_TRUE(problem.getHistory().empty());
    const auto first = problem.solve(cave.known, cave.world->bounds(), x0, nbvp);
    EXPECT_EQ(first.path, reference.path);
    const auto history = problem.getHistory();
    ASSERT_FALSE(history.empty());
    problem.solve(cave.known, cave.world->bounds(), x0, testParameters(5));  // ERRT
    EXPECT_EQ(problem.getHistory(), history);
    // The history is used: the next call from the end of the first path plans otherwise with it than without.
    const auto next = errt::ExplorationProblem::uavState(first.path.back());
    errt::ExplorationProblem without;
    const auto withHistory = problem.solve(cave.known, cave.world->bounds(), next, nbvp);
    const auto withoutHistory = without.solve(cave.known, cave.world->bounds(), next, nbvp);
    ASSERT_EQ(withHistory.outcome, errt::ExplorationProblem::Outcome::Selected) << withHistory.message;
    // Both fly the same first edge here; the best branches differ (6 edges with the history, 8 without), and so
    // do the rests they keep for the next call.
    EXPECT_NE(withHistory.message, withoutHistory.message);
    EXPECT_NE(problem.getHistory(), without.getHistory());
    problem.resetHistory();
    EXPECT_TRUE(problem.getHistory().empty());
    const auto again = problem.solve(cave.known, cave.world->bounds(), x0, nbvp);
    EXPECT_EQ(again.path, reference.path);
}

TEST(ExplorationProblem, FullyKnownMapIsExplorationComplete)
{
    const Cave cave(1);
    errt::ExplorationProblem problem;
    const auto r = problem.solve(cave.world->tree(), cave.world->bounds(),
                                 errt::ExplorationProblem::uavState(cave.start), testParameters(1));
    EXPECT_EQ(r.outcome, errt::ExplorationProblem::Outcome::ExplorationComplete) << r.message;
    ASSERT_TRUE(r.goalStatus);
    EXPECT_EQ(*r.goalStatus, errt::GoalGenerator::Status::NoGoalExists);
    EXPECT_EQ(r.selected, -1);
    EXPECT_TRUE(r.candidates.empty());
}

TEST(ExplorationProblem, StartInRockOrUnknownIsInvalidStart)
{
    const Cave cave(1);
    errt::ExplorationProblem problem;
    const errt::Bounds &bounds = cave.world->bounds();
    Eigen::Vector3d rock = Eigen::Vector3d::Constant(std::nan(""));
    for (double x = bounds.min.x() + 0.5; x < bounds.max.x() && !rock.allFinite(); x += 1.0)
        for (double y = bounds.min.y() + 0.5; y < bounds.max.y() && !rock.allFinite(); y += 1.0)
        {
            const Eigen::Vector3d p(x, y, bounds.min.z() + 1.5);
            if (cave.world->state(p) == errt::VoxelState::Occupied)
                rock = p;
        }
    ASSERT_TRUE(rock.allFinite());
    const auto r =
        problem.solve(cave.world->tree(), bounds, errt::ExplorationProblem::uavState(rock), testParameters(1));
    EXPECT_EQ(r.outcome, errt::ExplorationProblem::Outcome::InvalidStart);
    EXPECT_EQ(r.status, ob::PlannerStatus::INVALID_START);
    EXPECT_NE(r.message.find("occupied"), std::string::npos) << r.message;
    EXPECT_FALSE(r.goalStatus);  // goal generation did not run: not "no goal exists"

    const Eigen::Vector3d outside = bounds.max + Eigen::Vector3d::Constant(1.0);
    const auto o = problem.solve(cave.known, bounds, errt::ExplorationProblem::uavState(outside), testParameters(1));
    EXPECT_EQ(o.outcome, errt::ExplorationProblem::Outcome::InvalidStart);
    EXPECT_NE(o.message.find("outside"), std::string::npos) << o.message;

    // Free in the world, but not yet known: the robot cannot be there as far as the map says.
    Eigen::Vector3d unknown = Eigen::Vector3d::Constant(std::nan(""));
    for (double x = bounds.min.x() + 0.5; x < bounds.max.x() && !unknown.allFinite(); x += 1.0)
        for (double y = bounds.min.y() + 0.5; y < bounds.max.y() && !unknown.allFinite(); y += 1.0)
        {
            const Eigen::Vector3d p(x, y, bounds.min.z() + 1.5);
            if (cave.world->state(p) == errt::VoxelState::Free && cave.known->search(p.x(), p.y(), p.z()) == nullptr)
                unknown = p;
        }
    ASSERT_TRUE(unknown.allFinite());
    const auto u = problem.solve(cave.known, bounds, errt::ExplorationProblem::uavState(unknown), testParameters(1));
    EXPECT_EQ(u.outcome, errt::ExplorationProblem::Outcome::InvalidStart);
    EXPECT_EQ(u.status, ob::PlannerStatus::INVALID_START);
    EXPECT_NE(u.message.find("unknown space"), std::string::npos) << u.message;
}

TEST(ExplorationProblem, RejectsBadParametersByName)
{
    const Cave cave(1);
    errt::ExplorationProblem problem;
    const auto x0 = errt::ExplorationProblem::uavState(cave.start);
    auto expectNamed = [&](errt::ExplorationProblem::Parameters p, const std::string &name) {
        try
        {
            problem.solve(cave.known, cave.world->bounds(), x0, p);
            ADD_FAILURE() << name << " accepted";
        }
        catch (const errt::Exception &e)
        {
            EXPECT_NE(std::string(e.what()).find("'" + name + "'"), std::string::npos) << e.what();
        }
    };
    auto p = testParameters(1);
    p.nGoal = 0;
    expectNamed(p, "n_goal");
    p = testParameters(1);
    p.iter = 0;
    expectNamed(p, "iter");
    p = testParameters(1);
    p.kNu = std::nan("");
    expectNamed(p, "K_nu");
    p = testParameters(1);
    p.thetaS = 4.0;
    expectNamed(p, "theta_s");
    p = testParameters(1);
    p.qU[1] = -1.0;
    expectNamed(p, "Q_u");
    p = testParameters(1);
    p.robotRadius = 0.0;
    expectNamed(p, "robot_radius");
    p = testParameters(1);
    p.gRes = 1.5;  // valid on its own, but not a multiple of this map's 1 m voxels
    expectNamed(p, "g_res");
    EXPECT_THROW(problem.solve(nullptr, cave.world->bounds(), x0, testParameters(1)), errt::Exception);
}

TEST(ExplorationProblem, RRTstarBaselineIsEvaluatedTheSameWay)
{
    const Cave cave(1);
    errt::ExplorationProblem problem;
    auto p = testParameters(4);
    p.planner = errt::ExplorationProblem::Planner::RRTstar;
    const auto r = problem.solve(cave.known, cave.world->bounds(), errt::ExplorationProblem::uavState(cave.start), p);
    ASSERT_EQ(r.candidates.size(), r.goals.size());
    std::size_t reached = 0;
    for (const auto &c : r.candidates)
        reached += c.reached ? 1 : 0;
    // RRT* plans toward one goal (the first goal-generation pick) and that candidate is evaluated as ERRT's are.
    ASSERT_EQ(r.outcome, errt::ExplorationProblem::Outcome::Selected) << r.message;
    EXPECT_EQ(reached, 1u);
    EXPECT_EQ(r.path.front(), cave.start);
    const auto &e = r.evaluations[static_cast<std::size_t>(r.selected)];
    EXPECT_GT(e.gain, 0u);
    EXPECT_TRUE(std::isfinite(e.actuation));
    // The paper's total, recomputed from the selected path's points (not from the evaluator's own fields).
    double length = 0.0;
    for (std::size_t k = 1; k < r.path.size(); ++k)
        length += (r.path[k] - r.path[k - 1]).norm();
    ASSERT_GT(length, 0.0);
    EXPECT_NEAR(e.length, length, 1e-9 * length);
    EXPECT_NEAR(e.total, p.kD * length - p.kNu * static_cast<double>(e.gain) + p.kA * e.actuation,
                1e-9 * std::max(1.0, std::abs(e.total)));
}

TEST(ExplorationProblem, RangeZeroIsRRTstarsAutomaticRangeForEveryTreePlanner)
{
    // range 0 (what ERRT reports while RRT*'s range is automatic) is accepted and reaches the RRT*-based planners as
    // RRT*'s automatic range (0.2 of the planning space's extent, here several metres): a different tree.
    const Cave cave(1);
    const Eigen::VectorXd x0 = errt::ExplorationProblem::uavState(cave.start);
    using Planner = errt::ExplorationProblem::Planner;
    for (const Planner planner : {Planner::ERRT, Planner::RRTstar, Planner::Frontier})
    {
        errt::ExplorationProblem problem;
        auto p = testParameters(4);
        p.planner = planner;
        const auto fixed = problem.solve(cave.known, cave.world->bounds(), x0, p);
        p.range = 0.0;
        const auto automatic = problem.solve(cave.known, cave.world->bounds(), x0, p);
        ASSERT_EQ(automatic.outcome, errt::ExplorationProblem::Outcome::Selected)
            << errt::toString(planner) << ": " << automatic.message;
        EXPECT_NE(automatic.path, fixed.path) << errt::toString(planner);
    }
}

TEST(ExplorationProblem, AnExcludedRRTstarPathIsNoCandidateAndNoExactSolution)
{
    // A 30 x 8 x 3 m corridor known free up to x = 20 m, unknown beyond; a 3 m lidar and 10 m goal balls, so that
    // RRT*'s path ends in a goal's ball where it sees nothing new (nu = 0): no candidate, and (as ERRT reports it)
    // not EXACT_SOLUTION, which RRT*'s own status said.
    auto tree = errt::test::makeTree(1.0);
    errt::test::fillBox(*tree, {0, 0, 0}, {30, 1, 3}, true);
    errt::test::fillBox(*tree, {0, 7, 0}, {30, 8, 3}, true);
    errt::test::fillBox(*tree, {0, 1, 0}, {20, 7, 3}, false);
    errt::Bounds bounds;
    bounds.min = Eigen::Vector3d(0, 0, 0);
    bounds.max = Eigen::Vector3d(30, 8, 3);
    auto p = testParameters(1);
    p.nGoal = 10;
    p.iter = 500;
    p.nP = 15;
    p.rS = 3.0;
    p.goalRadius = 10.0;
    p.planner = errt::ExplorationProblem::Planner::RRTstar;
    errt::ExplorationProblem problem;
    const auto r = problem.solve(tree, bounds, errt::ExplorationProblem::uavState({2.5, 4.5, 1.5}), p);
    ASSERT_EQ(r.outcome, errt::ExplorationProblem::Outcome::NoCandidate) << r.message;
    EXPECT_EQ(r.message, "no candidate: 1 of 10 goals reached (no unknown space in view: 1)");
    EXPECT_NE(r.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(r.status, ompl::base::PlannerStatus::TIMEOUT);
    EXPECT_TRUE(r.path.empty());
}

TEST(ExplorationProblem, RRTstarBaselinePathsAreInterpolatedAsERRTsAndRepeatable)
{
    // Tree edges that are whole multiples of the spacing once gave the baseline a point a rounding error from the
    // next one (a zero-length segment; seeds 1-4 and 6 had one to three).
    const Cave cave(1);
    errt::ExplorationProblem problem;
    for (std::uint64_t seed = 1; seed <= 6; ++seed)
    {
        auto p = testParameters(4);
        p.planner = errt::ExplorationProblem::Planner::RRTstar;
        p.seed = seed;
        const auto state = errt::ExplorationProblem::uavState(cave.start);
        const auto r = problem.solve(cave.known, cave.world->bounds(), state, p);
        ASSERT_EQ(r.outcome, errt::ExplorationProblem::Outcome::Selected) << "seed " << seed << ": " << r.message;
        ASSERT_GE(r.path.size(), 2u);
        for (std::size_t k = 1; k < r.path.size(); ++k)
        {
            const double step = (r.path[k] - r.path[k - 1]).norm();
            EXPECT_GT(step, 1e-6) << "seed " << seed << ", point " << k;
            EXPECT_LE(step, p.interpolationSpacing * (1.0 + 1e-9)) << "seed " << seed << ", point " << k;
        }
        const auto again = problem.solve(cave.known, cave.world->bounds(), state, p);
        EXPECT_EQ(again.path, r.path) << "seed " << seed;
        EXPECT_EQ(again.selected, r.selected) << "seed " << seed;
    }
}

TEST(ExplorationProblem, NoGoalFarEnoughIsNoCandidateWithInvalidGoal)
{
    // Goals exist in the map but every viewpoint is closer than min_goal_distance: no planner runs.
    const Cave cave(1);
    errt::ExplorationProblem problem;
    auto p = testParameters(4);
    p.minGoalDistance = 1000.0;
    const auto r = problem.solve(cave.known, cave.world->bounds(), errt::ExplorationProblem::uavState(cave.start), p);
    EXPECT_EQ(r.outcome, errt::ExplorationProblem::Outcome::NoCandidate);
    EXPECT_EQ(r.status, ompl::base::PlannerStatus::INVALID_GOAL);
    EXPECT_TRUE(r.goals.empty());
    EXPECT_TRUE(r.candidates.empty());
    EXPECT_EQ(r.selected, -1);
    EXPECT_NE(r.message.find("min_goal_distance"), std::string::npos) << r.message;
}

TEST(ExplorationProblem, CostTermsAreThePapersFromThePathPoints)
{
    // J_d = K_d * (sum of the distances between the path's points), J_e = -K_nu * nu, total = J_d + J_e + K_a * J_a,
    // recomputed here from the candidate's points, not from the evaluator's own length.
    const Cave cave(1);
    errt::ExplorationProblem problem;
    auto p = testParameters(6);
    p.kD = 2.0;
    p.kNu = 0.5;
    p.kA = 3.0;
    const auto r = problem.solve(cave.known, cave.world->bounds(), errt::ExplorationProblem::uavState(cave.start), p);
    ASSERT_EQ(r.outcome, errt::ExplorationProblem::Outcome::Selected) << r.message;
    std::size_t solved = 0;
    for (std::size_t i = 0; i < r.candidates.size(); ++i)
    {
        const auto &e = r.evaluations[i];
        if (e.state != errt::ExplorationEvaluator::State::Solved)
            continue;
        ++solved;
        const auto &states = r.candidates[i].path->getStates();
        double length = 0.0;
        for (std::size_t k = 1; k < states.size(); ++k)
        {
            const auto *a = states[k - 1]->as<ompl::base::RealVectorStateSpace::StateType>();
            const auto *b = states[k]->as<ompl::base::RealVectorStateSpace::StateType>();
            length += std::sqrt((a->values[0] - b->values[0]) * (a->values[0] - b->values[0]) +
                                (a->values[1] - b->values[1]) * (a->values[1] - b->values[1]) +
                                (a->values[2] - b->values[2]) * (a->values[2] - b->values[2]));
        }
        EXPECT_NEAR(e.length, length, 1e-9 * length) << "candidate " << i;
        EXPECT_NEAR(e.distanceCost, 2.0 * length, 1e-9 * length) << "candidate " << i;
        EXPECT_EQ(e.explorationCost, -0.5 * static_cast<double>(e.gain)) << "candidate " << i;
        EXPECT_NEAR(e.total, 2.0 * length - 0.5 * static_cast<double>(e.gain) + 3.0 * e.actuation,
                    1e-9 * std::max(1.0, std::abs(e.total)))
            << "candidate " << i;
        EXPECT_GT(e.actuation, 0.0) << "candidate " << i;
    }
    EXPECT_GE(solved, 2u);
}

TEST(ExplorationProblem, OneGoalIsPlannedAndSelected)
{
    const Cave cave(1);
    errt::ExplorationProblem problem;
    auto p = testParameters(2);
    p.nGoal = 1;
    const auto r = problem.solve(cave.known, cave.world->bounds(), errt::ExplorationProblem::uavState(cave.start), p);
    ASSERT_EQ(r.goals.size(), 1u);
    ASSERT_EQ(r.candidates.size(), 1u);
    ASSERT_EQ(r.outcome, errt::ExplorationProblem::Outcome::Selected) << r.message;
    EXPECT_EQ(r.selected, 0);
    EXPECT_EQ(r.nmpcSolves, 1u);
    EXPECT_LE((r.path.back() - r.goals[0]).norm(), p.goalRadius + 1e-9);
}

TEST(ExplorationProblem, OneProblemCalledFromAnotherThreadPlansAsOnItsFirst)
{
    // A host's thread pool: the same ExplorationProblem on another thread (one call at a time) makes a new NMPC
    // solver there (a solver stays on its thread) and plans what it plans on the first thread.
    const Cave cave(1);
    const Eigen::VectorXd state = errt::ExplorationProblem::uavState(cave.start);
    errt::ExplorationProblem problem;
    const auto params = testParameters(43, 600, 12);
    const auto first = problem.solve(cave.known, cave.world->bounds(), state, params);
    errt::ExplorationProblem::Result moved;
    std::string error;
    std::thread other([&] {
        try
        {
            moved = problem.solve(cave.known, cave.world->bounds(), state, params);
        }
        catch (const std::exception &e)
        {
            error = e.what();
        }
    });
    other.join();
    ASSERT_TRUE(error.empty()) << error;
    const auto back = problem.solve(cave.known, cave.world->bounds(), state, params);
    ASSERT_EQ(first.outcome, errt::ExplorationProblem::Outcome::Selected) << first.message;
    const errt::ExplorationProblem::Result *results[] = {&moved, &back};
    for (const errt::ExplorationProblem::Result *r : results)
    {
        EXPECT_EQ(r->selected, first.selected);
        EXPECT_EQ(r->path, first.path);
        EXPECT_EQ(r->nmpcSolves, first.nmpcSolves);
        ASSERT_EQ(r->evaluations.size(), first.evaluations.size());
        for (std::size_t i = 0; i < first.evaluations.size(); ++i)
            EXPECT_TRUE(r->evaluations[i].actuation == first.evaluations[i].actuation ||
                        (std::isnan(r->evaluations[i].actuation) && std::isnan(first.evaluations[i].actuation)))
                << "candidate " << i;
    }
}

TEST(ExplorationProblem, ConcurrentCallsPlanAsCallsOneAfterTheOther)
{
    // Every random choice flows from the call's seed (no process-wide RNG state): two calls in two threads give
    // the plans the same calls give one after the other.
    const Cave cave(1);
    const Eigen::VectorXd state = errt::ExplorationProblem::uavState(cave.start);
    const auto plan = [&](std::uint64_t seed) {
        errt::ExplorationProblem problem;  // one per thread
        return problem.solve(cave.known, cave.world->bounds(), state, testParameters(seed, 600, 12));
    };
    const std::array<std::uint64_t, 2> seeds{{41, 42}};
    std::array<errt::ExplorationProblem::Result, 2> alone, together;
    for (std::size_t i = 0; i < 2; ++i)
        alone[i] = plan(seeds[i]);
    std::thread other([&] { together[1] = plan(seeds[1]); });
    together[0] = plan(seeds[0]);
    other.join();
    for (std::size_t i = 0; i < 2; ++i)
    {
        ASSERT_EQ(alone[i].outcome, errt::ExplorationProblem::Outcome::Selected) << alone[i].message;
        EXPECT_EQ(together[i].selected, alone[i].selected) << "seed " << seeds[i];
        EXPECT_EQ(together[i].path, alone[i].path) << "seed " << seeds[i];
        EXPECT_EQ(together[i].goals, alone[i].goals) << "seed " << seeds[i];
    }
    EXPECT_NE(alone[0].path, alone[1].path);  // the two seeds plan differently
}

TEST(ExplorationProblem, ShippedMapIsThePaperCave)
{
    // tests/data/cave1_known30.bt (used by the `errt plan` tests) is exactly this map; set
    // ERRT_WRITE_TEST_DATA=1 to rewrite it.
    const Cave cave(1);
    std::shared_ptr<octomap::OcTree> known = cave.world->partiallyKnown(0.3);
    std::stringstream bytes;
    ASSERT_TRUE(known->writeBinary(bytes));
    const std::string file = std::string(ERRT_TEST_DATA_DIR) + "/cave1_known30.bt";
    if (std::getenv("ERRT_WRITE_TEST_DATA") != nullptr)
        std::ofstream(file, std::ios::binary) << bytes.str();
    std::ifstream in(file, std::ios::binary);
    ASSERT_TRUE(in) << file;
    const std::string shipped((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(shipped, bytes.str());
    EXPECT_EQ(cave.start, Eigen::Vector3d(10.5, 17.5, 1.5));
}

TEST(ExplorationProblem, OneIterationStillReportsEveryGoal)
{
    const Cave cave(1);
    errt::ExplorationProblem problem;
    auto p = testParameters(1);
    p.iter = 1;
    const auto r = problem.solve(cave.known, cave.world->bounds(), errt::ExplorationProblem::uavState(cave.start), p);
    ASSERT_FALSE(r.goals.empty());
    EXPECT_EQ(r.candidates.size(), r.goals.size());
    EXPECT_EQ(r.evaluations.size(), r.goals.size());
    // One iteration reaches no goal of the cave (the nearest is several metres away): a distinct outcome, with
    // every goal reported as not reached.
    EXPECT_EQ(r.outcome, errt::ExplorationProblem::Outcome::NoCandidate) << r.message;
    EXPECT_NE(r.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(r.selected, -1);
    EXPECT_TRUE(r.path.empty());
    EXPECT_EQ(r.nmpcSolves, 0u);
    for (std::size_t i = 0; i < r.candidates.size(); ++i)
    {
        EXPECT_FALSE(r.candidates[i].reached) << "candidate " << i;
        EXPECT_EQ(r.evaluations[i].state, errt::ExplorationEvaluator::State::NotReached) << "candidate " << i;
    }
}

namespace
{
    /**
     * A hand-built 24 x 8 x 4 m map at 1 m: known free space for x < 12 with a wall at x = 6 (a 2 m gap at
     * y >= 6), a small unknown pocket near the start (x in [2, 4), y in [6, 8), z in [1, 3)) and everything at
     * x >= 12 unknown. Short paths see the pocket, longer ones the large unknown half.
     */
    std::shared_ptr<const octomap::OcTree> handBuiltMap()
    {
        auto tree = errt::test::makeTree(1.0);
        errt::test::fillBox(*tree, {0, 0, 0}, {12, 8, 4}, false);
        errt::test::fillBox(*tree, {6, 0, 0}, {7, 6, 4}, true);
        for (int x = 2; x < 4; ++x)
            for (int y = 6; y < 8; ++y)
                for (int z = 1; z < 3; ++z)
                    tree->deleteNode(tree->coordToKey(x + 0.5, y + 0.5, z + 0.5));
        return tree;
    }

    errt::Bounds handBuiltBounds()
    {
        errt::Bounds b;
        b.min = Eigen::Vector3d::Zero();
        b.max = Eigen::Vector3d(24, 8, 4);
        return b;
    }
}  // namespace

TEST(ExplorationProblem, OnAHandBuiltMapTheWeightsDecideAsStated)
{
    const auto tree = handBuiltMap();
    const errt::Bounds bounds = handBuiltBounds();
    const auto x0 = errt::ExplorationProblem::uavState(Eigen::Vector3d(1.5, 1.5, 1.5));
    errt::ExplorationProblem problem;
    const auto plan = [&](double kD, double kNu, double kA, bool pruning) {
        auto p = testParameters(3, 1000, 20);
        p.kD = kD;
        p.kNu = kNu;
        p.kA = kA;
        p.pruning = pruning;
        auto r = problem.solve(tree, bounds, x0, p);
        EXPECT_EQ(r.outcome, errt::ExplorationProblem::Outcome::Selected) << r.message;
        return r;
    };
    const auto eligible = [](const errt::ExplorationProblem::Result &r, std::size_t i) {
        return r.candidates[i].reached && r.candidates[i].path && r.evaluations[i].gain > 0;
    };

    // K_nu = K_a = 0: the shortest candidate that sees unknown space wins (by brute force over the candidates).
    const auto shortest = plan(1.0, 0.0, 0.0, true);
    ASSERT_GE(shortest.selected, 0);
    for (std::size_t i = 0; i < shortest.candidates.size(); ++i)
    {
        if (eligible(shortest, i))
        {
            EXPECT_GE(shortest.candidates[i].length,
                      shortest.candidates[static_cast<std::size_t>(shortest.selected)].length)
                << "candidate " << i;
        }
    }

    // A large K_nu: the highest-gain candidate wins.
    const auto gainy = plan(1.0, 1e6, 1.0, true);
    ASSERT_GE(gainy.selected, 0);
    std::size_t most = 0;
    for (std::size_t i = 0; i < gainy.candidates.size(); ++i)
        if (eligible(gainy, i))
            most = std::max(most, gainy.evaluations[i].gain);
    EXPECT_EQ(gainy.evaluations[static_cast<std::size_t>(gainy.selected)].gain, most);
    // The two weightings pick different paths on this map: the pocket is near, the large unknown half far.
    EXPECT_NE(shortest.evaluations[static_cast<std::size_t>(shortest.selected)].gain, most);

    // Default weights: full evaluation solves every eligible candidate; the selection is the least total (brute
    // force over the evaluations), and pruning selects the same candidate with the same total.
    const auto full = plan(1.0, 1.0, 1.0, false);
    ASSERT_GE(full.selected, 0);
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < full.candidates.size(); ++i)
        if (eligible(full, i))
        {
            ASSERT_TRUE(std::isfinite(full.evaluations[i].total)) << "candidate " << i;
            EXPECT_DOUBLE_EQ(full.evaluations[i].total, full.evaluations[i].lowerBound + full.evaluations[i].actuation);
            least = std::min(least, full.evaluations[i].total);
        }
    EXPECT_EQ(full.evaluations[static_cast<std::size_t>(full.selected)].total, least);
    const auto pruned = plan(1.0, 1.0, 1.0, true);
    EXPECT_EQ(pruned.selected, full.selected);
    EXPECT_EQ(pruned.evaluations[static_cast<std::size_t>(pruned.selected)].total, least);
    EXPECT_LT(pruned.nmpcSolves, full.nmpcSolves) << "pruning skipped no solve: the comparison above tests nothing";
}
