#pragma once

#include <Eigen/Core>

#include <limits>

namespace errt
{
    /** @brief Axis-aligned box in world coordinates, e.g. the paper's V_map. */
    struct Bounds
    {
        Eigen::Vector3d min{Eigen::Vector3d::Zero()};  ///< lower corner
        Eigen::Vector3d max{Eigen::Vector3d::Zero()};  ///< upper corner

        /** @brief True when every coordinate is finite and max > min on every axis. */
        bool isValid() const { return min.allFinite() && max.allFinite() && (max.array() > min.array()).all(); }

        /** @brief True when @p p lies in the closed box. */
        bool contains(const Eigen::Vector3d &p) const
        {
            return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
        }

        /** @brief Euclidean distance from @p p to the closed box: 0 inside it (NaN for a non-finite @p p). */
        double distanceOutside(const Eigen::Vector3d &p) const
        {
            if (!p.allFinite())
                return std::numeric_limits<double>::quiet_NaN();
            return (min - p).cwiseMax(p - max).cwiseMax(Eigen::Vector3d::Zero()).norm();
        }

        /** @brief Edge lengths of the box. */
        Eigen::Vector3d size() const { return max - min; }
    };
}  // namespace errt
