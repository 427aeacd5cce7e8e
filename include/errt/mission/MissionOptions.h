#pragma once

#include <errt/mission/PathFollower.h>
#include <errt/mission/VehicleSimulator.h>
#include <errt/planners/ExplorationProblem.h>

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>

namespace errt
{
    /**
     * @brief Everything an ExplorationMission needs besides the world: the planner's parameters (Table I), the
     * simulated sensor, vehicle and controller, the replanning rules and the limits. Defaults reproduce the paper's
     * Section IV set-up (docs/missions.md).
     */
    struct MissionOptions
    {
        /** @brief The planner's parameters for every call; the mission sets each call's seed (see seed), and its
         *  retries after failed plans double `iter` (up to 32x) and sample goals in the whole map (ExplorationMission).
         */
        ExplorationProblem::Parameters planner{defaultPlanner()};
        /** @brief Where the mission starts; empty = the world's own start (World::start()). */
        std::optional<Eigen::Vector3d> start;
        /** @brief Discovery range = r_s + this margin [m] (the paper: 1 m; >= 0), at most the world's diagonal. */
        double discoveryMargin{1.0};
        /** @brief Radius of the area known around the start before the first scan [m] (>= 0). */
        double initialKnownRadius{1.5};
        /** @brief Mission time limit: flight plus charged planning time [s] (> 0). */
        double timeLimit{1200.0};
        /** @brief Replan in flight when the path left to fly is shorter than this [m] (>= 0; 0 = at the end). */
        double replanDistance{1.5};
        /**
         * @brief An in-flight plan whose path starts by turning more than this from the vehicle's velocity is not
         * taken [rad] (in [0, pi]; pi = no turn limit, maxInFlightLateralSpeed still applies). The current path is kept
         * and the next plan comes at its end, with the vehicle slowing down.
         */
        double maxInFlightTurn{60.0 * 3.14159265358979323846 / 180.0};
        /**
         * @brief Nor is one that asks the vehicle to lose more than this much velocity across the path's first
         * direction [m/s] (> 0): |v| sin(turn), with the turn capped at 90 degrees. The follower has to damp that
         * velocity out, and the vehicle drifts off the new path meanwhile (about 0.3 s of it at the default gains).
         */
        double maxInFlightLateralSpeed{0.8};
        /**
         * @brief Controller period [s] (in [0.001, 0.2]; longer holds make the path follower unstable, shorter ones
         * only multiply the steps).
         */
        double controlPeriod{0.05};
        /** @brief Sensor scan period [s] (> 0). */
        double sensorPeriod{0.2};
        /** @brief Trajectory sample period [s] (> 0). */
        double trajectoryPeriod{0.1};
        /** @brief Coverage sample period of flight [s] (> 0); samples are also taken after every plan. */
        double coveragePeriod{1.0};
        /**
         * @brief Planning time charged to the mission clock per call [s]: negative = the measured wall-clock time
         * of the call (default); >= 0 = this fixed figure (makes every mission time reproducible).
         */
        double planningCharge{-1.0};
        /** @brief Consecutive failed plans (no candidate, invalid start) before the mission stalls (>= 1). */
        unsigned int maxFailedPlans{8};
        /** @brief A path is abandoned (and replanned) after flying this many times its nominal duration (> 1). */
        double pathTimeoutFactor{3.0};
        /** @brief Reference-tracking controller. */
        PathFollower::Options follower;
        /** @brief Simulated vehicle (integration step, localisation noise, body radius); its seed is not used: the
         * noise is seeded with the mission's seed. */
        VehicleSimulator::Options vehicle;
        /** @brief Seed of the whole mission: call k of the planner uses a seed
         * derived from seed and k (docs/missions.md), the noise uses seed. */
        std::uint64_t seed{1};

        /** @brief The planner defaults of a mission: the paper's Table I with goals sampled near the robot first. */
        static ExplorationProblem::Parameters defaultPlanner();
        /** @brief Empty when valid, else a message naming the first bad option and its bound. */
        std::string validate() const;
    };
}  // namespace errt
