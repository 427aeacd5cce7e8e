#pragma once

#include <errt/nmpc/DynamicsModel.h>

#include <Eigen/Core>

#include <string>

namespace errt
{
    /** @cond IGNORE */
    OMPL_CLASS_FORWARD(UavModel);
    /** @endcond */

    /**
     * @brief The paper's UAV model (after Small et al. 2019 and Lindqvist et al. 2020), discretised with explicit
     *        Euler.
     *
     * State x = [p_x, p_y, p_z, v_x, v_y, v_z, phi, theta] (position, velocity, roll, pitch), input
     * u = [T, phi_ref, theta_ref] (mass-normalised thrust, roll and pitch references). With zero yaw:
     * @code
     *   p'     = v
     *   v_x'   =  T cos(phi) sin(theta)  - A_x v_x
     *   v_y'   = -T sin(phi)             - A_y v_y
     *   v_z'   =  T cos(phi) cos(theta)  - g - A_z v_z
     *   phi'   = (K_phi   phi_ref   - phi)   / tau_phi
     *   theta' = (K_theta theta_ref - theta) / tau_theta
     * @endcode
     * i.e. v' = R(phi, theta) [0, 0, T] + [0, 0, -g] - diag(A) v. The discrete step is explicit Euler,
     * zeta(x, u, Ts) = x + Ts f(x, u), as in the authors' implementation. It is stable while Ts < 2 tau and
     * Ts A < 2 (checked by isSampleTimeValid()); with the defaults (Ts = tau = 0.5 s) the attitude reaches its
     * reference in one step. See docs/nmpc.md for the reasons behind the choice.
     */
    class UavModel : public DynamicsModel
    {
    public:
        /** @brief The model's physical constants (defaults from the authors' planning NMPC; the paper gives the
         *  model, not its constants). */
        struct Parameters
        {
            /** @brief Gravitational acceleration g [m/s^2]. */
            double gravity = 9.81;
            /** @brief Linear drag coefficients (A_x, A_y, A_z) [1/s], each >= 0. */
            Eigen::Vector3d drag{0.1, 0.1, 0.2};
            /** @brief Roll time constant tau_phi [s], > 0. */
            double tauPhi = 0.5;
            /** @brief Pitch time constant tau_theta [s], > 0. */
            double tauTheta = 0.5;
            /** @brief Roll gain K_phi, > 0. */
            double gainPhi = 1.0;
            /** @brief Pitch gain K_theta, > 0. */
            double gainTheta = 1.0;

            /** @brief True if all constants are finite and within bounds; otherwise the reason is in @p error. */
            bool isValid(std::string *error) const;
        };

        /** @brief State indices. */
        enum StateIndex
        {
            PX = 0,
            PY,
            PZ,
            VX,
            VY,
            VZ,
            PHI,
            THETA
        };
        /** @brief Input indices. */
        enum InputIndex
        {
            THRUST = 0,
            PHI_REF,
            THETA_REF
        };

        /** @brief A model with the default constants. */
        UavModel();

        /** @brief A model with constants @p parameters; throws errt::Exception if they are invalid. */
        explicit UavModel(const Parameters &parameters);

        /** @brief The model's constants. */
        const Parameters &getParameters() const { return parameters_; }

        /** @brief Returns "uav". */
        std::string getName() const override;
        /** @brief Returns 8. */
        unsigned int getStateDimension() const override { return 8; }
        /** @brief Returns 3. */
        unsigned int getInputDimension() const override { return 3; }

        /** @brief The continuous dynamics x' = f(x, u). */
        void dynamics(const Eigen::Ref<const Eigen::VectorXd> &x, const Eigen::Ref<const Eigen::VectorXd> &u,
                      Eigen::Ref<Eigen::VectorXd> xDot) const;

        /** @brief Explicit Euler step x + ts f(x, u). */
        void step(const Eigen::Ref<const Eigen::VectorXd> &x, const Eigen::Ref<const Eigen::VectorXd> &u, double ts,
                  Eigen::Ref<Eigen::VectorXd> xNext) const override;
        /** @brief Analytic [d zeta/dx, d zeta/du]. */
        void stepJacobian(const Eigen::Ref<const Eigen::VectorXd> &x, const Eigen::Ref<const Eigen::VectorXd> &u,
                          double ts, Eigen::Ref<Eigen::MatrixXd> jac) const override;
        /** @brief The 21 structural non-zeros of the step Jacobian. */
        SparsityPattern getStepJacobianPattern() const override;
        /** @brief Returns true. */
        bool hasSecondDerivatives() const override { return true; }
        /** @brief Analytic weighted second derivatives (thrust/roll/pitch coupling terms only). */
        void addStepHessian(const Eigen::Ref<const Eigen::VectorXd> &x, const Eigen::Ref<const Eigen::VectorXd> &u,
                            double ts, const Eigen::Ref<const Eigen::VectorXd> &weights,
                            Eigen::Ref<Eigen::MatrixXd> hessian) const override;
        /** @brief The 5 structural non-zeros (lower triangle) of the step's second derivatives. */
        SparsityPattern getStepHessianPattern() const override;
        /** @brief Hovering at @p position: zero velocity and attitude. */
        Eigen::VectorXd restState(const Eigen::Vector3d &position) const override;
        /** @brief Explicit Euler is stable for ts < 2 min(tau) and ts max(A) < 2. */
        bool isSampleTimeValid(double ts, std::string *error) const override;

        /** @brief The hover input [g, 0, 0]. */
        Eigen::Vector3d hoverInput() const;

    private:
        Parameters parameters_;
    };
}  // namespace errt
