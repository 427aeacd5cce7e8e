#pragma once

#include <errt/map/Bounds.h>
#include <errt/world/World.h>

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace errt
{
    /**
     * @brief Turns a triangle mesh (any format assimp reads: .stl, .obj, .dae, .ply, ...) into a ground-truth World.
     *
     * The mesh's triangles are voxelised at a chosen resolution on a grid aligned with the octree's voxels that
     * covers the mesh's bounding box plus a padding. A voxel is a *surface* voxel when a triangle meets its open
     * interior; the face between two neighbouring voxels is *blocked* when a triangle meets the face's open
     * interior (so a surface lying exactly on a voxel boundary separates the voxels on its two sides without
     * making either solid). Free space is what a 6-connected flood fill from the start reaches through
     * non-surface voxels and unblocked faces; every other voxel of the grid is occupied, and space outside the
     * grid is solid. The overlap tests are exact separating-axis tests. See docs/worlds.md for the rules.
     */
    class MeshImporter
    {
    public:
        /** @brief How a mesh is voxelised. */
        struct Options
        {
            /** @brief Voxel edge in metres (> 0, finite). */
            double resolution{0.5};
            /**
             * @brief Where the flood fill starts (metres, after scaling). Default: the largest region the mesh
             * encloses (no unblocked face on the grid's border), started from the centre of its voxel nearest the
             * centre of its box among those startClearance clear of the region's outside (else among all); an
             * error when the mesh encloses no region.
             */
            std::optional<Eigen::Vector3d> start;
            /** @brief Voxels added around the mesh's bounding box on every side (0-16). */
            int padding{1};
            /** @brief Factor applied to the file's coordinates to get metres (> 0, finite), e.g. 0.001 for mm. */
            double scale{1.0};
            /**
             * @brief Largest grid (voxels) the import may allocate; a larger one is an error. A grid larger than
             * World::kMaxVoxels (2^26) is an error as well, so values above it change nothing.
             */
            std::uint64_t maxVoxels{200'000'000};
            /**
             * @brief With no start given: the least distance (metres, along each axis) from the default start's
             * voxel centre to any voxel outside the free space (finite, >= 0). 0.5 m fits the missions' 0.4 m
             * robot and the planner's 0.1 m margin; when no voxel of the region has it, the nearest is taken.
             */
            double startClearance{0.5};
        };

        /** @brief What an import read and produced. */
        struct Report
        {
            std::string source;                              ///< file name (or the name given to fromTriangles())
            std::uint64_t meshes{0};                         ///< meshes instanced by the scene's nodes
            std::uint64_t triangles{0};                      ///< triangles read (after triangulation)
            std::uint64_t degenerateTriangles{0};            ///< of which dropped: zero area or non-finite vertices
            std::uint64_t otherPrimitives{0};                ///< points and lines in the file (ignored)
            Bounds meshBounds;                               ///< bounding box of the used triangles (metres)
            Bounds gridBounds;                               ///< the voxelised box (the world's bounds)
            Eigen::Vector3i dims{Eigen::Vector3i::Zero()};   ///< voxels per axis
            Eigen::Vector3d start{Eigen::Vector3d::Zero()};  ///< the world's start (as given, or a voxel centre)
            std::uint64_t surfaceVoxels{0};                  ///< voxels whose interior a triangle meets
            std::uint64_t blockedFaces{0};                   ///< faces of non-surface voxels a triangle meets
            std::uint64_t freeVoxels{0};                     ///< voxels reached by the flood fill
            std::uint64_t occupiedVoxels{0};                 ///< all other voxels of the grid
            /** @brief The free space reaches an outer face of the grid the mesh does not cover: it would continue
             * outside the box (an open mesh, or a start outside a closed one). */
            bool reachesBorder{false};
        };

        /** @brief A triangle: three vertices in metres. */
        using Triangle = std::array<Eigen::Vector3d, 3>;

        /**
         * @brief Read the mesh file @p path with assimp and voxelise it as described in the class comment.
         *
         * Node transforms are applied, Collada files keep their own up axis (no conversion to Y-up), and the
         * coordinates are multiplied by Options::scale. The world's start is Options::start or the default one, and
         * its description names the file, the resolution and the triangle counts.
         * @throws errt::Exception naming the file and the problem: missing or unreadable file, a format assimp
         * cannot read (with assimp's message), no triangles, only degenerate triangles, invalid options, a
         * start that is not finite, lies outside the padded box or in a surface voxel, a startClearance that is not
         * finite and >= 0, or a grid larger than Options::maxVoxels or World::kMaxVoxels.
         */
        static World import(const std::string &path, const Options &options, Report *report = nullptr);

        /**
         * @brief Voxelise @p triangles (metres; Options::scale is applied too) as import() does; @p name is used in
         * messages and the description. Degenerate triangles are dropped and counted.
         * @throws errt::Exception as import() does.
         */
        static World fromTriangles(const std::vector<Triangle> &triangles, const Options &options,
                                   const std::string &name = "triangles", Report *report = nullptr);

        /**
         * @brief True when the closed triangle (@p a, @p b, @p c) meets the open box of centre @p center and
         * half edges @p halfSize (all > 0): an exact separating-axis test in which touching is not overlapping.
         */
        static bool triangleMeetsOpenBox(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &c,
                                         const Eigen::Vector3d &center, const Eigen::Vector3d &halfSize);

        /**
         * @brief True when the closed triangle (@p a, @p b, @p c) meets the open square {x[@p axis] = @p level,
         * |x[u] - @p center[u]| < @p halfSize for the two other axes u} (the interior of a voxel face).
         */
        static bool triangleMeetsOpenSquare(const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                                            const Eigen::Vector3d &c, int axis, double level,
                                            const Eigen::Vector3d &center, double halfSize);
    };
}  // namespace errt
