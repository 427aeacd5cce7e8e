#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

namespace errt
{
    /** @brief The tree planner of an exploration call. */
    enum class ExplorationPlanner
    {
        ERRT,     ///< errt::ERRT: one tree, a candidate per goal
        RRTstar,  ///< OMPL's RRTstar toward the same MultiGoalRegion: one candidate (baseline)
        NBVP,     ///< errt::NBVPlanner (receding-horizon next-best view): the first edge of its best branch
        Frontier  ///< errt::FrontierSelector: the best goal by gain over distance, planned with OMPL's RRTstar
    };

    /**
     * @brief The paper's Table I parameters and the practical ones of one exploration call (paper, Algorithm 3).
     *
     * Every bound is a closed interval; errt::ERRT declares each member as an OMPL parameter (names in the
     * comments) whose range suggestion "lo:step:hi" is exactly that interval (a test checks it), so
     * ompl::tools::Benchmark and Planner::params() see the same values that validate() accepts. The exception is
     * `range`, which is not an interval (acceptsRange(): 0, or finite and >= kMinRange); its suggestion is
     * "0.:0.01:1000.". validate() names the first bad parameter by its paper name.
     */
    struct ExplorationParameters
    {
        std::size_t nGoal{40};                                 ///< n_goal: candidate goals wanted, [1, 10000]
        double rS{6.0};                                        ///< r_s: lidar range [m], [0.1, 1000]
        double thetaS{32.0 * 3.14159265358979323846 / 180.0};  ///< theta_s: vertical field of view [rad], [0.01, 3.14]
        double lS{0.1};                                        ///< l_s: lidar inner array size [m], [0, 10]
        double kD{1.0};                      ///< K_d: distance weight, [0, 1e6] (0 makes every tree cost 0)
        double kNu{1.0};                     ///< K_nu: information-gain weight, [0, 1e6]
        double kA{1.0};                      ///< K_a: actuation weight, [0, 1e6] (the paper's sum has K_a = 1)
        Eigen::Vector3d qU{2.0, 2.0, 2.0};   ///< Q_u: diagonal of the NMPC input weight, each in [0, 1e6]
        Eigen::Vector3d qDu{2.0, 2.0, 2.0};  ///< Q_du: diagonal of the input-rate weight, each in [0, 1e6]
        /** @brief The largest `iter` (1e8). */
        static constexpr unsigned int kMaxIterations = 100000000;
        unsigned int iter{1500};  ///< iter: tree iterations, [1, kMaxIterations]
        double gRes{0.0};         ///< g_res: grid resolution [m], [0, 10]; 0 = the octree's own
        unsigned int nP{50};      ///< n_p: NMPC horizon, [1, 1000]
        double robotRadius{0.4};  ///< robot_radius: robot sphere radius [m], [0.01, 10]
        /** @brief Least `range` (RRT*'s setup() replaces a range below the machine epsilon by its automatic one). */
        static constexpr double kMinRange = 1e-9;
        /** @brief range: tree extension length [m] (RRT*'s `range`): finite and >= kMinRange, or 0 for RRT*'s
         *  automatic range (0.2 of the planning space's extent, fixed at the planner's setup()). */
        double range{1.5};
        /** @brief True for a valid `range`: 0 (automatic), or finite and >= kMinRange. */
        static bool acceptsRange(double range) { return range == 0.0 || (std::isfinite(range) && range >= kMinRange); }
        double goalRadius{0.5};             ///< goal_radius: radius of each goal's ball [m], [0.01, 100]
        double interpolationSpacing{0.75};  ///< interpolation_spacing: path point spacing [m], [0.01, 100]
        std::uint64_t seed{1};              ///< seed: seed of goals and tree, [1, 2^32 - 1]
        bool pruning{true};                 ///< pruning: exact lower-bound pruning of NMPC solves
        bool localBox{false};               ///< local_box: sample goals near the robot first (whole map fallback)
        Eigen::Vector3d localBoxHalfExtent{15.0, 15.0, 15.0};  ///< local_box_half_extent [m], each in [0.1, 10000]
        double minGoalDistance{0.0};  ///< min_goal_distance: least goal distance from the robot [m], [0, 1000]
        ExplorationPlanner planner{ExplorationPlanner::ERRT};  ///< tree planner (not an ERRT parameter)

        /**
         * @brief Empty when valid, else "parameter 'NAME' is VALUE; it must be ..." for the first bad parameter
         * (also Q_u + Q_du > 0 on each diagonal entry).
         */
        std::string validate() const;
    };
    /** @brief "errt", "rrtstar", "nbvp" or "frontier". */
    const char *toString(ExplorationPlanner planner);
    /** @brief The planner named @p name (as toString() spells it); false when there is none of that name. */
    bool plannerFromString(const std::string &name, ExplorationPlanner &planner);
}  // namespace errt
