#pragma once

#include <errt/planners/ExplorationProblem.h>

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace errt
{
    /**
     * @brief What happened during an ExplorationMission: coverage over time, the flown trajectory, every planning
     * call, and the candidate paths of the last successful call (for pictures).
     *
     * Times are mission time (flight plus charged planning time) unless the field says otherwise.
     */
    class MissionLog
    {
    public:
        /** @brief One coverage sample. */
        struct CoverageSample
        {
            double time{0.0};            ///< mission time [s]
            double distance{0.0};        ///< distance flown [m]
            double coverage{0.0};        ///< discovered fraction of the discoverable voxels
            std::size_t knownVoxels{0};  ///< voxels of the world known so far
        };

        /** @brief One trajectory sample (true state). */
        struct TrajectorySample
        {
            double time{0.0};                                   ///< mission time [s]
            double flightTime{0.0};                             ///< flight time [s]
            Eigen::Vector3d position{Eigen::Vector3d::Zero()};  ///< true position
            Eigen::Vector3d velocity{Eigen::Vector3d::Zero()};  ///< true velocity
            Eigen::Vector3d input{Eigen::Vector3d::Zero()};     ///< applied input [T, phi_ref, theta_ref]
        };

        /** @brief One planning call. */
        struct PlanRecord
        {
            double time{0.0};      ///< mission time at the call [s]
            bool inFlight{false};  ///< replanned while flying (the path was not finished)
            ExplorationProblem::Outcome outcome{ExplorationProblem::Outcome::NoCandidate};  ///< the call's outcome
            ExplorationProblem::StageTimes times;  ///< wall-clock stage times [s]
            std::size_t goals{0};                  ///< candidate goals generated
            std::size_t reached{0};                ///< candidates whose goal the tree reached
            bool goalFallback{false};              ///< goal sampling fell back to the whole map
            bool rejectedTurn{false};              ///< in flight: selected, but not taken (turns too sharply)
            unsigned int iterations{0};            ///< tree iterations used
            double selectedLength{0.0};            ///< length of the selected path [m] (0 unless selected)
            std::size_t selectedGain{0};           ///< nu of the selected path
            double coverage{0.0};                  ///< coverage when the call was made
        };

        /** @brief Candidate paths of one call: every reached candidate's points and the selected index. */
        struct CandidateSet
        {
            double time{0.0};                                 ///< mission time of the call [s]
            std::vector<std::vector<Eigen::Vector3d>> paths;  ///< reached candidates' paths
            int selected{-1};                                 ///< index into paths, or -1
        };

        /** @brief Coverage samples in time order. */
        std::vector<CoverageSample> coverage;
        /** @brief Trajectory samples in time order. */
        std::vector<TrajectorySample> trajectory;
        /** @brief Planning calls in order. */
        std::vector<PlanRecord> plans;
        /** @brief Candidates of the last call that selected a path. */
        CandidateSet lastCandidates;
    };
}  // namespace errt
