#pragma once

#include <Eigen/Core>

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

        /** @brief Edge lengths of the box. */
        Eigen::Vector3d size() const { return max - min; }
    };
}  // namespace errt
