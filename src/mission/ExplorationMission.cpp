#include <errt/mission/ExplorationMission.h>

#include "common/MessageText.h"
#include "common/OrderStatistics.h"

#include <errt/Exception.h>
#include <errt/map/PlanningMap.h>
#include <errt/map/StatePosition.h>
#include <errt/mission/DiscoverableSpace.h>
#include <errt/mission/DiscoverySimulator.h>
#include <errt/mission/PathFollower.h>
#include <errt/mission/VehicleSimulator.h>
#include <errt/nmpc/UavModel.h>
#include <errt/sensor/LidarModel.h>

#include <octomap/OcTree.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace
{
    /** Seed of the planner's call @p call (0, 1, ...) of a mission with seed @p seed:
     *  1 + ((seed mod (2^32 - 2)) * 100003 + call) mod (2^32 - 2), in [1, 2^32 - 2]. */
    std::uint64_t callSeed(std::uint64_t seed, std::size_t call)
    {
        constexpr std::uint64_t range = 0xfffffffeULL;
        return 1 + ((seed % range) * 100003ULL + call) % range;
    }

    /** Angle [rad] between @p velocity and the path's initial direction (towards its first point 0.5 m away);
     *  0 when the vehicle is almost at rest or the path is shorter than that. */
    double initialTurn(const std::vector<Eigen::Vector3d> &path, const Eigen::Vector3d &velocity)
    {
        if (velocity.norm() < 0.3 || path.size() < 2)
            return 0.0;
        for (std::size_t i = 1; i < path.size(); ++i)
        {
            const Eigen::Vector3d d = path[i] - path.front();
            if (d.norm() >= 0.5)
                return std::acos(std::clamp(d.normalized().dot(velocity.normalized()), -1.0, 1.0));
        }
        return 0.0;
    }

    double pathLength(const std::vector<Eigen::Vector3d> &path)
    {
        double length = 0.0;
        for (std::size_t i = 1; i < path.size(); ++i)
            length += (path[i] - path[i - 1]).norm();
        return length;
    }
}  // namespace

std::string errt::ExplorationMission::check(const World &world, const MissionOptions &options)
{
    const std::string error = options.validate();
    if (!error.empty())
        return error;
    if (!options.start && !world.start())
        return "ExplorationMission: no start: the world has none and MissionOptions::start is empty";
    const Eigen::Vector3d start = options.start ? *options.start : *world.start();
    if (!world.bounds().contains(start))
    {
        std::ostringstream out;
        out << "ExplorationMission: the start (" << start.transpose() << ") is outside the world";
        return out.str();
    }
    const auto &p = options.planner;
    if (p.gRes != 0.0 && PlanningMap::poolFactor(p.gRes, world.resolution()) == 0)
        return "ExplorationMission: parameter 'g_res' is " + detail::numberText(p.gRes) +
               "; it must be 0 (the world's resolution) or a positive integer multiple of the world's resolution " +
               detail::numberText(world.resolution());
    // The robot's fit at the start, as DiscoverableSpace tests it, on a map of the box around the sphere only (the
    // box is clipped to the world, whose outside is solid; the sphere stays two voxels inside its other faces).
    PlanningMap::Options mapOptions;
    mapOptions.robotRadius = p.robotRadius;
    mapOptions.unknownIsObstacle = true;
    const Eigen::Vector3d margin = Eigen::Vector3d::Constant(p.robotRadius + 2.0 * world.resolution());
    Bounds box;
    box.min = (start - margin).cwiseMax(world.bounds().min);
    box.max = (start + margin).cwiseMin(world.bounds().max);
    try
    {
        if (!PlanningMap(world.tree(), box, mapOptions).isSphereFree(start))
            return "ExplorationMission: the robot sphere of radius " + detail::numberText(p.robotRadius) +
                   " at the start " + detail::pointText(start) + " is not free in the ground truth";
    }
    catch (const Exception &e)
    {
        return std::string("ExplorationMission: ") + e.what();
    }
    return {};
}

errt::ExplorationMission::ExplorationMission(const World &world, const MissionOptions &options)
    : world_(world), options_(options)
{
    // Checked here, not at the first planning call (after the discoverable set and the output folder were made).
    const std::string error = check(world_, options_);
    if (!error.empty())
        throw Exception(error);
    start_ = options_.start ? *options_.start : *world_.start();
    const auto &p = options_.planner;
    // No ray goes further than the world's diagonal: a longer range sees nothing more, and only cost time (a
    // discovery_margin of 1000 m on a 16 m world ran for minutes).
    const double diagonal = (world_.bounds().max - world_.bounds().min).norm();
    const auto discoverySensor =
        std::make_shared<const LidarModel>(std::min(p.rS + options_.discoveryMargin, diagonal), p.thetaS, p.lS);
    discoverable_ = std::make_shared<const DiscoverableSpace>(world_, *discoverySensor, start_, p.robotRadius);
    discovery_ = std::make_unique<DiscoverySimulator>(world_, discoverySensor, discoverable_);
}

errt::ExplorationMission::~ExplorationMission() = default;

errt::MissionSummary errt::ExplorationMission::run(const Progress &progress, const StopRequest &stopRequested)
{
    using Clock = std::chrono::steady_clock;
    const auto &params = options_.planner;
    const auto model = std::make_shared<const UavModel>();
    // A fresh simulator (nothing known) for every run after the first; the first uses the constructor's, so that
    // a discovery() reference taken before it stays valid.
    if (ran_)
        discovery_ = std::make_unique<DiscoverySimulator>(world_, discovery_->sensor(), discoverable_);
    ran_ = true;
    log_ = MissionLog();

    MissionSummary summary;
    summary.discoverableVoxels = discoverable_->size();
    summary.worldVoxels = discoverable_->voxelCount();

    VehicleSimulator::Options vehicleOptions = options_.vehicle;
    vehicleOptions.seed = options_.seed;
    VehicleSimulator vehicle(model, world_, vehicleOptions, model->restState(start_));
    PathFollower follower(model, options_.follower);
    ExplorationProblem problem;

    double charged = 0.0;  // planning time charged to the mission clock
    const auto missionTime = [&] { return vehicle.time() + charged; };

    // Coverage bookkeeping: thresholds are checked after every scan.
    const auto noteCoverage = [&] {
        const double c = discovery_->coverage();
        if (std::isnan(summary.timeTo90) && c >= 0.9)
        {
            summary.timeTo90 = missionTime();
            summary.distanceTo90 = vehicle.distance();
        }
        if (std::isnan(summary.timeTo100) && summary.discoverableVoxels > 0 &&
            discovery_->discoveredCount() >= summary.discoverableVoxels)
        {
            summary.timeTo100 = missionTime();
            summary.distanceTo100 = vehicle.distance();
        }
    };
    const auto sampleCoverage = [&] {
        if (!log_.coverage.empty() && log_.coverage.back().time == missionTime() &&
            log_.coverage.back().distance == vehicle.distance())
            return;  // nothing happened since the last sample (e.g. the end right after the last plan)
        MissionLog::CoverageSample s;
        s.time = missionTime();
        s.distance = vehicle.distance();
        s.coverage = discovery_->coverage();
        s.knownVoxels = discovery_->knownCount();
        log_.coverage.push_back(s);
    };
    Eigen::Vector3d lastInput = model->hoverInput();
    const auto sampleTrajectory = [&] {
        MissionLog::TrajectorySample s;
        s.time = missionTime();
        s.flightTime = vehicle.time();
        s.position = vehicle.trueState().head<3>();
        s.velocity = vehicle.trueState().segment<3>(3);
        s.input = lastInput;
        log_.trajectory.push_back(s);
    };

    std::vector<double> callTimes;  // wall-clock seconds of each planning call
    // The summary's running figures: for the progress callback after each call, and at the end.
    const auto updateFigures = [&] {
        summary.coverageFinal = discovery_->coverage();
        summary.discoveredVoxels = discovery_->discoveredCount();
        summary.knownVoxels = discovery_->knownCount();
        summary.missionTime = missionTime();
        summary.flightTime = vehicle.time();
        summary.chargedPlanningTime = charged;
        summary.distance = vehicle.distance();
        summary.planningTimeP50 = callTimes.empty() ? 0.0 : detail::nearestRank(callTimes, 0.5);
        summary.planningTimeP95 = callTimes.empty() ? 0.0 : detail::nearestRank(callTimes, 0.95);
        summary.planningTimeMax = callTimes.empty() ? 0.0 : *std::max_element(callTimes.begin(), callTimes.end());
    };
    // What ran when an exception came (for the Error outcome's message).
    enum class Activity
    {
        Simulation,
        Planning,
        Progress
    } activity = Activity::Simulation;
    try
    {
        discovery_->revealAround(start_, options_.initialKnownRadius);
        discovery_->observe(start_);
        noteCoverage();
        sampleCoverage();
        sampleTrajectory();

        unsigned int failures = 0;
        bool flying = false;             // a path is being followed
        bool replannedInFlight = false;  // the current path already had its in-flight replan
        double pathDeadline = 0.0;       // flight time after which the current path is abandoned
        bool done = false;

        // One planning call from the measured state; returns true when a path was selected and handed to the follower.
        const auto plan = [&](bool inFlight) {
            ExplorationProblem::Parameters p = params;
            p.seed = callSeed(options_.seed, log_.plans.size());
            // Retries after failures: more iterations (up to 32x, and never past the planner's limit), new seed.
            p.iter = static_cast<unsigned int>(std::min<std::uint64_t>(
                std::uint64_t{params.iter} << std::min(failures, 5u), ExplorationProblem::Parameters::kMaxIterations));
            // Retries sample goals in the whole known map: a local box may hold goals the tree cannot reach.
            if (failures > 0)
                p.localBox = false;
            const Eigen::VectorXd state = vehicle.measuredState();
            const auto t0 = Clock::now();
            activity = Activity::Planning;
            const ExplorationProblem::Result result = problem.solve(discovery_->knownMap(), world_.bounds(), state, p);
            activity = Activity::Simulation;
            const double wall = std::chrono::duration<double>(Clock::now() - t0).count();

            MissionLog::PlanRecord record;
            record.time = missionTime();
            record.inFlight = inFlight;
            record.outcome = result.outcome;
            record.times = result.times;
            record.goals = result.goals.size();
            record.reached = static_cast<std::size_t>(std::count_if(result.candidates.begin(), result.candidates.end(),
                                                                    [](const Candidate &c) { return c.reached; }));
            record.goalFallback = result.goalFallback;
            record.iterations = p.iter;
            record.coverage = discovery_->coverage();

            callTimes.push_back(wall);
            summary.planningTime += wall;
            // The clock stops at the time limit: a call that would end after it is charged up to the limit only.
            const double charge = options_.planningCharge < 0.0 ? wall : options_.planningCharge;
            charged += std::min(charge, std::max(0.0, options_.timeLimit - missionTime()));
            ++summary.planningCalls;
            summary.inFlightReplans += inFlight ? 1 : 0;
            summary.goalFallbacks += result.goalFallback ? 1 : 0;
            summary.stageGoals += result.times.goals;
            summary.stageTree += result.times.tree;
            summary.stageImprove += result.times.improve;
            summary.stageGain += result.times.gain;
            summary.stageNmpc += result.times.nmpc;
            summary.stageSelect += result.times.select;

            bool selected = false;
            // In flight, a path that starts by turning sharply away from the current velocity, or that leaves the
            // vehicle a large velocity across its first direction, is not taken: the vehicle's momentum would carry it
            // off the new path (towards walls the planner kept only robot_radius - body_radius away). The current path
            // is kept; the next plan comes at its end.
            bool sharpTurn = false;
            if (inFlight && result.outcome == ExplorationProblem::Outcome::Selected)
            {
                const Eigen::Vector3d velocity = vehicle.trueState().segment<3>(3);
                const double turn = initialTurn(result.path, velocity);
                const double lateral = velocity.norm() * std::sin(std::min(turn, 0.5 * 3.14159265358979323846));
                sharpTurn = turn > options_.maxInFlightTurn || lateral > options_.maxInFlightLateralSpeed;
            }
            record.rejectedTurn = sharpTurn;
            if (result.outcome == ExplorationProblem::Outcome::Selected && result.path.size() >= 2 && !sharpTurn)
            {
                selected = true;
                record.selectedLength = pathLength(result.path);
                if (result.selected >= 0 && static_cast<std::size_t>(result.selected) < result.evaluations.size())
                    record.selectedGain = result.evaluations[static_cast<std::size_t>(result.selected)].gain;
                MissionLog::CandidateSet set;
                set.time = record.time;
                for (std::size_t i = 0; i < result.candidates.size(); ++i)
                {
                    const Candidate &c = result.candidates[i];
                    if (!c.reached || !c.path)
                        continue;
                    const StatePosition position(*c.path->getSpaceInformation()->getStateSpace());
                    std::vector<Eigen::Vector3d> points;
                    for (const auto *s : c.path->getStates())
                        points.push_back(position.position(s));
                    if (static_cast<int>(i) == result.selected)
                        set.selected = static_cast<int>(set.paths.size());
                    set.paths.push_back(std::move(points));
                }
                if (set.paths.empty())  // the baselines have one path and no candidates
                {
                    set.paths.push_back(result.path);
                    set.selected = 0;
                }
                log_.lastCandidates = std::move(set);
                follower.setPath(result.path);
                flying = true;
                replannedInFlight = false;
                pathDeadline =
                    vehicle.time() + options_.pathTimeoutFactor * record.selectedLength / options_.follower.speed + 5.0;
                failures = 0;
            }
            else
            {
                // The call that finds nothing left to explore is the mission's end, not a failed plan.
                summary.failedPlans += result.outcome == ExplorationProblem::Outcome::ExplorationComplete ? 0 : 1;
                summary.rejectedTurns += sharpTurn ? 1 : 0;
                if (result.outcome == ExplorationProblem::Outcome::ExplorationComplete)
                {
                    summary.outcome = MissionSummary::Outcome::Complete;
                    summary.message = "no candidate goal exists in the known map: exploration complete";
                    done = true;
                }
                else if (!inFlight && ++failures >= options_.maxFailedPlans)
                {
                    summary.outcome = MissionSummary::Outcome::Stalled;
                    std::ostringstream out;
                    out << options_.maxFailedPlans
                        << " plans in a row selected no path (last: " << toString(result.outcome) << ": "
                        << result.message << ")";
                    summary.message = out.str();
                    done = true;
                }
            }
            log_.plans.push_back(record);
            sampleCoverage();
            if (progress)
            {
                updateFigures();
                activity = Activity::Progress;
                progress(log_, summary);
                activity = Activity::Simulation;
            }
            return selected;
        };

        double nextScan = options_.sensorPeriod;
        double nextTrajectory = options_.trajectoryPeriod;
        double nextCoverage = options_.coveragePeriod;
        while (!done)
        {
            if (stopRequested && stopRequested())
            {
                summary.outcome = MissionSummary::Outcome::Stopped;
                std::ostringstream out;
                out << std::fixed << std::setprecision(1) << "stopped on request at " << missionTime()
                    << " s of mission time";
                summary.message = out.str();
                break;
            }
            if (missionTime() >= options_.timeLimit)
            {
                summary.outcome = MissionSummary::Outcome::TimeLimit;
                summary.message = "the time limit came first";
                break;
            }
            if (!flying)
            {
                plan(false);
                continue;
            }
            // Fly one control period.
            lastInput = follower.control(vehicle.measuredState(), options_.controlPeriod);
            vehicle.step(lastInput, options_.controlPeriod);
            if (vehicle.contactCount() > 0)
            {
                summary.outcome = MissionSummary::Outcome::Collision;
                summary.collisions = vehicle.contactCount();
                std::ostringstream out;
                out << "the vehicle touched the ground truth at (" << vehicle.trueState().head<3>().transpose() << ")";
                summary.message = out.str();
                sampleTrajectory();
                break;
            }
            const double t = vehicle.time();
            if (t + 1e-9 >= nextScan)
            {
                discovery_->observe(vehicle.trueState().head<3>());
                noteCoverage();
                nextScan += options_.sensorPeriod;
            }
            if (t + 1e-9 >= nextTrajectory)
            {
                sampleTrajectory();
                nextTrajectory += options_.trajectoryPeriod;
            }
            if (t + 1e-9 >= nextCoverage)
            {
                sampleCoverage();
                nextCoverage += options_.coveragePeriod;
            }
            const Eigen::VectorXd measured = vehicle.measuredState();
            if (follower.finished(measured) || t > pathDeadline)
            {
                flying = false;
                continue;
            }
            // In flight: once the path left is shorter than replanDistance, and at least half of the path is flown
            // (short paths would otherwise be replanned as soon as they start).
            if (!replannedInFlight && options_.replanDistance > 0.0 &&
                follower.remainingLength() < std::min(options_.replanDistance, 0.5 * follower.pathLength()))
            {
                replannedInFlight = true;
                plan(true);
            }
        }
    }
    catch (const std::exception &e)
    {
        // Nothing is lost: the log and the figures up to here are kept, as for a stop.
        summary.outcome = MissionSummary::Outcome::Error;
        std::ostringstream out;
        out << std::fixed << std::setprecision(1);
        if (activity == Activity::Planning)
            out << "planning call " << log_.plans.size() + 1 << " threw";
        else if (activity == Activity::Progress)
            out << "the progress callback threw after planning call " << log_.plans.size();
        else
            out << "the simulation threw";
        out << " at " << missionTime() << " s of mission time: " << e.what();
        summary.message = out.str();
    }

    updateFigures();
    sampleCoverage();
    return summary;
}
