#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace errt
{
    class UavModel;

    /**
     * @brief The reference-tracking controller of a simulated mission (paper Section IV: the UAV follows the
     * selected path at about 1.2 m/s): a reference point moves along the path and a PD law with feed-forward,
     * through the inverted UavModel, tracks it.
     *
     * - **Reference.** The path (a polyline) is time-parametrised: the reference speed sigma accelerates at
     *   maxAcceleration up to speed, and is limited so that the reference can brake at maxAcceleration to each
     *   vertex's corner speed, min(speed, cornerSpeedJump / (2 sin(alpha / 2))) for a turn of alpha (the velocity
     *   jump at the vertex is then at most cornerSpeedJump), and to rest at the last point. The reference starts at
     *   the path's first point with the measured speed along the first segment (so replanning in flight does not
     *   stop the vehicle) and waits while the vehicle is more than maxLead behind it.
     * - **Control law.** With r, sigma t the reference position and velocity (t the unit tangent) and a_ff its
     *   acceleration: a = a_ff + positionGain (r - p) + velocityGain (sigma t - v). The model's dynamics
     *   v' = R(phi, theta) [0, 0, T] - g e_z - diag(A) v (zero yaw) are inverted: f = a + g e_z + diag(A) v,
     *   phi_d = asin(-f_y / |f|), theta_d = atan2(f_x, f_z), clamped to the input bounds; the thrust keeps the
     *   vertical component at the measured attitude, T = f_z / (cos phi cos theta). The attitude lag (first order,
     *   tau) is shortened by a lead: phi_ref = (phi_d + attitudeLead (phi_d - phi)) / K_phi (likewise theta), so the
     *   attitude responds with time constant tau / (1 + attitudeLead). Every input is clamped to
     *   [inputLower, inputUpper].
     * - **No path:** hover at the position of the first control() call (then at the path's end after a path).
     *
     * Measured with VehicleSimulator (RK4 at 0.01 s, noise 0.02 m and 0.02 m/s, control period 0.05 s, default
     * options, seeds 1-3; docs/mission-simulation.md): a straight 12 m path of 0.75 m-spaced points is tracked
     * within 0.013 m of the path (cross-track) and 0.084 m of the reference point (the lag peaks as the ramp to
     * 1.2 m/s ends; the speed then overshoots to about 1.35 m/s for a second); at the 90 degree corner of an
     * interpolated path the vehicle leaves the path by at most 0.035 m; it stops within 0.02 m of the end. Mean
     * speed over these short paths, ramps and corners included: 1.06 m/s.
     */
    class PathFollower
    {
    public:
        /** @brief Controller settings. */
        struct Options
        {
            /** @brief Cruise speed along the path [m/s] (> 0). */
            double speed{1.2};
            /** @brief Position gain K_p [1/s^2] (> 0): natural frequency sqrt(K_p) = 2.45 rad/s. */
            double positionGain{6.0};
            /** @brief Velocity gain K_d [1/s] (> 0): damping ratio K_d / (2 sqrt(K_p)) = 1.02. */
            double velocityGain{5.0};
            /** @brief finished() when the vehicle is this close to the path's end [m] (> 0). */
            double goalTolerance{0.2};
            /** @brief finished() only below this speed [m/s] (> 0). */
            double stopSpeed{0.25};
            /** @brief Acceleration and braking of the reference along the path [m/s^2] (> 0). */
            double maxAcceleration{1.0};
            /** @brief Largest velocity jump of the reference at a path vertex [m/s] (> 0); sets the corner speeds. */
            double cornerSpeedJump{0.4};
            /** @brief Attitude lead factor (>= 0): the attitude time constant becomes tau / (1 + attitudeLead). */
            double attitudeLead{3.0};
            /** @brief The reference waits while it is further than this from the vehicle [m] (> 0). */
            double maxLead{1.0};
            /** @brief Lower input bounds [T, phi_ref, theta_ref] (the NMPC's defaults). */
            Eigen::Vector3d inputLower{5.0, -0.7, -0.7};
            /** @brief Upper input bounds [T, phi_ref, theta_ref] (> inputLower). */
            Eigen::Vector3d inputUpper{13.5, 0.7, 0.7};

            /** @brief Empty when valid, else a message naming the first bad option and the bound it broke. */
            std::string validate() const;
        };

        /**
         * @brief A follower for @p model with @p options.
         * @throws errt::Exception for a null model or invalid options (the message names the option).
         */
        PathFollower(std::shared_ptr<const UavModel> model, const Options &options);

        /**
         * @brief New path (>= 1 finite point); the reference starts at the path's first point.
         * @throws errt::Exception on an empty or non-finite path.
         */
        void setPath(const std::vector<Eigen::Vector3d> &path);
        /** @brief Drop the path: hover at the current reference point. */
        void clearPath();

        /**
         * @brief Input [T, phi_ref, theta_ref] (within the bounds) for @p measuredState (8 numbers [p, v, phi, theta])
         * after advancing the reference by @p dt seconds along the path.
         * @throws errt::Exception for a state of the wrong size or not finite, or a negative or non-finite @p dt.
         */
        Eigen::Vector3d control(const Eigen::VectorXd &measuredState, double dt);

        /** @brief Path length from the reference point to the end (0 without a path). */
        double remainingLength() const;
        /**
         * @brief True when the reference is at the path's end, the position within goalTolerance of it and the speed
         * below stopSpeed; also true without a path (nothing to follow).
         */
        bool finished(const Eigen::VectorXd &measuredState) const;
        /** @brief The reference point (the hover point without a path; zero before the first control()). */
        Eigen::Vector3d reference() const;
        /** @brief The reference velocity sigma t. */
        Eigen::Vector3d referenceVelocity() const;
        /** @brief The current path (empty when none). */
        const std::vector<Eigen::Vector3d> &path() const { return path_; }
        /** @brief True when a path is set. */
        bool hasPath() const { return !path_.empty(); }
        /** @brief Total length of the current path [m]. */
        double pathLength() const { return arc_.empty() ? 0.0 : arc_.back(); }
        /** @brief The options. */
        const Options &options() const { return options_; }

    private:
        /** Reference point at arc length s, and the index of its segment. */
        Eigen::Vector3d pointAt(double s, std::size_t *segment) const;
        /** Speed the reference may have at arc length s in @p segment (brakes to the next vertex's limit). */
        double allowedSpeed(double s, std::size_t segment) const;

        std::shared_ptr<const UavModel> model_;
        Options options_;
        std::vector<Eigen::Vector3d> path_;
        std::vector<Eigen::Vector3d> vertices_;  // path without repeated points
        std::vector<double> arc_;                // arc length at each vertex
        std::vector<double> vertexSpeed_;        // speed limit at each vertex
        double s_{0.0};                          // reference arc length
        double sigma_{0.0};                      // reference speed
        bool fresh_{false};                      // a path was set and control() has not run since
        Eigen::Vector3d reference_{Eigen::Vector3d::Zero()};
        Eigen::Vector3d referenceVelocity_{Eigen::Vector3d::Zero()};
        bool hoverSet_{false};
    };
}  // namespace errt
