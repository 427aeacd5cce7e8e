#pragma once

#include <errt/map/Bounds.h>

#include <Eigen/Core>

#include <memory>
#include <string>

namespace errt
{
    /**
     * @brief Which points a sensor placed at a position sees, ignoring occlusion (line of sight is the map's
     * business, see SensorVisibility).
     *
     * A model is translation invariant: whether @p point is in view from @p sensor depends only on
     * point - sensor. Besides the exact test inView(), a model gives a bounding region, so callers enumerate
     * only candidate voxels: viewExtent() (an axis-aligned box of offsets) and viewSpan() (the z interval of the
     * view on one vertical line). Both are supersets: they may contain points that are not in view, never the
     * reverse; inView() alone decides.
     *
     * Orientation: the current models see the same region for every heading (a 360 degree lidar). A
     * yaw-dependent sensor such as a camera frustum is added without changing this interface for existing
     * models: its position-only inView() is the view at yaw 0 (looking along +x), its viewExtent() and
     * viewSpan() bound the view for @e every yaw (so callers that enumerate candidates stay correct), and it adds
     * a yaw overload `inView(sensor, yaw, point)`; callers that know the heading (paths of SE3 states, or the
     * direction of travel) then pass it. See docs/sensor-and-gain.md.
     *
     * Implementations must be immutable after construction: every query is const and thread-safe.
     */
    class SensorModel
    {
    public:
        virtual ~SensorModel() = default;

        /** @brief Short name of the model, e.g. "lidar". */
        virtual std::string name() const = 0;

        /** @brief Maximum distance at which anything is in view (metres). */
        virtual double range() const = 0;

        /** @brief True when @p point is in view from a sensor at @p sensor (no occlusion test). */
        virtual bool inView(const Eigen::Vector3d &sensor, const Eigen::Vector3d &point) const = 0;

        /** @brief Axis-aligned box of offsets (point - sensor) that contains every offset in view. */
        virtual Bounds viewExtent() const = 0;

        /**
         * @brief The z interval [zMin, zMax] of offsets (dx, dy, z) that may be in view, on the vertical line at
         * horizontal offset (dx, dy) from the sensor. Returns false when no point of that line is in view.
         *
         * The interval must contain every z with inView() true (a superset is allowed). The default uses
         * viewExtent().
         */
        virtual bool viewSpan(double dx, double dy, double &zMin, double &zMax) const;

        /** @brief viewExtent() translated to a sensor at @p sensor: every point in view lies in this box. */
        Bounds viewBounds(const Eigen::Vector3d &sensor) const;
    };

    /** @brief Shared pointer to a const sensor model. */
    using SensorModelConstPtr = std::shared_ptr<const SensorModel>;
}  // namespace errt
