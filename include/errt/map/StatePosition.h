#pragma once

#include <errt/map/Bounds.h>

#include <ompl/base/State.h>
#include <ompl/base/StateSpace.h>

#include <Eigen/Core>

namespace errt
{
    /**
     * @brief Reads and writes the 3D position of OMPL states of a RealVectorStateSpace(3) or an SE3StateSpace.
     *
     * The kind of space is resolved once at construction, so position() costs a few loads per call.
     */
    class StatePosition
    {
    public:
        /** @brief Kinds of state spaces with a position. */
        enum class Kind
        {
            RealVector3,
            SE3
        };

        /** @brief Resolve the space kind. @throws errt::Exception for any other state space. */
        explicit StatePosition(const ompl::base::StateSpace &space);

        /** @brief Position of @p state. */
        Eigen::Vector3d position(const ompl::base::State *state) const;

        /** @brief Set the position of @p state (SE3 rotation is left unchanged). */
        void setPosition(ompl::base::State *state, const Eigen::Vector3d &p) const;

        /**
         * @brief The position bounds of @p space, a space of the kind this was built for (its RealVector or SE3
         * bounds). @throws errt::Exception for a space of another kind.
         */
        Bounds positionBounds(const ompl::base::StateSpace &space) const;

        /** @brief The kind of space resolved at construction. */
        Kind kind() const { return kind_; }

    private:
        Kind kind_;
    };
}  // namespace errt
