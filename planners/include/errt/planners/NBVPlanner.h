#pragma once

#include <errt/sensor/SensorVisibility.h>

#include <ompl/base/Planner.h>
#include <ompl/util/RandomNumbers.h>

#include <Eigen/Core>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace errt
{
    OMPL_CLASS_FORWARD(NBVPlanner);

    /**
     * @anchor gNBVPlanner
     * @par Short description
     * Receding-horizon next-best-view planner (NBVP): an RRT grown from the start state with a fixed extension
     * step. Each node n gets a gain g(n), the number of unknown voxels seen from it (errt::SensorVisibility: the
     * same lidar model, map snapshot and line-of-sight rule as ERRT's information gain), and a branch value
     * @code
     *   V(n) = V(parent(n)) + g(n) * exp(-lambda * c(n)),   V(root) = 0,
     * @endcode
     * with c(n) the distance from the root along the tree. The tree grows until it holds `min_nodes` nodes (the
     * root not counted) once some V(n) > `zero_gain`, or until `max_nodes` nodes when none does. The solution is
     * the branch root -> argmax V (the best branch); a receding-horizon caller executes its first edge only and
     * hands the rest (getRemainingBranch()) to setSeedBranch() for the next call, which re-inserts it before
     * sampling, as the original does.
     *
     * Outcomes (getOutcome(), with solve()'s status):
     *  - Selected (EXACT_SOLUTION): some node has V > zero_gain; the best branch is the solution path. When the
     *    termination condition fired or the sampling stalled first, the best branch found so far is returned and
     *    wasInterrupted() is true.
     *  - NoGain (INVALID_GOAL): `max_nodes` nodes were added and none has V > zero_gain: nothing to explore
     *    within reach of this tree (the original shuts down here: "No gain found").
     *  - Interrupted (TIMEOUT): the termination condition fired before any gain was found.
     *  - Stalled (ABORT): more than `failed_sample_factor * (nodes + 1)` samples were drawn (those that extended
     *    the tree count too, as the original's loop count) before any gain was found (the original flies back to
     *    its previous root here).
     *  - InvalidStart (INVALID_START): no start state, or the first one is invalid or out of bounds.
     *
     * Requirements: a RealVectorStateSpace of dimension 3 (the position; the sensor is a 360 degree lidar, so no
     * yaw is sampled), its validity checker and motion validator (as errt::ExplorationProblem builds them on a
     * PlanningMap with unknown space as obstacle), and a SensorVisibility on the same map snapshot
     * (setSensorVisibility()). The problem definition's goal, if any, is ignored (only the start is used), so the
     * planner also runs inside ompl::tools::Benchmark; its EXACT_SOLUTION means "a branch with gain", not that the
     * branch reaches that goal. Each solve() first clears the problem definition's solution paths: the one left is
     * this call's best branch (an earlier call's shorter one would otherwise rank first).
     *
     * Determinism: samples come from the planner's own ompl::RNG (seed: the `seed` parameter, by default drawn
     * from OMPL's seed sequence, so ompl::RNG::setSeed() before construction fixes it); nearest neighbours are
     * found by an exact linear scan (ties: the earliest node). The same seed, map and seed branch give the same
     * tree. The RNG is not reseeded by clear(): consecutive solves draw different samples.
     *
     * Parameters (declared, with their validation interval as range suggestion): `range` (extension step [m]),
     * `lambda`, `min_nodes`, `max_nodes`, `zero_gain`, `overshoot` [m], `failed_sample_factor`, `seed`.
     * Setting a value outside its interval through params() fails (setParam() returns false and logs the bound);
     * the C++ setters throw errt::Exception. Progress properties: "iterations INTEGER" (samples drawn),
     * "nodes INTEGER", "best gain REAL" (max V). See docs/baselines.md for the correspondence to the original.
     * @par External documentation
     * A. Bircher, M. Kamel, K. Alexis, H. Oleynikova and R. Siegwart, Receding Horizon "Next-Best-View" Planner
     * for 3D Exploration, IEEE International Conference on Robotics and Automation (ICRA), 2016.
     */
    class NBVPlanner : public ompl::base::Planner
    {
    public:
        /** @brief What the last solve() ended with (see the class description). */
        enum class Outcome
        {
            None,          ///< solve() has not run since construction or clear()
            InvalidStart,  ///< no valid start state (INVALID_START)
            Selected,      ///< a branch with value > zero_gain was found (EXACT_SOLUTION)
            NoGain,        ///< max_nodes nodes, none with value > zero_gain (INVALID_GOAL)
            Interrupted,   ///< the termination condition fired before any gain was found (TIMEOUT)
            Stalled        ///< too many failed extensions before any gain was found (ABORT)
        };

        /** @brief One tree node. */
        struct Node
        {
            Eigen::Vector3d position;  ///< the node's position
            int parent{-1};            ///< index of the parent node, -1 for the root
            double cost{0.0};          ///< c(n): distance from the root along the tree [m]
            std::size_t gain{0};       ///< g(n): unknown voxels seen from the node (0 for the root)
            double value{0.0};         ///< V(n): the branch value root -> n
        };

        /**
         * @brief The planner on @p si with node gains from @p visibility (may be set later with
         * setSensorVisibility()).
         */
        explicit NBVPlanner(const ompl::base::SpaceInformationPtr &si,
                            std::shared_ptr<const SensorVisibility> visibility = nullptr);

        ~NBVPlanner() override;

        using ompl::base::Planner::solve;

        /**
         * @brief Grow the tree from the start state (see the class description) and publish the best branch.
         * @throws errt::Exception when no sensor visibility or no problem definition is set.
         */
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;

        /** @brief Drop the tree and the results (keeps the seed branch, the parameters and the RNG state). */
        void clear() override;

        /**
         * @brief Check the state space (RealVectorStateSpace of dimension 3).
         * @throws errt::Exception for any other space.
         */
        void setup() override;

        /** @brief The tree: vertices with their positions, edges weighted by length; the root is a start vertex. */
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** @brief Where node gains come from. @throws errt::Exception if @p visibility is null. */
        void setSensorVisibility(std::shared_ptr<const SensorVisibility> visibility);
        /** @brief Where node gains come from (null until set). */
        const std::shared_ptr<const SensorVisibility> &getSensorVisibility() const { return visibility_; }

        /**
         * @brief Points to re-insert, in this order, right after the root at the next solve() (each attached to
         * its nearest node, stepped by `range`, checked and given a fresh gain; they count as nodes). Kept until
         * replaced; pass an empty vector to drop it. @throws errt::Exception if a point is not finite.
         */
        void setSeedBranch(std::vector<Eigen::Vector3d> branch);
        /** @brief The seed branch. */
        const std::vector<Eigen::Vector3d> &getSeedBranch() const { return seed_; }

        /** @brief Extension step [m] (the original's `extension_range`). @throws errt::Exception outside [0.01, 100].
         */
        void setRange(double range);
        /** @brief Extension step [m]. */
        double getRange() const { return range_; }

        /** @brief Degressive coefficient lambda [1/m]. @throws errt::Exception outside [0, 100]. */
        void setLambda(double lambda);
        /** @brief Degressive coefficient lambda [1/m]. */
        double getLambda() const { return lambda_; }

        /** @brief N: nodes to grow once gain is found (`initial_iterations`). @throws errt::Exception outside
         * [1, 1000000]. */
        void setMinNodes(unsigned int nodes);
        /** @brief N. */
        unsigned int getMinNodes() const { return minNodes_; }

        /** @brief N_tot: nodes after which "no gain" is reported (`cuttoff_iterations`). @throws errt::Exception
         * outside [1, 1000000]. */
        void setMaxNodes(unsigned int nodes);
        /** @brief N_tot. */
        unsigned int getMaxNodes() const { return maxNodes_; }

        /** @brief Branch value that counts as gain (`gain/zero`). @throws errt::Exception outside [0, 1e12]. */
        void setZeroGain(double zeroGain);
        /** @brief Branch value that counts as gain. */
        double getZeroGain() const { return zeroGain_; }

        /**
         * @brief Extra length [m] beyond each new node that must also be collision-free (`bbx/overshoot`).
         * @throws errt::Exception outside [0, 100].
         */
        void setOvershoot(double overshoot);
        /** @brief Overshoot [m]. */
        double getOvershoot() const { return overshoot_; }

        /**
         * @brief Failed samples allowed per node before Stalled (the original's hard-coded 1000).
         * @throws errt::Exception outside [1, 1000000].
         */
        void setFailedSampleFactor(unsigned int factor);
        /** @brief Failed samples allowed per node. */
        unsigned int getFailedSampleFactor() const { return failedFactor_; }

        /** @brief Reseed the planner's RNG. @throws errt::Exception for 0 or a seed above 2^32 - 1. */
        void setSeed(std::uint64_t seed);
        /** @brief The seed of the planner's RNG. */
        std::uint64_t getSeed() const { return rng_.getLocalSeed(); }

        /** @brief Outcome of the last solve(). */
        Outcome getOutcome() const { return outcome_; }
        /** @brief Whether the last Selected solve() stopped before min_nodes (termination condition or stall). */
        bool wasInterrupted() const { return interrupted_; }

        /** @brief The tree of the last solve(); node 0 is the root. */
        const std::vector<Node> &getTree() const { return nodes_; }
        /** @brief Index of the best node (max V) of the last solve(), or -1 (no node above zero_gain). */
        int getBestNode() const { return best_; }
        /** @brief V of the best node (0 when there is none). */
        double getBestValue() const { return best_ >= 0 ? nodes_[static_cast<std::size_t>(best_)].value : 0.0; }
        /** @brief Positions root -> best node (empty unless Selected). */
        std::vector<Eigen::Vector3d> getBestBranch() const;
        /**
         * @brief The best branch after its first edge (the nodes beyond the first one): what the original
         * re-inserts at the next call, for setSeedBranch(). Empty unless Selected.
         */
        std::vector<Eigen::Vector3d> getRemainingBranch() const;
        /** @brief Samples drawn by the last solve(). */
        std::size_t getIterationCount() const { return iterations_.load(); }

    private:
        /** Try to grow the tree toward @p target; returns whether a node was added. */
        bool extend(const Eigen::Vector3d &target);
        std::size_t nearest(const Eigen::Vector3d &p) const;
        void freeStates();
        template <typename T>
        void declareChecked(const std::string &name, void (NBVPlanner::*setter)(T), T (NBVPlanner::*getter)() const,
                            const std::string &range);

        std::shared_ptr<const SensorVisibility> visibility_;
        std::vector<Eigen::Vector3d> seed_;
        double range_{1.0};
        double lambda_{0.25};
        unsigned int minNodes_{15};
        unsigned int maxNodes_{200};
        double zeroGain_{0.0};
        double overshoot_{0.0};
        unsigned int failedFactor_{1000};
        ompl::RNG rng_;

        std::vector<Node> nodes_;
        std::vector<ompl::base::State *> states_;  // one per node, for getPlannerData()
        std::vector<std::uint32_t> scratch_;
        int best_{-1};
        Outcome outcome_{Outcome::None};
        bool interrupted_{false};
        std::atomic<std::size_t> iterations_{0};
        std::atomic<std::size_t> nodeCount_{0};
        std::atomic<double> bestProgress_{0.0};
    };

    /** @brief "none", "invalid_start", "selected", "no_gain", "interrupted" or "stalled". */
    const char *toString(NBVPlanner::Outcome outcome);
}  // namespace errt
