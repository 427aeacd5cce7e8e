#include <errt/sensor/LidarModel.h>

#include <errt/Exception.h>

#include <cmath>
#include <sstream>

errt::LidarModel::LidarModel(double range, double verticalFov, double arraySize)
    : range_(range), verticalFov_(verticalFov), arraySize_(arraySize)
{
    if (!std::isfinite(range) || range <= 0.0)
    {
        std::ostringstream s;
        s << "LidarModel: range r_s must be finite and > 0 metres, got " << range;
        throw Exception(s.str());
    }
    if (!std::isfinite(verticalFov) || verticalFov <= 0.0 || verticalFov >= 3.14159265358979323846)
    {
        std::ostringstream s;
        s << "LidarModel: vertical field of view theta_s must lie in the open interval (0, pi) radians, got "
          << verticalFov;
        throw Exception(s.str());
    }
    if (!std::isfinite(arraySize) || arraySize < 0.0)
    {
        std::ostringstream s;
        s << "LidarModel: array size l_s must be finite and >= 0 metres, got " << arraySize;
        throw Exception(s.str());
    }
    tanHalfFov_ = std::tan(0.5 * verticalFov_);
}

errt::Bounds errt::LidarModel::viewExtent() const
{
    const double h = range_ * tanHalfFov_ + 0.5 * arraySize_;
    Bounds b;
    b.min = Eigen::Vector3d(-range_, -range_, -h);
    b.max = Eigen::Vector3d(range_, range_, h);
    return b;
}

bool errt::LidarModel::viewSpan(double dx, double dy, double &zMin, double &zMax) const
{
    const double rho = std::sqrt(dx * dx + dy * dy);
    if (!(rho <= range_))
        return false;
    const double h = rho * tanHalfFov_ + 0.5 * arraySize_;
    zMin = -h;
    zMax = h;
    return true;
}
