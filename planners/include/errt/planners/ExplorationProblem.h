#pragma once

#include <errt/exploration/GoalGenerator.h>
#include <errt/map/Bounds.h>
#include <errt/nmpc/NmpcSolver.h>
#include <errt/planners/Candidate.h>
#include <errt/planners/ExplorationEvaluator.h>
#include <errt/planners/ExplorationParameters.h>

#include <ompl/base/PlannerStatus.h>
#include <ompl/base/PlannerTerminationCondition.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace octomap
{
    class OcTree;
}

namespace ompl::geometric
{
    class SimpleSetup;
}

namespace errt
{
    class ExplorationObjective;
    class MultiGoalRegion;
    class PlanningMap;
    class SensorVisibility;

    /**
     * @brief One exploration planning call (paper, Algorithm 3) from a known map, the robot's measured state and
     * the paper's Table I parameters.
     *
     * solve() builds, for that call only (every parameter may change from one call to the next, paper
     * Section III-C-5): a RealVectorStateSpace(3) over the bounds, one PlanningMap snapshot at g_res (unknown is
     * an obstacle for the robot), its OctoMapValidityChecker and VoxelMotionValidator, one LidarModel
     * (r_s, theta_s, l_s) and one SensorVisibility shared by the GoalGenerator (Algorithm 1) and the
     * InformationGain (Algorithm 2), a MultiGoalRegion of the n_goal goals, an ERRT planner of `iter` iterations
     * whose candidates are evaluated by an ExplorationEvaluator (K_d, K_nu, K_a, NMPC with Q_u and Q_du), and
     * runs it.
     *
     * Determinism: every random choice of a call flows from its seed and none from process-wide state: the space's
     * state samplers are seeded with it, the planners through setLocalSeed() (ERRT, SeededRRTstar) or their own seed
     * (NBVPlanner), the goals through GoalGenerator's seed. So the same inputs and seed give a bit-identical plan,
     * also while other threads plan with other ExplorationProblem objects. One exception, by design: with
     * Planner::NBVP a call seeds its tree with the rest of the previous NBVP call's best branch (the receding
     * horizon of the NBV planner), so an NBVP call depends on the NBVP calls before it on the same object; calls
     * with the other planners neither use nor change that history; resetHistory() forgets it. The problem's objective
     * is an errt::ExplorationObjective with the same weights (the tree runs on K_d times the length; the reported
     * solution carries the evaluator's total, which equals the objective's path-level total). With Planner::RRTstar,
     * OMPL's stock RRTstar grows a tree for the same iterations on the same space, checker and MultiGoalRegion; its one
     * solution path (interpolated at the same spacing) is the only reached candidate and is evaluated the same way.
     *
     * The NMPC solver is kept between calls (one Ipopt application); a call on another thread than the last makes a
     * new one there (a solver stays on its thread; the plan is the same; calls that alternate between threads pay
     * for a new Ipopt application each time). Not thread-safe: one call at a time.
     */
    class ExplorationProblem
    {
    public:
        /** @brief The tree planner (ERRT, or a baseline: RRT*, NBVP, frontier). */
        using Planner = ExplorationPlanner;

        /**
         * @brief Table I parameters (their paper names in the comments and in error messages) and practical ones;
         * see errt::ExplorationParameters. The same struct configures the ERRT planner of the call
         * (ERRT::setExplorationParameters()), so the planner's declared parameters report it.
         */
        using Parameters = ExplorationParameters;

        /** @brief How a call ended. */
        enum class Outcome
        {
            Selected,             ///< a candidate was selected (PlannerStatus::EXACT_SOLUTION)
            ExplorationComplete,  ///< no free point of the map sees unknown space (GoalGenerator::NoGoalExists)
            NoCandidate,          ///< goals exist, but none was reached, or every reached one sees nothing new,
                                  ///< does not leave the start, failed its NMPC solve or was not evaluated (the
                                  ///< termination condition); the message gives the count of each
            InvalidStart          ///< the robot is outside the bounds, in collision or in unknown space
        };

        /** @brief Wall-clock seconds of each stage. */
        struct StageTimes
        {
            double goals{0.0};    ///< map snapshot, visibility index and goal generation
            double tree{0.0};     ///< tree growth
            double improve{0.0};  ///< candidate extraction and trajectory improvement
            double gain{0.0};     ///< information gain
            double nmpc{0.0};     ///< NMPC solves
            double select{0.0};   ///< bounds, ordering and choice
            double total{0.0};    ///< the whole solve()
        };

        /** @brief The result of solve(). */
        struct Result
        {
            Outcome outcome{Outcome::NoCandidate};  ///< see Outcome
            ompl::base::PlannerStatus status;       ///< the planner's status (INVALID_START, ...)
            /// goal generation's status; empty when it did not run (an invalid start), so that it never reads as
            /// "no goal exists" (exploration complete) for a call that generated no goals
            std::optional<GoalGenerator::Status> goalStatus;
            bool goalFallback{false};            ///< local_box: the box yielded no goal, the whole map was sampled
            std::vector<Eigen::Vector3d> goals;  ///< the goals, in MultiGoalRegion order
            std::vector<Candidate> candidates;   ///< one per goal (paths hold their space information)
            std::vector<ExplorationEvaluator::Evaluation> evaluations;  ///< one per candidate
            int selected{-1};                                           ///< index of the selected candidate, or -1
            std::vector<Eigen::Vector3d> path;  ///< the selected path's points (empty unless Selected)
            std::size_t nmpcSolves{0};          ///< NMPC solves (pruning skips the rest)
            StageTimes times;                   ///< see StageTimes
            std::string message;                ///< one line on the outcome
        };

        /** @brief A problem; the NMPC solver is created by the first solve() or buildSetup(), and again by one on
         *  another thread than the solver's. */
        ExplorationProblem();
        ~ExplorationProblem();

        /**
         * @brief Plan from @p state (the UAV's measured [p, v, phi, theta]; see uavState()) on the known map
         * @p tree inside @p bounds.
         *
         * @p ptc bounds the tree stage (with `iter`) and ERRT's improvement stage (checked between candidates; at
         * least one reached candidate is improved, the others are marked Candidate::interrupted) and the NMPC
         * stage (checked before each round of solves after the first one; the unsolved candidates that could still
         * have won are marked interrupted, and the best solved one is selected).
         * @throws errt::Exception for a null or empty tree, invalid bounds, bounds that hold no known voxel of the
         * tree, a grid of more than PlanningMap::kMaxVoxels voxels, a state of the wrong size or not finite, or
         * invalid parameters (the message names the parameter).
         */
        Result solve(std::shared_ptr<const octomap::OcTree> tree, const Bounds &bounds, const Eigen::VectorXd &state,
                     const Parameters &parameters,
                     const ompl::base::PlannerTerminationCondition &ptc = ompl::base::plannerNonTerminatingCondition());

        /**
         * @brief The OMPL objects of one call, built as solve() builds them but not solved (see buildSetup()): for
         * ompl::tools::Benchmark and for comparing planners on exactly the same problem.
         */
        struct Setup
        {
            /** @brief True when the problem was built (a valid start and at least one goal); else see @c outcome. */
            bool ready{false};
            Outcome outcome{Outcome::NoCandidate};  ///< when not ready: InvalidStart, ExplorationComplete, NoCandidate
            std::string message;                    ///< one line when not ready
            Parameters parameters;                  ///< the parameters it was built with
            Eigen::VectorXd state;                  ///< the measured state
            /** @brief Space information (RealVectorStateSpace(3), OctoMapValidityChecker, VoxelMotionValidator),
             * start, the MultiGoalRegion and the ExplorationObjective; no planner set. */
            std::shared_ptr<ompl::geometric::SimpleSetup> simpleSetup;
            std::shared_ptr<const PlanningMap> map;  ///< the snapshot at g_res
            /** @brief Lidar model (r_s, theta_s, l_s) on the snapshot (null after an invalid start). */
            std::shared_ptr<const SensorVisibility> visibility;
            std::shared_ptr<const InformationGain> gain;      ///< nu of paths (null after an invalid start)
            std::shared_ptr<MultiGoalRegion> goalRegion;      ///< the goals (null unless ready)
            std::shared_ptr<ExplorationObjective> objective;  ///< K_d, K_nu, K_a (null unless ready)
            /** @brief The candidate evaluation solve() uses (null unless ready). */
            std::shared_ptr<ExplorationEvaluator> evaluator;
            GoalGenerator::Result goals;  ///< goal generation's result
        };

        /**
         * @brief Build, without solving, what solve() builds for the same arguments: space, snapshot, checker, motion
         * validator, sensor, goals (the same goals as solve()), objective and evaluator; the space's state sampler is
         * seeded with the seed, so a planner given the same local seed (e.g. ERRT::setLocalSeed(seed)) draws the same
         * samples for the same inputs. The evaluator and objective share this problem's NMPC solver: use one Setup at a
         * time, on the thread that built it (the solver throws on another).
         * @throws errt::Exception as solve() does.
         */
        Setup buildSetup(std::shared_ptr<const octomap::OcTree> tree, const Bounds &bounds,
                         const Eigen::VectorXd &state, const Parameters &parameters);

        /**
         * @brief Forget the rest of the last NBVP best branch, so that the next Planner::NBVP call plans as on a fresh
         * object (a new mission, or a call that must not depend on earlier ones).
         */
        void resetHistory() { nbvRemainder_.clear(); }

        /** @brief The NBVP history: the rest of the last NBVP call's best branch (empty when none). */
        const std::vector<Eigen::Vector3d> &getHistory() const { return nbvRemainder_; }

        /** @brief The UAV's measured state [p, v, roll, pitch]. */
        static Eigen::VectorXd uavState(const Eigen::Vector3d &position,
                                        const Eigen::Vector3d &velocity = Eigen::Vector3d::Zero(), double roll = 0.0,
                                        double pitch = 0.0);

    private:
        NmpcSolverPtr solver_;
        std::vector<Eigen::Vector3d> nbvRemainder_;  // Planner::NBVP: the rest of the last best branch
    };

    /** @brief "selected", "exploration_complete", "no_candidate" or "invalid_start". */
    const char *toString(ExplorationProblem::Outcome outcome);
}  // namespace errt
