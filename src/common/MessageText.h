#pragma once

// How numbers and points appear in the library's error messages (internal, not installed).

#include <Eigen/Core>

#include <sstream>
#include <string>

namespace errt::detail
{
    /**
     * @brief @p v as a stream prints it, 6 significant digits: 0.4, 1e-07, 1.23457e+06, nan, inf (std::to_string
     * would print 0.400000).
     */
    inline std::string numberText(double v)
    {
        std::ostringstream out;
        out << v;
        return out.str();
    }

    /** @brief @p p as "(x, y, z)", each coordinate as numberText() prints it. */
    inline std::string pointText(const Eigen::Vector3d &p)
    {
        std::ostringstream out;
        out << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
        return out.str();
    }
}  // namespace errt::detail
