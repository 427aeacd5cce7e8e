#pragma once

#include <errt/mission/MissionLog.h>
#include <errt/mission/MissionOptions.h>
#include <errt/mission/MissionSummary.h>
#include <errt/world/World.h>

#include <functional>
#include <memory>
#include <string>

namespace errt
{
    class DiscoverableSpace;
    class DiscoverySimulator;

    /**
     * @brief An exploration mission in simulation (the paper's Section IV): plan with ERRT from the vehicle's
     * measured state on what is known, follow the selected path with the reference-tracking controller while the
     * simulated lidar discovers the ground truth, replan, until nothing is left to explore or the time runs out.
     *
     * - Known map: unknown except initialKnownRadius around the start, then DiscoverySimulator scans from the true
     *   position every sensorPeriod with range r_s + discoveryMargin.
     * - Vehicle: VehicleSimulator (UAV model, RK4, localisation noise) driven by PathFollower at controlPeriod.
     * - Replanning: at the end of each path, and in flight as soon as the path left is shorter than
     *   replanDistance (a failed in-flight plan keeps the current path). A plan that selects nothing is retried
     *   with a new seed and twice the iterations (up to 32x) and goals from the whole map; after maxFailedPlans
     * failures in a row the mission is Stalled. Goal sampling looks near the vehicle first and falls back to the whole
     * known map.
     * - Planning takes no simulated time: the vehicle is frozen while the planner runs, and the call's time is
     *   charged to the mission clock (see MissionOptions::planningCharge).
     * - Ends Complete when the planner reports that no candidate goal exists anywhere, TimeLimit, Collision at the
     *   first contact, Stalled, Stopped when the caller asks for it (run()'s stop request), or Error when
     *   something threw (what the mission has is kept). The planner never makes the mission hang: every call is
     *   bounded by its iterations, and the loop by the time limit.
     *
     * Deterministic: the same world, options and seed give the same trajectory, log and summary (apart from the
     * measured wall-clock figures; with a fixed planningCharge every mission time is reproducible too).
     */
    class ExplorationMission
    {
    public:
        /**
         * @brief Called after every planning call with the log so far and the summary so far: every count and figure
         * up to that call. The outcome and its message describe the end: while the mission runs the message is empty
         * and the outcome is MissionSummary's default (Stalled), except in the callback of the call that ends the
         * mission as Complete or Stalled, where both are set already (TimeLimit, Collision and Stopped are set
         * after the last callback).
         */
        using Progress = std::function<void(const MissionLog &, const MissionSummary &)>;
        /**
         * @brief Asked between control steps and between planning calls: true ends the mission as Stopped, with
         * its log and summary up to that moment (e.g. a command line's Ctrl-C).
         */
        using StopRequest = std::function<bool()>;

        /**
         * @brief A mission in @p world with @p options.
         * @throws errt::Exception for invalid options (the message names the option), no start (neither
         * options.start nor world.start()), or a start outside the world or where the robot does not fit.
         */
        ExplorationMission(const World &world, const MissionOptions &options);
        /**
         * @brief Empty when the constructor accepts @p world and @p options, else its message: the checks of the
         * constructor without computing the discoverable set (cheap: the robot's fit at the start is tested on a
         * map of the box around it; e.g. for a sweep before its first mission). Does not throw.
         */
        static std::string check(const World &world, const MissionOptions &options);
        ~ExplorationMission();

        /**
         * @brief Run the mission to its end; @p progress (optional) is called after every planning call, and
         * @p stopRequested (optional) before every control step and planning call. A stop takes effect once the
         * planning call under way (if any) has returned. An exception (std::exception) from a planning call, the
         * simulation or @p progress ends the mission as MissionSummary::Outcome::Error, with its message and when it
         * came; the log and summary up to then are kept, as for a stop (run() does not rethrow it).
         */
        MissionSummary run(const Progress &progress = {}, const StopRequest &stopRequested = {});

        /** @brief The world. */
        const World &world() const { return world_; }
        /** @brief The options. */
        const MissionOptions &options() const { return options_; }
        /** @brief The start position. */
        const Eigen::Vector3d &start() const { return start_; }
        /** @brief The log of the last run(). */
        const MissionLog &log() const { return log_; }
        /** @brief The discoverable voxels of this world from this start (coverage's denominator). */
        const DiscoverableSpace &discoverable() const { return *discoverable_; }
        /**
         * @brief The discovery simulator: nothing known before the first run(), its knownMap() is the final map
         * after it. A second run() starts from a new simulator (references taken before it are then invalid).
         */
        const DiscoverySimulator &discovery() const { return *discovery_; }

    private:
        World world_;
        MissionOptions options_;
        Eigen::Vector3d start_;
        std::shared_ptr<const DiscoverableSpace> discoverable_;
        std::unique_ptr<DiscoverySimulator> discovery_;
        MissionLog log_;
        bool ran_{false};  ///< run() was called (its next call starts from a fresh discovery simulator)
    };
}  // namespace errt
