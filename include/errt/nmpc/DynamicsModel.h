#pragma once

#include <Eigen/Core>

#include <ompl/util/ClassForward.h>

#include <string>
#include <utility>
#include <vector>

namespace errt
{
    /** @cond IGNORE */
    OMPL_CLASS_FORWARD(DynamicsModel);
    /** @endcond */

    /**
     * @brief A discrete-time dynamics model x_{k+1} = zeta(x_k, u_k, Ts) for the NMPC (the paper's zeta, eq. 9).
     *
     * The NmpcSolver only talks to this interface: a new platform (a ground rover, a legged robot, ...) is a new
     * subclass; the solver does not change. A model provides
     * - its state and input dimensions;
     * - the discrete step zeta and its exact Jacobians d zeta/dx and d zeta/du (the solver never differentiates
     *   numerically);
     * - optionally the exact second derivatives, contracted with a weight vector (sum_i w_i d^2 zeta_i); without
     *   them set NmpcOptions::hessian to GaussNewton or LimitedMemory (the default, Exact, is refused);
     * - optionally the sparsity of those derivatives, so that the solver only stores and factorizes structural
     *   non-zeros (the default says "dense", which is always correct but slower);
     * - the reference state for a position on the path (the paper's [p, 0, ..., 0]).
     *
     * Matrices are passed as Eigen::Ref to preallocated storage; implementations must not allocate in step(),
     * stepJacobian() or addStepHessian(), which run in the solver's inner loop. All methods are const and must
     * be safe to call concurrently on one object.
     */
    class DynamicsModel
    {
    public:
        /** @brief Row/column index pairs of structural non-zeros. */
        using SparsityPattern = std::vector<std::pair<int, int>>;

        virtual ~DynamicsModel() = default;

        /** @brief A short name of the model ("uav"), for logs and reports. */
        virtual std::string getName() const = 0;

        /** @brief Number of states n_x. */
        virtual unsigned int getStateDimension() const = 0;

        /** @brief Number of inputs n_u. */
        virtual unsigned int getInputDimension() const = 0;

        /** @brief The discrete step: @p xNext = zeta(@p x, @p u, @p ts). */
        virtual void step(const Eigen::Ref<const Eigen::VectorXd> &x, const Eigen::Ref<const Eigen::VectorXd> &u,
                          double ts, Eigen::Ref<Eigen::VectorXd> xNext) const = 0;

        /**
         * @brief The Jacobian of the step, @p jac = [d zeta/dx, d zeta/du] (n_x rows, n_x + n_u columns).
         *
         * Entries outside getStepJacobianPattern() need not be written.
         */
        virtual void stepJacobian(const Eigen::Ref<const Eigen::VectorXd> &x,
                                  const Eigen::Ref<const Eigen::VectorXd> &u, double ts,
                                  Eigen::Ref<Eigen::MatrixXd> jac) const = 0;

        /**
         * @brief Structural non-zeros (row, column) of stepJacobian(), columns 0..n_x-1 for x and n_x.. for u.
         *
         * The default is the dense pattern.
         */
        virtual SparsityPattern getStepJacobianPattern() const;

        /** @brief True if addStepHessian() is implemented (then the solver can use the exact Hessian). */
        virtual bool hasSecondDerivatives() const { return false; }

        /**
         * @brief Add sum_i @p weights(i) * d^2 zeta_i / d(x,u)^2 to @p hessian ((n_x+n_u) square, variables ordered
         *        [x, u]).
         *
         * Only the lower triangle (row >= column) of the entries in getStepHessianPattern() is read by the solver.
         * The default throws: it is only called when hasSecondDerivatives() is true.
         */
        virtual void addStepHessian(const Eigen::Ref<const Eigen::VectorXd> &x,
                                    const Eigen::Ref<const Eigen::VectorXd> &u, double ts,
                                    const Eigen::Ref<const Eigen::VectorXd> &weights,
                                    Eigen::Ref<Eigen::MatrixXd> hessian) const;

        /**
         * @brief Structural non-zeros (row >= column) of the step's second derivatives, indices as in
         *        addStepHessian(). The default is the dense lower triangle.
         */
        virtual SparsityPattern getStepHessianPattern() const;

        /**
         * @brief The reference state for a path position @p position: the paper uses [p, 0, ..., 0] (a path
         *        gives positions only). The default writes @p position into the first three entries and zeros
         *        elsewhere.
         */
        virtual void referenceState(const Eigen::Vector3d &position, Eigen::Ref<Eigen::VectorXd> xRef) const;

        /** @brief The position part of a state (the default: its first three entries). */
        virtual Eigen::Vector3d position(const Eigen::Ref<const Eigen::VectorXd> &x) const;

        /**
         * @brief A state at rest at @p position (hovering, parked), used when no measured state is given. The
         *        default is referenceState(@p position).
         */
        virtual Eigen::VectorXd restState(const Eigen::Vector3d &position) const;

        /**
         * @brief Check that the discretisation is usable with sampling time @p ts. The default accepts any
         *        positive @p ts. On failure, return false and write the reason to @p error (if not null).
         */
        virtual bool isSampleTimeValid(double ts, std::string *error) const;
    };
}  // namespace errt
