#pragma once

#include <errt/map/GridIndex.h>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>

namespace errt
{
    class World;

    /**
     * @brief Dense indexing of the voxels of a World (the voxels whose centres lie in World::bounds()).
     *
     * Voxel coordinates (x, y, z) run over [0, dims) on each axis, (0, 0, 0) being the world voxel with the
     * smallest centre; voxel v is the half-open box origin() + [v, v + 1) * resolution(). The linear index is
     * `x + nx * (y + ny * z)` with (nx, ny, nz) = dims() (x fastest), the same layout as World::toGrid() and
     * PlanningMap. Used by DiscoverableSpace and DiscoverySimulator for their dense masks.
     */
    class WorldIndex
    {
    public:
        /** @brief An empty index (no voxel). */
        WorldIndex() = default;
        /** @brief The index of @p world's voxels. */
        explicit WorldIndex(const World &world);

        /** @brief Lower corner of voxel (0, 0, 0). */
        const Eigen::Vector3d &origin() const { return origin_; }
        /** @brief Voxel edge length [m]. */
        double resolution() const { return resolution_; }
        /** @brief Number of voxels along each axis (World::dims()). */
        const Eigen::Vector3i &dims() const { return dims_; }
        /** @brief Number of voxels (product of dims()). */
        std::size_t size() const
        {
            return static_cast<std::size_t>(dims_.x()) * static_cast<std::size_t>(dims_.y()) *
                   static_cast<std::size_t>(dims_.z());
        }

        /** @brief True when @p v is a voxel of the world. */
        bool isInside(const Eigen::Vector3i &v) const
        {
            return v.x() >= 0 && v.y() >= 0 && v.z() >= 0 && v.x() < dims_.x() && v.y() < dims_.y() &&
                   v.z() < dims_.z();
        }
        /** @brief Voxel containing @p p (half-open boxes); may lie outside the world (check isInside()). Coordinates
         * saturate as gridFloor() does. */
        Eigen::Vector3i voxelOf(const Eigen::Vector3d &p) const
        {
            const Eigen::Vector3d u = (p - origin_) / resolution_;
            return Eigen::Vector3i(gridFloor(u.x()), gridFloor(u.y()), gridFloor(u.z()));
        }
        /** @brief Centre of voxel @p v. */
        Eigen::Vector3d centerOf(const Eigen::Vector3i &v) const
        {
            return origin_ + (v.cast<double>().array() + 0.5).matrix() * resolution_;
        }
        /** @brief Linear index `x + nx * (y + ny * z)` of voxel @p v, which must be inside. */
        std::size_t linearIndex(const Eigen::Vector3i &v) const
        {
            return static_cast<std::size_t>(v.x()) +
                   static_cast<std::size_t>(dims_.x()) *
                       (static_cast<std::size_t>(v.y()) + static_cast<std::size_t>(dims_.y()) * v.z());
        }
        /** @brief Voxel of linear index @p i (< size()). */
        Eigen::Vector3i voxelAt(std::size_t i) const
        {
            const std::size_t nx = static_cast<std::size_t>(dims_.x()), ny = static_cast<std::size_t>(dims_.y());
            return Eigen::Vector3i(static_cast<int>(i % nx), static_cast<int>((i / nx) % ny),
                                   static_cast<int>(i / (nx * ny)));
        }

    private:
        Eigen::Vector3d origin_{Eigen::Vector3d::Zero()};
        double resolution_{1.0};
        Eigen::Vector3i dims_{Eigen::Vector3i::Zero()};
    };
}  // namespace errt
