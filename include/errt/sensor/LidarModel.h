#pragma once

#include <errt/sensor/SensorModel.h>

#include <cmath>

namespace errt
{
    /**
     * @brief The paper's simplified 3D lidar (Section III-C-1): 360 degrees horizontally, a vertical field of
     * view theta_s, range r_s and inner array size l_s; mounted flat (roll and pitch assumed small).
     *
     * A point @p p is in view from a sensor at @p s iff, with rho = sqrt((p_x - s_x)^2 + (p_y - s_y)^2),
     * `rho <= r_s` and `|p_z - s_z| <= rho * tan(theta_s / 2) + l_s / 2`. The range is horizontal (a vertical
     * cylinder), exactly as in the paper; l_s widens the view near the sensor, so that points level with the
     * array are seen even at rho = 0. Non-finite input is never in view.
     */
    class LidarModel : public SensorModel
    {
    public:
        /** @brief Default range r_s (metres), as in the paper's evaluation. */
        static constexpr double kDefaultRange = 6.0;
        /** @brief Default vertical field of view theta_s (radians): 32 degrees (Velodyne VLP-16 Puck LITE). */
        static constexpr double kDefaultVerticalFov = 32.0 * 3.14159265358979323846 / 180.0;
        /** @brief Default inner array size l_s (metres). */
        static constexpr double kDefaultArraySize = 0.1;

        /**
         * @brief A lidar with range @p range (r_s, metres), vertical field of view @p verticalFov (theta_s,
         * radians) and array size @p arraySize (l_s, metres).
         * @throws errt::Exception unless r_s is finite and > 0, theta_s is in the open interval (0, pi), and l_s
         * is finite and >= 0.
         */
        explicit LidarModel(double range = kDefaultRange, double verticalFov = kDefaultVerticalFov,
                            double arraySize = kDefaultArraySize);

        /** @brief "lidar". */
        std::string name() const override { return "lidar"; }
        /** @brief The range r_s (horizontal distance). */
        double range() const override { return range_; }
        /** @brief The vertical field of view theta_s in radians. */
        double verticalFov() const { return verticalFov_; }
        /** @brief The inner array size l_s in metres. */
        double arraySize() const { return arraySize_; }

        /** @brief The paper's rule (see the class description). */
        bool inView(const Eigen::Vector3d &sensor, const Eigen::Vector3d &point) const override
        {
            const Eigen::Vector3d d = point - sensor;
            const double rho = std::sqrt(d.x() * d.x() + d.y() * d.y());
            return rho <= range_ && std::abs(d.z()) <= rho * tanHalfFov_ + 0.5 * arraySize_;
        }

        /** @brief [-r_s, r_s]^2 x [-h, h] with h = r_s tan(theta_s / 2) + l_s / 2. */
        Bounds viewExtent() const override;

        /** @brief Exact: |z| <= rho tan(theta_s / 2) + l_s / 2 where rho = hypot(dx, dy) <= r_s. */
        bool viewSpan(double dx, double dy, double &zMin, double &zMax) const override;

    private:
        double range_;
        double verticalFov_;
        double arraySize_;
        double tanHalfFov_;
    };
}  // namespace errt
