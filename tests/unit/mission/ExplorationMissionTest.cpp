#include <errt/Exception.h>
#include <errt/mission/DiscoverableSpace.h>
#include <errt/mission/DiscoverySimulator.h>
#include <errt/mission/ExplorationMission.h>
#include <errt/world/VoxelGrid.h>
#include <errt/world/World.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
    /** Two 4 x 4 x 2 m rooms joined by a 1 m door, inside solid rock: 12 x 6 x 4 voxels of 1 m. */
    errt::World twoRooms()
    {
        errt::VoxelGrid grid(Eigen::Vector3d::Zero(), 1.0, Eigen::Vector3i(12, 6, 4), errt::VoxelState::Occupied);
        const auto carve = [&](int x0, int x1, int y0, int y1, int z0, int z1) {
            for (int z = z0; z <= z1; ++z)
                for (int y = y0; y <= y1; ++y)
                    for (int x = x0; x <= x1; ++x)
                        grid.setState(Eigen::Vector3i(x, y, z), errt::VoxelState::Free);
        };
        carve(1, 4, 1, 4, 1, 2);   // room A
        carve(5, 6, 2, 2, 1, 1);   // door (1 x 1 m)
        carve(7, 10, 1, 4, 1, 2);  // room B
        return errt::World::fromGrid(grid, Eigen::Vector3d(2.5, 2.5, 1.5), "two rooms");
    }

    errt::MissionOptions fastOptions()
    {
        errt::MissionOptions o;
        o.planner.nGoal = 10;
        o.planner.iter = 400;
        o.planner.nP = 20;
        o.planningCharge = 0.1;  // reproducible mission clock
        o.timeLimit = 600.0;
        return o;
    }

    /** @p part, a mission cut short after @p plans plans, is @p whole up to there (trajectory, plan times). */
    void expectTheSameMissionUpTo(const errt::ExplorationMission &part, const errt::ExplorationMission &whole,
                                  std::size_t plans, double missionTime)
    {
        const auto &a = part.log().trajectory, &b = whole.log().trajectory;
        ASSERT_GE(a.size(), 2u);
        ASSERT_LE(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i)
            ASSERT_EQ(a[i].position, b[i].position) << "trajectory sample " << i;
        ASSERT_EQ(part.log().plans.size(), plans);
        for (std::size_t i = 0; i < plans; ++i)
            EXPECT_EQ(part.log().plans[i].time, whole.log().plans[i].time);
        EXPECT_EQ(part.log().coverage.back().time, missionTime);
    }
}  // namespace

TEST(ExplorationMission, ExploresTwoRoomsCompletely)
{
    errt::ExplorationMission mission(twoRooms(), fastOptions());
    ASSERT_GT(mission.discoverable().size(), 0u);
    const errt::MissionSummary s = mission.run();
    EXPECT_EQ(s.outcome, errt::MissionSummary::Outcome::Complete) << s.message;
    EXPECT_EQ(s.collisions, 0u);
    EXPECT_DOUBLE_EQ(s.coverageFinal, 1.0);
    EXPECT_EQ(s.discoveredVoxels, s.discoverableVoxels);
    ASSERT_TRUE(std::isfinite(s.timeTo90));
    ASSERT_TRUE(std::isfinite(s.timeTo100));
    EXPECT_LE(s.timeTo90, s.timeTo100);
    EXPECT_LE(s.distanceTo90, s.distanceTo100);
    EXPECT_LE(s.timeTo100, s.missionTime);
    // Room B lies behind the door: the vehicle must have flown through it.
    bool visitedB = false;
    for (const auto &t : mission.log().trajectory)
        visitedB = visitedB || t.position.x() > 7.0;
    EXPECT_TRUE(visitedB);
    EXPECT_GT(s.distance, 4.0);
    EXPECT_NEAR(s.missionTime, s.flightTime + s.chargedPlanningTime, 1e-9);
    EXPECT_NEAR(s.chargedPlanningTime, 0.1 * static_cast<double>(s.planningCalls), 1e-9);
    EXPECT_EQ(s.planningCalls, mission.log().plans.size());
    EXPECT_LE(s.planningTimeP50, s.planningTimeP95);
    EXPECT_LE(s.planningTimeP95, s.planningTimeMax);
    // Coverage samples are in time order and never decrease.
    const auto &cov = mission.log().coverage;
    ASSERT_GE(cov.size(), 2u);
    for (std::size_t i = 1; i < cov.size(); ++i)
    {
        EXPECT_GE(cov[i].time, cov[i - 1].time);
        EXPECT_GE(cov[i].coverage, cov[i - 1].coverage);
        EXPECT_GE(cov[i].knownVoxels, cov[i - 1].knownVoxels);
    }
    // The last plan is the one that found nothing left.
    EXPECT_EQ(mission.log().plans.back().outcome, errt::ExplorationProblem::Outcome::ExplorationComplete);
}

TEST(ExplorationMission, SameSeedSameMission)
{
    const errt::World world = twoRooms();
    errt::ExplorationMission a(world, fastOptions());
    errt::ExplorationMission b(world, fastOptions());
    const errt::MissionSummary sa = a.run();
    const errt::MissionSummary sb = b.run();
    EXPECT_EQ(sa.outcome, sb.outcome);
    EXPECT_EQ(sa.planningCalls, sb.planningCalls);
    EXPECT_EQ(sa.missionTime, sb.missionTime);
    EXPECT_EQ(sa.distance, sb.distance);
    EXPECT_EQ(sa.timeTo90, sb.timeTo90);
    ASSERT_EQ(a.log().trajectory.size(), b.log().trajectory.size());
    for (std::size_t i = 0; i < a.log().trajectory.size(); ++i)
        ASSERT_EQ(a.log().trajectory[i].position, b.log().trajectory[i].position) << "sample " << i;
}

TEST(ExplorationMission, DifferentSeedsFlyDifferently)
{
    const errt::World world = twoRooms();
    errt::MissionOptions o = fastOptions();
    errt::ExplorationMission a(world, o);
    o.seed = 2;
    errt::ExplorationMission b(world, o);
    a.run();
    b.run();
    ASSERT_FALSE(a.log().trajectory.empty());
    ASSERT_FALSE(b.log().trajectory.empty());
    bool differ = a.log().trajectory.size() != b.log().trajectory.size();
    for (std::size_t i = 0; !differ && i < a.log().trajectory.size(); ++i)
        differ = a.log().trajectory[i].position != b.log().trajectory[i].position;
    EXPECT_TRUE(differ);
}

TEST(ExplorationMission, GoalSamplingFallsBackToTheWholeMap)
{
    errt::MissionOptions o = fastOptions();
    // A local box smaller than a voxel around the vehicle holds no viewpoint once the start area is seen.
    o.planner.localBoxHalfExtent = Eigen::Vector3d(0.3, 0.3, 0.3);
    errt::ExplorationMission mission(twoRooms(), o);
    const errt::MissionSummary s = mission.run();
    EXPECT_GT(s.goalFallbacks, 0u);
    EXPECT_EQ(s.outcome, errt::MissionSummary::Outcome::Complete) << s.message;
}

TEST(ExplorationMission, CompleteAtOnceWhenEverythingIsKnown)
{
    errt::MissionOptions o = fastOptions();
    o.initialKnownRadius = 50.0;
    errt::ExplorationMission mission(twoRooms(), o);
    const errt::MissionSummary s = mission.run();
    EXPECT_EQ(s.outcome, errt::MissionSummary::Outcome::Complete);
    EXPECT_EQ(s.planningCalls, 1u);
    EXPECT_EQ(s.flightTime, 0.0);
    EXPECT_EQ(s.distance, 0.0);
    EXPECT_EQ(s.failedPlans, 0u);  // the call that finds exploration complete is not a failed plan
}

TEST(ExplorationMission, TheClockStopsAtTheTimeLimitAndTheLastSampleIsNotRepeated)
{
    // A charge of 1.5 s per call: a call started 1 s before the limit is charged up to the limit, not past it.
    errt::MissionOptions o = fastOptions();
    o.planningCharge = 1.5;
    o.timeLimit = 5.0;
    errt::ExplorationMission mission(twoRooms(), o);
    const errt::MissionSummary s = mission.run();
    EXPECT_EQ(s.outcome, errt::MissionSummary::Outcome::TimeLimit);
    EXPECT_LE(s.missionTime, o.timeLimit + o.controlPeriod + 1e-9);
    EXPECT_NEAR(s.missionTime, s.flightTime + s.chargedPlanningTime, 1e-9);
    // Each call is charged 1.5 s, or what was left of the time limit when it was made (its record's time is the
    // mission time before its charge); the last one here was made less than 1.5 s before the limit.
    const auto &plans = mission.log().plans;
    ASSERT_FALSE(plans.empty());
    ASSERT_LT(o.timeLimit - plans.back().time, 1.5) << "no call was capped: the check below would not see the cap";
    double expected = 0.0;
    for (const auto &p : plans)
        expected += std::min(1.5, std::max(0.0, o.timeLimit - p.time));
    EXPECT_NEAR(s.chargedPlanningTime, expected, 1e-9);
    EXPECT_LT(s.chargedPlanningTime, 1.5 * static_cast<double>(s.planningCalls) - 1e-6);
    // And on a complete mission: no two coverage samples alike at the end.
    errt::ExplorationMission complete(twoRooms(), fastOptions());
    ASSERT_EQ(complete.run().outcome, errt::MissionSummary::Outcome::Complete);
    for (const errt::ExplorationMission *m : {&mission, &complete})
    {
        const auto &cov = m->log().coverage;
        ASSERT_GE(cov.size(), 2u);
        const auto &last = cov.back(), &before = cov[cov.size() - 2];
        EXPECT_FALSE(last.time == before.time && last.distance == before.distance) << "the last sample is repeated";
    }
}

TEST(ExplorationMission, StopsAtTheTimeLimit)
{
    errt::MissionOptions o = fastOptions();
    o.timeLimit = 4.0;
    errt::ExplorationMission mission(twoRooms(), o);
    const errt::MissionSummary s = mission.run();
    EXPECT_EQ(s.outcome, errt::MissionSummary::Outcome::TimeLimit);
    EXPECT_GE(s.missionTime, 4.0);
    EXPECT_LT(s.missionTime, 4.0 + 0.1 + o.controlPeriod + 1e-9);
    EXPECT_LT(s.coverageFinal, 1.0);
    EXPECT_TRUE(std::isnan(s.timeTo100));
}

TEST(ExplorationMission, AStopRequestEndsTheMissionWithWhatItHasSoFar)
{
    errt::ExplorationMission full(twoRooms(), fastOptions());
    const errt::MissionSummary whole = full.run();
    ASSERT_EQ(whole.outcome, errt::MissionSummary::Outcome::Complete);
    ASSERT_GT(full.log().plans.size(), 3u);

    // Stopped once the third plan is in the log: the same mission up to there.
    errt::ExplorationMission mission(twoRooms(), fastOptions());
    std::size_t asked = 0;
    const errt::MissionSummary s = mission.run({}, [&] {
        ++asked;
        return mission.log().plans.size() >= 3;
    });
    EXPECT_EQ(s.outcome, errt::MissionSummary::Outcome::Stopped);
    EXPECT_STREQ(errt::toString(s.outcome), "stopped");
    EXPECT_NE(s.message.find("stopped on request"), std::string::npos) << s.message;
    ASSERT_EQ(mission.log().plans.size(), 3u);
    EXPECT_EQ(s.planningCalls, 3u);
    EXPECT_LT(s.coverageFinal, whole.coverageFinal);
    EXPECT_LT(s.missionTime, whole.missionTime);
    EXPECT_NEAR(s.missionTime, s.flightTime + s.chargedPlanningTime, 1e-9);
    // Asked before every control step (and planning call) so far.
    EXPECT_GE(static_cast<double>(asked), s.flightTime / fastOptions().controlPeriod);
    expectTheSameMissionUpTo(mission, full, 3, s.missionTime);

    // Stopped before anything: the start's figures, no plan.
    errt::ExplorationMission at(twoRooms(), fastOptions());
    const errt::MissionSummary none = at.run({}, [] { return true; });
    EXPECT_EQ(none.outcome, errt::MissionSummary::Outcome::Stopped);
    EXPECT_EQ(none.planningCalls, 0u);
    EXPECT_EQ(none.missionTime, 0.0);
    EXPECT_GT(none.coverageFinal, 0.0);  // what the start sees
    EXPECT_EQ(at.log().coverage.size(), 1u);
    EXPECT_EQ(at.log().trajectory.size(), 1u);
}

TEST(ExplorationMission, TheProgressCallbackSeesEveryFigureSoFar)
{
    // Each callback's summary holds the figures up to that call (flight time, known voxels, charged time and the
    // call times were those of the start until the end: 0).
    errt::ExplorationMission mission(twoRooms(), fastOptions());
    std::vector<errt::MissionSummary> seen;
    const errt::MissionSummary end =
        mission.run([&](const errt::MissionLog &, const errt::MissionSummary &now) { seen.push_back(now); });
    ASSERT_EQ(end.outcome, errt::MissionSummary::Outcome::Complete) << end.message;
    ASSERT_EQ(seen.size(), end.planningCalls);
    ASSERT_GE(seen.size(), 3u);
    for (std::size_t k = 0; k < seen.size(); ++k)
    {
        const errt::MissionSummary &now = seen[k];
        SCOPED_TRACE("call " + std::to_string(k + 1));
        EXPECT_EQ(now.planningCalls, k + 1);
        EXPECT_GT(now.knownVoxels, 0u);
        EXPECT_GT(now.discoveredVoxels, 0u);
        EXPECT_NEAR(now.chargedPlanningTime, 0.1 * static_cast<double>(k + 1), 1e-9);
        EXPECT_NEAR(now.missionTime, now.flightTime + now.chargedPlanningTime, 1e-9);
        EXPECT_GT(now.planningTimeMax, 0.0);
        EXPECT_LE(now.planningTimeP50, now.planningTimeMax);
        if (k > 0)
        {
            EXPECT_GE(now.flightTime, seen[k - 1].flightTime);
            EXPECT_GE(now.knownVoxels, seen[k - 1].knownVoxels);
        }
    }
    EXPECT_GT(seen[1].flightTime, 0.0);  // the first path was flown before the second call
    // The last call finds nothing left: its figures are the end's.
    EXPECT_EQ(seen.back().knownVoxels, end.knownVoxels);
    EXPECT_EQ(seen.back().flightTime, end.flightTime);
    EXPECT_EQ(seen.back().planningTimeMax, end.planningTimeMax);
}

TEST(ExplorationMission, AnExceptionEndsTheMissionAsAnErrorWithWhatItHasSoFar)
{
    errt::ExplorationMission full(twoRooms(), fastOptions());
    const errt::MissionSummary whole = full.run();
    ASSERT_EQ(whole.outcome, errt::MissionSummary::Outcome::Complete);
    ASSERT_GT(full.log().plans.size(), 3u);

    // The progress callback throws after the third plan: run() returns, the mission up to there is kept.
    errt::ExplorationMission mission(twoRooms(), fastOptions());
    errt::MissionSummary s;
    ASSERT_NO_THROW(s = mission.run([](const errt::MissionLog &log, const errt::MissionSummary &) {
        if (log.plans.size() == 3)
            throw std::runtime_error("disk full");
    }));
    EXPECT_EQ(s.outcome, errt::MissionSummary::Outcome::Error);
    EXPECT_STREQ(errt::toString(s.outcome), "error");
    EXPECT_NE(s.message.find("the progress callback threw after planning call 3 at "), std::string::npos) << s.message;
    EXPECT_NE(s.message.find("disk full"), std::string::npos) << s.message;
    ASSERT_EQ(mission.log().plans.size(), 3u);
    EXPECT_EQ(s.planningCalls, 3u);
    EXPECT_LT(s.coverageFinal, whole.coverageFinal);
    EXPECT_GT(s.coverageFinal, 0.0);
    EXPECT_NEAR(s.missionTime, s.flightTime + s.chargedPlanningTime, 1e-9);
    EXPECT_GT(s.planningTimeMax, 0.0);  // the figures are those of a finished mission
    EXPECT_LE(s.planningTimeP50, s.planningTimeMax);
    expectTheSameMissionUpTo(mission, full, 3, s.missionTime);
    EXPECT_EQ(mission.discovery().knownCount(), s.knownVoxels);

    // The next run starts afresh and ends as the whole mission does.
    const errt::MissionSummary again = mission.run();
    EXPECT_EQ(again.outcome, errt::MissionSummary::Outcome::Complete);
    EXPECT_EQ(mission.log().plans.size(), full.log().plans.size());
}

TEST(ExplorationMission, TheDiscoveryIsThereBeforeTheFirstRun)
{
    // discovery() dereferenced a null pointer before run().
    const errt::World world = twoRooms();
    errt::ExplorationMission mission(world, fastOptions());
    const errt::DiscoverySimulator &before = mission.discovery();
    EXPECT_EQ(before.knownCount(), 0u);
    EXPECT_EQ(before.coverage(), 0.0);
    const errt::MissionSummary first = mission.run();
    EXPECT_GT(before.knownCount(), 0u);  // the same simulator: the reference stays valid through the first run
    EXPECT_EQ(before.coverage(), first.coverageFinal);
    // A second run starts from nothing known again and flies the same mission.
    const errt::MissionSummary second = mission.run();
    EXPECT_EQ(second.coverageFinal, first.coverageFinal);
    EXPECT_EQ(second.distance, first.distance);
    EXPECT_EQ(second.flightTime, first.flightTime);
}

TEST(ExplorationMission, BadInputIsAClearError)
{
    const errt::World world = twoRooms();
    errt::MissionOptions o = fastOptions();
    o.start = Eigen::Vector3d(0.5, 0.5, 0.5);  // in the rock
    EXPECT_THROW(errt::ExplorationMission(world, o), errt::Exception);
    // check() gives the constructor's message without building anything.
    EXPECT_NE(errt::ExplorationMission::check(world, o).find("at the start (0.5, 0.5, 0.5) is not free"),
              std::string::npos)
        << errt::ExplorationMission::check(world, o);
    EXPECT_EQ(errt::ExplorationMission::check(world, fastOptions()), "");
    o.start = Eigen::Vector3d(40.0, 2.5, 1.5);  // outside the world
    try
    {
        errt::ExplorationMission mission(world, o);
        FAIL() << "no exception";
    }
    catch (const errt::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("outside"), std::string::npos) << e.what();
    }
    o = fastOptions();
    o.timeLimit = 0.0;
    try
    {
        errt::ExplorationMission mission(world, o);
        FAIL() << "no exception";
    }
    catch (const errt::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("time_limit"), std::string::npos) << e.what();
    }
    o = fastOptions();
    o.planner.iter = 0;
    EXPECT_THROW(errt::ExplorationMission(world, o), errt::Exception);
    o = fastOptions();
    o.vehicle.bodyRadius = 0.45;  // larger than the planner's robot
    EXPECT_THROW(errt::ExplorationMission(world, o), errt::Exception);
}

TEST(ExplorationMission, InFlightPlansThatTurnTooFastAreNotTaken)
{
    // Replanning 3 m before the end of each path makes most plans in-flight ones.
    errt::MissionOptions o = fastOptions();
    o.replanDistance = 3.0;
    o.maxInFlightTurn = 3.14159265358979323846;  // only the lateral-speed rule
    o.maxInFlightLateralSpeed = 1e-6;            // any turn at speed is too fast
    errt::ExplorationMission strict(twoRooms(), o);
    const errt::MissionSummary a = strict.run();
    std::size_t inFlight = 0, rejected = 0;
    for (const auto &p : strict.log().plans)
    {
        inFlight += p.inFlight ? 1 : 0;
        rejected += p.rejectedTurn ? 1 : 0;
        EXPECT_TRUE(!p.rejectedTurn || p.inFlight);  // a plan from hover is always taken
    }
    EXPECT_GT(inFlight, 0u);
    EXPECT_GT(rejected, 0u);
    EXPECT_EQ(a.rejectedTurns, rejected);
    EXPECT_EQ(a.outcome, errt::MissionSummary::Outcome::Complete) << a.message;

    o.maxInFlightLateralSpeed = 100.0;  // nothing is too fast
    errt::ExplorationMission lenient(twoRooms(), o);
    const errt::MissionSummary b = lenient.run();
    EXPECT_EQ(b.rejectedTurns, 0u);
    EXPECT_EQ(b.outcome, errt::MissionSummary::Outcome::Complete) << b.message;

    o.maxInFlightLateralSpeed = 0.0;
    EXPECT_THROW(errt::ExplorationMission(twoRooms(), o), errt::Exception);
    o.maxInFlightLateralSpeed = std::nan("");
    EXPECT_THROW(errt::ExplorationMission(twoRooms(), o), errt::Exception);
}

/** The baselines fly the same missions: each explores the two rooms completely. */
class BaselineMission : public ::testing::TestWithParam<errt::ExplorationPlanner>
{
};

TEST_P(BaselineMission, ExploresTwoRoomsCompletely)
{
    errt::MissionOptions o = fastOptions();
    o.planner.planner = GetParam();
    errt::ExplorationMission mission(twoRooms(), o);
    const errt::MissionSummary s = mission.run();
    EXPECT_EQ(s.outcome, errt::MissionSummary::Outcome::Complete) << s.message;
    EXPECT_EQ(s.collisions, 0u);
    EXPECT_DOUBLE_EQ(s.coverageFinal, 1.0);
    bool visitedB = false;
    for (const auto &t : mission.log().trajectory)
        visitedB = visitedB || t.position.x() > 7.0;
    EXPECT_TRUE(visitedB);
}

INSTANTIATE_TEST_SUITE_P(Planners, BaselineMission,
                         ::testing::Values(errt::ExplorationPlanner::NBVP, errt::ExplorationPlanner::Frontier),
                         [](const auto &info) { return std::string(errt::toString(info.param)); });
