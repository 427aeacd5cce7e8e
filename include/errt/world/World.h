#pragma once

#include <errt/map/Bounds.h>
#include <errt/map/VoxelState.h>
#include <errt/world/VoxelCounts.h>
#include <errt/world/VoxelGrid.h>

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace octomap
{
    class OcTree;
}

namespace errt
{
    /**
     * @brief A ground-truth world: an octree in which every voxel inside bounds() is known free or occupied.
     *
     * The world is what an exploration simulator's sensor discovers. It holds an immutable, pruned,
     * max-likelihood octomap::OcTree, its bounds (voxels whose centres lie in the closed box belong to the
     * world), its resolution, an optional start position (a free point, e.g. where a mission begins) and a
     * one-line description. Space outside the bounds is solid.
     *
     * Voxels that are unknown (absent from the octree) inside the bounds are treated as solid: the
     * constructor, fromGrid() and load() make them occupied, and filledUnknownVoxels() says how many there
     * were. Copies share the octree. See docs/worlds.md.
     */
    class World
    {
    public:
        /**
         * @brief The most voxels a world's bounds may span (2^26, e.g. 400 x 400 x 400): beyond it, filling the
         *        unknown space and the planner's dense snapshots would need gigabytes.
         */
        static constexpr std::uint64_t kMaxVoxels = std::uint64_t{1} << 26;

        /**
         * @brief A world made of @p tree inside @p bounds, with an optional free @p start.
         *
         * The tree is completed in place: unknown voxels inside @p bounds become occupied, every node is
         * set to max likelihood and the tree is pruned; it must not be modified afterwards.
         * @throws errt::Exception for a null or empty tree, invalid bounds, bounds that hold no voxel centre,
         * exceed OctoMap's key range or span more than kMaxVoxels voxels, or a start that is not a finite point
         * of a free voxel in the bounds.
         */
        World(std::shared_ptr<octomap::OcTree> tree, const Bounds &bounds,
              std::optional<Eigen::Vector3d> start = std::nullopt, std::string description = {});

        /**
         * @brief Load a world from an OctoMap file: `.bt` (binary, max likelihood) or `.ot` (full, type OcTree).
         *
         * The format is recognised by the file's first line, not by its name. The file is read into memory
         * and validated (header, node count, tree depth, data length) before OctoMap parses it, so a missing,
         * empty, truncated or corrupt file, an empty tree or an `.ot` of another octree type gives an
         * errt::Exception naming the file and the problem. The bounds are the metric bounding box of the
         * known voxels; unknown voxels inside it are treated as solid. The start and description are read
         * from the `# errt-start:` and `# errt-description:` comment lines that save() writes, if present.
         * @throws errt::Exception for a file that cannot be read or is not a valid OctoMap of type OcTree.
         */
        static World load(const std::string &path);

        /**
         * @brief A world made of a dense @p grid (free/occupied per voxel; unknown voxels become occupied).
         *
         * The bounds are the grid's box; @p grid's origin must be a multiple of its resolution.
         * @throws errt::Exception as the constructor and VoxelGrid::toOcTree() do.
         */
        static World fromGrid(const VoxelGrid &grid, std::optional<Eigen::Vector3d> start = std::nullopt,
                              std::string description = {});

        /**
         * @brief Write the world to @p path: `.bt` (OctoMap binary, opens in octovis) or `.ot` (full OcTree).
         *
         * The header carries the start and the description as comment lines that OctoMap ignores. Same world,
         * same bytes.
         * @throws errt::Exception for another extension or when the file cannot be written.
         */
        void save(const std::string &path) const;

        /**
         * @brief The same world on a grid of edge @p resolution: a new voxel is occupied when any voxel of this
         * world overlapping it is occupied or lies outside the bounds (conservative), free otherwise. The new grid
         * is aligned with multiples of @p resolution and covers the old bounds. The start moves to the centre of its
         * new voxel, which must be free; the description gains the new resolution.
         * @throws errt::Exception for a resolution that is not finite and > 0, a grid of more than kMaxVoxels
         * voxels (checked before it is made), or a start that pooling made solid.
         */
        World pooled(double resolution) const;
        /** @brief The ground-truth octree (shared, read-only). */
        const std::shared_ptr<const octomap::OcTree> &tree() const { return tree_; }
        /** @brief The world box: voxels whose centres lie in it belong to the world. */
        const Bounds &bounds() const { return bounds_; }
        /** @brief Voxel edge length in metres (the octree's resolution). */
        double resolution() const { return resolution_; }
        /** @brief Number of voxels of the world along each axis. */
        const Eigen::Vector3i &dims() const { return dims_; }
        /** @brief The documented start position, if any (a free point). */
        const std::optional<Eigen::Vector3d> &start() const { return start_; }
        /** @brief One-line description (e.g. the generator and its seed); may be empty. */
        const std::string &description() const { return description_; }

        /** @brief Numbers of free and occupied voxels inside the bounds (unknown is always 0). */
        const VoxelCounts &counts() const { return counts_; }
        /** @brief Voxels inside the bounds that were unknown in the source and were made occupied. */
        std::uint64_t filledUnknownVoxels() const { return filledUnknown_; }

        /**
         * @brief Ground-truth state at @p p: Free when @p p lies in the bounds and in a free voxel, Occupied
         * otherwise (outside the bounds is solid). Never Unknown.
         */
        VoxelState state(const Eigen::Vector3d &p) const;
        /** @brief True when state(@p p) is Free. */
        bool isFree(const Eigen::Vector3d &p) const { return state(p) == VoxelState::Free; }

        /** @brief The world as a dense grid over its bounds (every voxel free or occupied). */
        VoxelGrid toGrid() const;

        /**
         * @brief A partly explored copy: an octree in which only about @p fraction of the free voxels are known.
         *
         * The known free voxels are the first ceil(@p fraction * F) free voxels reached by a breadth-first,
         * 6-connected flood fill through free space from the voxel of @p from (default: start()), F being
         * the number of free voxels reachable from it; every occupied voxel sharing a face, edge or corner
         * with a known free voxel is known too (the walls around the explored space). Everything else is
         * absent (unknown). Deterministic.
         * @throws errt::Exception when @p fraction is not in (0, 1], or the seed point is missing or not free.
         */
        std::shared_ptr<octomap::OcTree> partiallyKnown(double fraction,
                                                        std::optional<Eigen::Vector3d> from = std::nullopt) const;

        /**
         * @brief A copy in which only the voxels whose centres lie within @p radius of @p center are known
         * (e.g. the small known area around a mission's start); the rest is absent (unknown).
         * @throws errt::Exception for a non-finite centre or a negative or non-finite radius.
         */
        std::shared_ptr<octomap::OcTree> knownAround(const Eigen::Vector3d &center, double radius) const;

    private:
        std::shared_ptr<const octomap::OcTree> tree_;
        Bounds bounds_;
        double resolution_{0.0};
        Eigen::Vector3i dims_{Eigen::Vector3i::Zero()};
        std::optional<Eigen::Vector3d> start_;
        std::string description_;
        VoxelCounts counts_;
        std::uint64_t filledUnknown_{0};
    };
}  // namespace errt
