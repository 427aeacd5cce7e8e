#pragma once

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace errt::test
{
    /** @brief @p n points from @p start along @p direction, @p spacing apart. */
    inline std::vector<Eigen::Vector3d> linePath(const Eigen::Vector3d &start, const Eigen::Vector3d &direction,
                                                 double spacing, int n)
    {
        std::vector<Eigen::Vector3d> path;
        for (int i = 0; i < n; ++i)
            path.push_back(start + i * spacing * direction.normalized());
        return path;
    }

    /** @brief Straight along +x for @p before points, then a sharp 90 degree turn to +y. */
    inline std::vector<Eigen::Vector3d> turnPath(const Eigen::Vector3d &start, double spacing, int before, int n)
    {
        std::vector<Eigen::Vector3d> path = linePath(start, Eigen::Vector3d::UnitX(), spacing, before);
        const Eigen::Vector3d corner = path.back();
        for (int i = 1; static_cast<int>(path.size()) < n; ++i)
            path.push_back(corner + i * spacing * Eigen::Vector3d::UnitY());
        return path;
    }

    /** @brief The UAV state flying steadily at @p speed along +x at @p position (default model constants). */
    inline Eigen::VectorXd cruiseState(const Eigen::Vector3d &position, double speed)
    {
        Eigen::VectorXd x = Eigen::VectorXd::Zero(8);
        x.head<3>() = position;
        x[3] = speed;
        x[7] = std::atan(0.1 * speed / 9.81);  // pitch that balances the drag A_x v
        return x;
    }
}  // namespace errt::test
