#pragma once

#include <errt/map/PlanningMap.h>
#include <errt/map/StatePosition.h>

#include <ompl/base/StateValidityChecker.h>

#include <memory>

namespace octomap
{
    class OcTree;
}

namespace errt
{
    OMPL_CLASS_FORWARD(OctoMapValidityChecker);

    /**
     * @brief OMPL state validity checker on an OctoMap: a state is valid iff its position lies inside the state
     * space bounds and the planning map's bounds and the robot sphere around it touches no blocked voxel of the map.
     *
     * Works for RealVectorStateSpace(3) and SE3StateSpace (position only). The map is a PlanningMap snapshot of
     * the octree over the state space bounds; unknown space is an obstacle by default.
     *
     * Thread safety: the checks are const and may run concurrently; the setters replace the map and must not run
     * while a check (or a VoxelMotionValidator on this checker) is running.
     */
    class OctoMapValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        /**
         * @brief Snapshot @p tree over the bounds of @p si's state space at the octree's resolution.
         * @throws errt::Exception for a null or empty tree, a radius that is not > 0, space bounds that hold no
         * known voxel of the map, or an unsupported state space.
         */
        OctoMapValidityChecker(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const octomap::OcTree> tree,
                               double robotRadius);

        /**
         * @brief Use an existing planning map (its robot radius and unknown-space rule apply); a state must lie
         * inside both the space's bounds and the map's.
         * @throws errt::Exception for a null map or an unsupported state space.
         */
        OctoMapValidityChecker(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const PlanningMap> map);

        /** @brief Valid iff inside the bounds (the space's and the map's) and the robot sphere is clear. */
        bool isValid(const ompl::base::State *state) const override;

        /**
         * @brief Distance from the robot sphere to the nearest blocked voxel (negative: penetration depth; +infinity
         * when no voxel is blocked). For a state outside the bounds, minus its distance to them (< 0, as for every
         * invalid state); -infinity for a non-finite position.
         */
        double clearance(const ompl::base::State *state) const override;

        /**
         * @brief Grid resolution (g_res); rebuilds the snapshot. 0 = the octree's own.
         * @throws errt::Exception for a resolution that is negative, not finite or no integer multiple of the
         * octree's.
         */
        void setResolution(double resolution);
        /** @brief Robot sphere radius; rebuilds the snapshot. @throws errt::Exception unless finite and > 0. */
        void setRobotRadius(double radius);
        /** @brief Whether unknown space is an obstacle (default true); rebuilds the snapshot. */
        void setUnknownIsObstacle(bool unknownIsObstacle);

        /** @brief The planning map the checks run on. */
        const std::shared_ptr<const PlanningMap> &getMap() const { return map_; }

        /** @brief Position of @p state. */
        Eigen::Vector3d position(const ompl::base::State *state) const { return position_.position(state); }

    private:
        void rebuild(const PlanningMap::Options &options);

        StatePosition position_;
        std::shared_ptr<const PlanningMap> map_;
        Bounds space_;               ///< the state space's position bounds
        bool spaceIsNotMap_{false};  ///< the map's bounds differ from the space's (checked as well)
    };
}  // namespace errt
