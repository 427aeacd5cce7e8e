#pragma once

#include <errt/map/PlanningMap.h>
#include <errt/map/StatePosition.h>

#include <ompl/base/MotionValidator.h>

#include <memory>

namespace errt
{
    OMPL_CLASS_FORWARD(VoxelMotionValidator);
    class OctoMapValidityChecker;

    /**
     * @brief Exact OMPL motion validator for a sphere swept along a straight segment on a PlanningMap.
     *
     * A motion is valid iff its end state is inside the bounds (the map's and the state space's, as
     * OctoMapValidityChecker checks them; the space's are read at construction) and the capsule swept by the robot
     * sphere from the start to the end position touches no blocked voxel (the bounds are convex, so the whole
     * segment is inside them). The start state is assumed valid, as OMPL does. OMPL's valid/invalid counters are kept.
     */
    class VoxelMotionValidator : public ompl::base::MotionValidator
    {
    public:
        /**
         * @brief Validate motions on the map of @p si's state validity checker, which must be an
         * OctoMapValidityChecker. The validator follows that checker: after its setRobotRadius(),
         * setResolution() or setUnknownIsObstacle(), motions are checked on its new map. It stays with that
         * checker: one set on @p si later (setStateValidityChecker()) is not followed; make a new validator then.
         * @throws errt::Exception otherwise.
         */
        explicit VoxelMotionValidator(const ompl::base::SpaceInformationPtr &si);

        /** @brief Validate motions on @p map (always this one). */
        VoxelMotionValidator(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const PlanningMap> map);

        /** @brief True iff the swept sphere from @p s1 to @p s2 is clear and @p s2 is in bounds. */
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;

        /**
         * @brief As above; on failure, @p lastValid receives the last valid state on the motion and its
         * fraction of the motion in [0, 1) (located by bisection to 1e-6 of the motion).
         */
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

        /** @brief The planning map motions are checked on now. */
        const std::shared_ptr<const PlanningMap> &getMap() const;

    private:
        bool segmentValid(const Eigen::Vector3d &a, const Eigen::Vector3d &b) const;

        StatePosition position_;
        Bounds space_;                                           ///< the state space's position bounds
        std::shared_ptr<const OctoMapValidityChecker> checker_;  ///< followed when built from it, else null
        std::shared_ptr<const PlanningMap> map_;                 ///< the explicit map, else null
    };
}  // namespace errt
