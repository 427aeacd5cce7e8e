#pragma once

#include <cstddef>
#include <limits>
#include <string>

namespace errt
{
    /**
     * @brief The figures of one ExplorationMission (see docs/missions.md for the definitions).
     *
     * Mission time = flight time + charged planning time. Fields that are not reached (e.g. 90 % coverage in a
     * mission that stalled) are NaN. The planning statistics are wall-clock seconds.
     */
    struct MissionSummary
    {
        /** @brief How the mission ended. */
        enum class Outcome
        {
            Complete,   ///< the planner found no candidate goal anywhere: nothing left to explore
            TimeLimit,  ///< the time limit came first
            Collision,  ///< the vehicle touched the ground truth (a failure)
            Stalled,    ///< goals exist, but repeated plans reached none (or the start stayed invalid)
            Stopped,    ///< the caller asked the mission to stop (ExplorationMission::run's stop request)
            Error,      ///< a planning call, the simulation or the progress callback threw (message: what and when)
        };

        Outcome outcome{Outcome::Stalled};  ///< see Outcome
        std::string message;                ///< one line on the outcome
        double coverageFinal{0.0};          ///< discovered fraction of the discoverable voxels at the end
        std::size_t discoverableVoxels{0};  ///< size of the discoverable set
        std::size_t discoveredVoxels{0};    ///< discoverable voxels known at the end
        std::size_t knownVoxels{0};         ///< world voxels known at the end (discoverable or not)
        std::size_t worldVoxels{0};         ///< voxels of the world box
        double missionTime{0.0};            ///< flight + charged planning time [s]
        double flightTime{0.0};             ///< simulated flight time [s]
        double planningTime{0.0};           ///< measured planning wall-clock time, all calls [s]
        double chargedPlanningTime{0.0};    ///< planning time charged to the mission clock [s]
        double distance{0.0};               ///< distance flown [m]
        double timeTo90{std::numeric_limits<double>::quiet_NaN()};       ///< mission time at 90 % coverage [s]
        double timeTo100{std::numeric_limits<double>::quiet_NaN()};      ///< mission time at 100 % coverage [s]
        double distanceTo90{std::numeric_limits<double>::quiet_NaN()};   ///< distance at 90 % coverage [m]
        double distanceTo100{std::numeric_limits<double>::quiet_NaN()};  ///< distance at 100 % coverage [m]
        std::size_t planningCalls{0};                                    ///< planning calls
        std::size_t inFlightReplans{0};  ///< calls made while a path was still being flown
        std::size_t goalFallbacks{0};    ///< calls whose goal sampling fell back to the whole map
        std::size_t failedPlans{0};      ///< calls that selected no path (or one that was not taken); not the last
                                         ///< call, which finds exploration complete
        std::size_t rejectedTurns{0};    ///< in-flight paths not taken because they turned too sharply
        double planningTimeP50{0.0};     ///< median wall-clock time of a call [s]
        double planningTimeP95{0.0};     ///< 95th percentile [s]
        double planningTimeMax{0.0};     ///< slowest call [s]
        // Wall-clock seconds of each planner stage, summed over the calls (ExplorationProblem::StageTimes).
        double stageGoals{0.0};     ///< map snapshot, visibility index and goal generation [s]
        double stageTree{0.0};      ///< tree growth [s]
        double stageImprove{0.0};   ///< candidate extraction and trajectory improvement [s]
        double stageGain{0.0};      ///< information gain [s]
        double stageNmpc{0.0};      ///< NMPC solves [s]
        double stageSelect{0.0};    ///< bounds, ordering and choice [s]
        std::size_t collisions{0};  ///< contacts with the ground truth (0 unless Outcome::Collision)
    };

    /** @brief "complete", "time_limit", "collision", "stalled", "stopped" or "error". */
    const char *toString(MissionSummary::Outcome outcome);
}  // namespace errt
