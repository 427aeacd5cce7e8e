#pragma once

#include <errt/map/Bounds.h>
#include <errt/map/GridIndex.h>
#include <errt/map/RayHit.h>
#include <errt/map/VoxelState.h>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace octomap
{
    class OcTree;
}

namespace errt
{
    /**
     * @brief Dense snapshot of an OctoMap on a regular grid: the paper's grid G, with O(1) voxel state,
     * exact robot-sphere and swept-sphere checks, and an exact 3D DDA ray traversal.
     *
     * The grid covers the bounds (the paper's V_map) expanded outward to whole voxels of size
     * resolution() (the paper's g_res), aligned to multiples of the resolution in world coordinates, so
     * that its voxels coincide with the octree's voxels. Each voxel is free, occupied or unknown; a voxel
     * absent from the octree is unknown. A coarser grid pools the octree's voxels: a coarse voxel is
     * occupied if any of its fine voxels is occupied, else unknown if any is unknown, else free.
     * Everything outside the grid is unknown.
     *
     * A voxel is @e blocked when it is occupied, or unknown while unknownIsObstacle() (the paper's
     * default). The robot is a sphere of robotRadius(); a sphere collides when its distance to a blocked
     * voxel's closed box is strictly less than the radius.
     *
     * The snapshot is immutable after construction: all queries are const and thread-safe.
     * See docs/planning-map.md for the exact semantics.
     */
    class PlanningMap
    {
    public:
        /** @brief The most voxels a grid may have (2^28, about 270 M: the 100 x 100 x 20 m world at 0.1 m is 200 M). */
        static constexpr std::uint64_t kMaxVoxels = std::uint64_t{1} << 28;

        /**
         * @brief How many octree voxels make one grid voxel per axis for a grid of @p resolution (> 0) on an octree
         * of @p treeResolution: the integer n with resolution = n * treeResolution (within 1e-6 relative), or 0 when
         * there is none (the resolution is then not usable).
         */
        static int poolFactor(double resolution, double treeResolution);

        /** @brief Construction options. */
        struct Options
        {
            /** Grid resolution g_res in metres; 0 selects the octree's own. Must be an integer multiple of the
             * octree's resolution. */
            double resolution{0.0};
            /** Robot sphere radius in metres (>= 0). */
            double robotRadius{0.0};
            /** Treat unknown voxels as obstacles for the robot (the paper's default). */
            bool unknownIsObstacle{true};
        };

        /**
         * @brief Snapshot @p tree inside @p bounds.
         * @throws errt::Exception for a null or empty tree, invalid bounds or bounds that hold no known voxel of
         * the tree, a negative or non-finite radius, a resolution that is not a positive integer
         * multiple of the octree's, or bounds that make a grid of more than kMaxVoxels voxels.
         */
        PlanningMap(std::shared_ptr<const octomap::OcTree> tree, const Bounds &bounds, const Options &options);

        /** @brief The octree this snapshot was taken from. */
        const std::shared_ptr<const octomap::OcTree> &tree() const { return tree_; }
        /** @brief The bounds given at construction (V_map). */
        const Bounds &bounds() const { return bounds_; }
        /** @brief Grid resolution g_res in metres. */
        double resolution() const { return resolution_; }
        /** @brief Robot sphere radius in metres. */
        double robotRadius() const { return robotRadius_; }
        /** @brief Whether unknown voxels block the robot. */
        bool unknownIsObstacle() const { return unknownIsObstacle_; }
        /** @brief World coordinates of the lower corner of voxel (0, 0, 0). */
        const Eigen::Vector3d &origin() const { return origin_; }
        /** @brief Number of voxels along each axis. */
        const Eigen::Vector3i &dims() const { return dims_; }
        /** @brief Total number of voxels in the grid. */
        std::size_t voxelCount() const { return states_.size(); }

        /** @brief True when @p v is a voxel of the grid. */
        bool isInside(const Eigen::Vector3i &v) const
        {
            return v.x() >= 0 && v.y() >= 0 && v.z() >= 0 && v.x() < dims_.x() && v.y() < dims_.y() &&
                   v.z() < dims_.z();
        }
        /**
         * @brief Voxel containing point @p p (voxels are half-open: [lo, hi)). May lie outside the grid; coordinates
         * saturate at kGridIndexLimit voxels from the origin (a non-finite coordinate gives an outside voxel).
         */
        Eigen::Vector3i indexOf(const Eigen::Vector3d &p) const
        {
            return voxelOfGridUnits((p - origin_) * inverseResolution_);
        }
        /** @brief World coordinates of the centre of voxel @p v. */
        Eigen::Vector3d centerOf(const Eigen::Vector3i &v) const
        {
            return origin_ + (v.cast<double>().array() + 0.5).matrix() * resolution_;
        }
        /** @brief Position of voxel @p v in the dense arrays (x fastest). @p v must be inside. */
        std::size_t linearIndex(const Eigen::Vector3i &v) const
        {
            return static_cast<std::size_t>(v.x()) +
                   static_cast<std::size_t>(dims_.x()) *
                       (static_cast<std::size_t>(v.y()) + static_cast<std::size_t>(dims_.y()) * v.z());
        }
        /** @brief Voxel at linear position @p i. */
        Eigen::Vector3i voxelAt(std::size_t i) const;

        /** @brief State of voxel @p v; Unknown outside the grid. O(1). */
        VoxelState state(const Eigen::Vector3i &v) const
        {
            return isInside(v) ? static_cast<VoxelState>(states_[linearIndex(v)]) : VoxelState::Unknown;
        }
        /** @brief State of the voxel containing @p p. */
        VoxelState stateAt(const Eigen::Vector3d &p) const { return state(indexOf(p)); }
        /** @brief True when voxel @p v is blocked for the robot (see the class description). */
        bool isBlocked(const Eigen::Vector3i &v) const { return isBlockedState(state(v)); }
        /** @brief True when a voxel in state @p s is blocked for the robot. */
        bool isBlockedState(VoxelState s) const
        {
            return s == VoxelState::Occupied || (s == VoxelState::Unknown && unknownIsObstacle_);
        }
        /** @brief Number of voxels of the grid in state @p s. */
        std::size_t count(VoxelState s) const;

        /** @brief True when @p p lies inside bounds() (closed box). */
        bool inBounds(const Eigen::Vector3d &p) const { return bounds_.contains(p); }

        /**
         * @brief True when the robot sphere centred at @p p touches no blocked voxel. Does not check bounds().
         * Non-finite points are never free.
         */
        bool isSphereFree(const Eigen::Vector3d &p) const;

        /**
         * @brief True when the sphere swept from @p a to @p b touches no blocked voxel (exact capsule test).
         * Non-finite segments are never free. The cost is bounded by the grid's size however far the ends lie
         * (only the part within the robot's reach of the grid is traversed).
         */
        bool isSegmentFree(const Eigen::Vector3d &a, const Eigen::Vector3d &b) const;

        /**
         * @brief Exact Euclidean distance from @p p to the closest blocked voxel box; 0 inside a blocked voxel,
         * infinity when nothing is blocked.
         */
        double distanceToBlocked(const Eigen::Vector3d &p) const;

        /**
         * @brief Traverse the voxels of segment @p from -> @p to (3D DDA) and report the first blocking one.
         *
         * Occupied voxels always block; unknown voxels block when @p unknownBlocks. The voxel containing
         * @p from never blocks; the voxel containing @p to blocks only when @p endVoxelBlocks. Where the
         * segment passes exactly through a voxel edge or corner (crossings less than 1e-9 of the segment apart, not
         * past its end, count as one), the voxels sharing it are visited too.
         *
         * Only the part of the segment that can matter is traversed, so the cost is bounded by the grid's size
         * however far the ends lie: with unknown voxels not blocking, the part inside the grid grown by one voxel;
         * else the part inside the grid grown by three voxels (a ray leaving it is stopped there by an unknown voxel).
         * The tie tolerance is then a fraction of that part. A non-finite end, or an end more than 2^28 voxels from the
         * grid on a ray that starts outside the grid grown by two voxels while unknown voxels block, or ends whose grid
         * coordinates overflow a double, give a blocked ray with voxel (-1, -1, -1) and state Unknown.
         */
        RayHit castRay(const Eigen::Vector3d &from, const Eigen::Vector3d &to, bool unknownBlocks = true,
                       bool endVoxelBlocks = false) const;

        /**
         * @brief Line of sight from @p sensor to the centre of voxel @p target: no occupied or unknown voxel
         * other than the target and the sensor's own voxel lies on the segment (the paper's rule).
         */
        bool hasLineOfSight(const Eigen::Vector3d &sensor, const Eigen::Vector3i &target) const
        {
            return !castRay(sensor, centerOf(target), true, false).blocked;
        }

        /** @brief Call @p f(voxel) for every unknown voxel whose centre lies in the closed box [lo, hi]. */
        template <typename F>
        void forEachUnknownInBox(const Eigen::Vector3d &lo, const Eigen::Vector3d &hi, F &&f) const
        {
            Eigen::Vector3i a, b;
            if (!clipCenters(lo, hi, a, b))
                return;
            for (int z = a.z(); z <= b.z(); ++z)
                for (int y = a.y(); y <= b.y(); ++y)
                {
                    std::size_t i = linearIndex(Eigen::Vector3i(a.x(), y, z));
                    for (int x = a.x(); x <= b.x(); ++x, ++i)
                        if (states_[i] == static_cast<std::uint8_t>(VoxelState::Unknown))
                            f(Eigen::Vector3i(x, y, z));
                }
        }

        /**
         * @brief Call @p f(voxel) for every unknown voxel whose centre lies in the vertical cylinder of
         * radius @p radius around @p axis (horizontal distance) with z in [zMin, zMax].
         */
        template <typename F>
        void forEachUnknownInCylinder(const Eigen::Vector3d &axis, double radius, double zMin, double zMax, F &&f) const
        {
            const double r2 = radius * radius;
            forEachUnknownInBox(Eigen::Vector3d(axis.x() - radius, axis.y() - radius, zMin),
                                Eigen::Vector3d(axis.x() + radius, axis.y() + radius, zMax),
                                [&](const Eigen::Vector3i &v) {
                                    const Eigen::Vector3d c = centerOf(v);
                                    const double dx = c.x() - axis.x(), dy = c.y() - axis.y();
                                    if (dx * dx + dy * dy <= r2)
                                        f(v);
                                });
        }

        /** @brief All unknown voxels whose centre lies in the closed box [lo, hi]. */
        std::vector<Eigen::Vector3i> unknownInBox(const Eigen::Vector3d &lo, const Eigen::Vector3d &hi) const;

        /** @brief Raw voxel states (VoxelState values, x fastest). */
        const std::vector<std::uint8_t> &states() const { return states_; }

    private:
        bool clipCenters(const Eigen::Vector3d &lo, const Eigen::Vector3d &hi, Eigen::Vector3i &a,
                         Eigen::Vector3i &b) const;
        void buildSnapshot();
        void buildClearanceFlags();
        void dilateBlocked(std::vector<std::uint8_t> &mask) const;
        /** Visit the voxels of the segment u0 -> u1 (grid units; voxels @p v0 and @p v1 hold its ends, within
         * kGridIndexLimit) until visit(x, y, z, inside, linearIndex) returns true; returns whether it did. */
        template <typename Visit>
        bool traverse(const Eigen::Vector3d &u0, const Eigen::Vector3d &u1, const Eigen::Vector3i &v0,
                      const Eigen::Vector3i &v1, Visit &&visit) const;
        /** The voxel holding the point at grid units @p u (saturated, as indexOf()). */
        static Eigen::Vector3i voxelOfGridUnits(const Eigen::Vector3d &u)
        {
            if ((u.array().abs() < static_cast<double>(kGridIndexLimit)).all())
                return u.array().floor().cast<int>();  // vectorised; NaN fails the test above
            return Eigen::Vector3i(gridFloor(u.x()), gridFloor(u.y()), gridFloor(u.z()));
        }
        /** Clip the finite segment u0 -> u1 (grid units) to the grid box grown by @p margin voxels on every side,
         * moving only the ends that lie outside it; false when no part of the segment lies in the box.
         * @p startMoved and @p endMoved say which ends moved. */
        bool clipToGrid(Eigen::Vector3d &u0, Eigen::Vector3d &u1, double margin, bool &startMoved,
                        bool &endMoved) const;
        /** The part of a ray that castRay() traverses, when an end lies outside the grid. */
        struct ClippedRay
        {
            enum Outcome
            {
                Traverse,  ///< traverse u0 -> u1; `last` is the segment's end voxel (or none, when u1 moved)
                Free,      ///< nothing that can block is left
                Blocked    ///< blocked at no voxel, as by a non-finite end
            } outcome{Traverse};
            Eigen::Vector3d u0, u1;
            Eigen::Vector3i last;
        };
        /** Cut the ray u0 -> u1 (grid units, end voxels @p first and @p last) to the part that can matter. */
        ClippedRay clipRay(const Eigen::Vector3d &u0, const Eigen::Vector3d &u1, const Eigen::Vector3i &first,
                           const Eigen::Vector3i &last, bool unknownBlocks) const;
        /** Whether the sphere swept along @p a -> @p b (grid units @p u0 -> @p u1, end voxels @p v0, @p v1) meets a
         * blocked voxel. */
        bool sweepHits(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &u0,
                       const Eigen::Vector3d &u1, const Eigen::Vector3i &v0, const Eigen::Vector3i &v1) const;
        /** True when voxel @p v lies inside the grid grown by @p margin voxels on every side. */
        bool isNearGrid(const Eigen::Vector3i &v, int margin) const
        {
            return (v.array() >= -margin).all() && (v.array() < dims_.array() + margin).all();
        }
        bool sphereHitsNeighbours(const Eigen::Vector3d &p, const Eigen::Vector3i &cell) const;
        bool segmentHitsNeighbours(const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                                   const Eigen::Vector3i &cell) const;
        bool blockedOrOutside(const Eigen::Vector3i &v) const
        {
            return isInside(v) ? (flags_[linearIndex(v)] & kBlocked) != 0 : unknownIsObstacle_;
        }
        Eigen::Vector3d boxMin(const Eigen::Vector3i &v) const { return origin_ + v.cast<double>() * resolution_; }

        static constexpr std::uint8_t kBlocked = 1;  // voxel is blocked
        static constexpr std::uint8_t kSafe = 2;     // every point of the voxel is >= robot radius from blocked

        std::shared_ptr<const octomap::OcTree> tree_;
        Bounds bounds_;
        double resolution_{0.0};
        double inverseResolution_{0.0};
        double robotRadius_{0.0};
        bool unknownIsObstacle_{true};
        int poolFactor_{1};
        Eigen::Vector3d origin_{Eigen::Vector3d::Zero()};
        Eigen::Vector3i originIndex_{Eigen::Vector3i::Zero()};  // origin_ / resolution_
        Eigen::Vector3i dims_{Eigen::Vector3i::Zero()};
        std::vector<std::uint8_t> states_;
        std::vector<std::uint8_t> flags_;
        std::vector<Eigen::Vector3i> neighbourOffsets_;  // cells whose box lies closer than robotRadius_ to a cell
        int neighbourReach_{0};                          // largest |component| of neighbourOffsets_
    };
}  // namespace errt
