#include <errt/sensor/SensorModel.h>

bool errt::SensorModel::viewSpan(double dx, double dy, double &zMin, double &zMax) const
{
    const Bounds e = viewExtent();
    if (dx < e.min.x() || dx > e.max.x() || dy < e.min.y() || dy > e.max.y())
        return false;
    zMin = e.min.z();
    zMax = e.max.z();
    return true;
}

errt::Bounds errt::SensorModel::viewBounds(const Eigen::Vector3d &sensor) const
{
    Bounds b = viewExtent();
    b.min += sensor;
    b.max += sensor;
    return b;
}
