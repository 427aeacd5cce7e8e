#pragma once

#include <errt/map/Bounds.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <random>
#include <string>

namespace errt
{
    class UavModel;
    class World;
    class PlanningMap;

    /**
     * @brief The simulated UAV of a mission: the continuous UavModel dynamics integrated with RK4, localisation
     * noise on the measured state, and contact detection against the ground truth.
     *
     * - The state [p, v, phi, theta] follows x' = UavModel::dynamics(x, u) with the input held over each step()
     *   (zero-order hold), integrated by classic fourth-order Runge-Kutta in sub-steps of integrationStep (the last
     *   one shorter when the duration is not a multiple).
     * - measuredState() adds independent zero-mean Gaussian noise (positionNoise, velocityNoise standard deviations)
     *   to the position and velocity, drawn from a std::mt19937_64 seeded with seed and owned by the object; the
     *   attitude is exact.
     * - **Contact**: after every sub-step, the body (a sphere of bodyRadius) is in contact when its centre lies
     *   outside the world's bounds or it overlaps an occupied ground-truth voxel (closer than bodyRadius to the
     *   voxel's closed box, PlanningMap::isSphereFree). contactCount() counts the times contact began (a vehicle
     *   created in contact counts one). Contact has no effect on the motion: the mission decides what it means.
     * - distance() sums the lengths of the true position's sub-step increments.
     *
     * Not thread-safe.
     */
    class VehicleSimulator
    {
    public:
        /** @brief Simulation settings. */
        struct Options
        {
            /** @brief RK4 sub-step [s] (finite, in [1e-4, 0.1]). */
            double integrationStep{0.01};
            /** @brief Standard deviation of the position noise of measuredState() [m] (>= 0). */
            double positionNoise{0.02};
            /** @brief Standard deviation of the velocity noise of measuredState() [m/s] (>= 0). */
            double velocityNoise{0.02};
            /** @brief Radius of the body sphere for contact [m] (finite, >= 0). */
            double bodyRadius{0.3};
            /** @brief Seed of the noise generator. */
            std::uint64_t seed{1};

            /** @brief Empty when valid, else a message naming the first bad option and the bound it broke. */
            std::string validate() const;
        };

        /**
         * @brief A vehicle of @p model in @p world, starting at @p initialState (8 numbers [p, v, phi, theta]).
         * @throws errt::Exception for a null model, invalid options (naming the option), or an initial state of the
         * wrong size or not finite.
         */
        VehicleSimulator(std::shared_ptr<const UavModel> model, const World &world, const Options &options,
                         const Eigen::VectorXd &initialState);
        ~VehicleSimulator();

        /**
         * @brief Integrate for @p duration seconds holding @p input [T, phi_ref, theta_ref], checking contact at every
         * sub-step and accumulating the distance flown.
         * @throws errt::Exception for a non-finite input or a negative or non-finite duration.
         */
        void step(const Eigen::Vector3d &input, double duration);

        /** @brief The true state [p, v, phi, theta]. */
        const Eigen::VectorXd &trueState() const { return state_; }
        /** @brief The true position. */
        Eigen::Vector3d truePosition() const { return state_.head<3>(); }
        /** @brief The true state with seeded Gaussian noise on position and velocity (advances the generator). */
        Eigen::VectorXd measuredState();
        /** @brief True when the body is in contact now. */
        bool inContact() const { return inContact_; }
        /** @brief Number of times contact began. */
        std::size_t contactCount() const { return contactCount_; }
        /** @brief Simulated seconds. */
        double time() const { return time_; }
        /** @brief Metres flown (true positions). */
        double distance() const { return distance_; }
        /** @brief The options. */
        const Options &options() const { return options_; }
        /** @brief True when the body at @p position is in contact (outside the bounds or overlapping rock). */
        bool isContact(const Eigen::Vector3d &position) const;

    private:
        void updateContact();

        std::shared_ptr<const UavModel> model_;
        Options options_;
        Bounds bounds_;
        std::unique_ptr<PlanningMap> truth_;
        Eigen::VectorXd state_;
        std::mt19937_64 rng_;
        bool inContact_{false};
        std::size_t contactCount_{0};
        double time_{0.0};
        double distance_{0.0};
    };
}  // namespace errt
