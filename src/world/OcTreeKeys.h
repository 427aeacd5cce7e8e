#pragma once
// Internal helpers of the world area: key arithmetic and leaf traversal on octomap::OcTree.

#include <errt/map/Bounds.h>

#include <octomap/OcTree.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <streambuf>

namespace errt::detail
{
    /** Depth of an octomap::OcTree (levels below the root). */
    constexpr int kTreeDepth = 16;
    /** Key of the voxel whose lower corner is the world origin. */
    constexpr int kKeyOffset = 32768;
    /** Number of keys along an axis. */
    constexpr int kKeyCount = 65536;

    /** Inclusive range of voxel keys per axis; empty when lo > hi on some axis. */
    struct KeyRange
    {
        std::array<int, 3> lo{{0, 0, 0}};
        std::array<int, 3> hi{{-1, -1, -1}};

        bool empty() const { return lo[0] > hi[0] || lo[1] > hi[1] || lo[2] > hi[2]; }
        std::uint64_t volume() const
        {
            if (empty())
                return 0;
            std::uint64_t v = 1;
            for (int a = 0; a < 3; ++a)
                v *= static_cast<std::uint64_t>(hi[a] - lo[a] + 1);
            return v;
        }
    };

    /** Keys of the voxels (of edge @p resolution) whose centres lie in the closed box @p bounds, clamped to the
     * octree's key space. @p clamped is set when the box reaches beyond the key space. */
    inline KeyRange keyRangeOf(const Bounds &bounds, double resolution, bool *clamped = nullptr)
    {
        KeyRange r;
        bool c = false;
        constexpr double eps = 1e-9;
        for (int a = 0; a < 3; ++a)
        {
            double lo = std::ceil(bounds.min[a] / resolution - 0.5 - eps) + kKeyOffset;
            double hi = std::floor(bounds.max[a] / resolution - 0.5 + eps) + kKeyOffset;
            if (!(lo >= 0.0))
            {
                c = true;
                lo = 0.0;
            }
            if (!(hi <= kKeyCount - 1.0))
            {
                c = true;
                hi = kKeyCount - 1.0;
            }
            r.lo[a] = static_cast<int>(std::min(lo, double(kKeyCount)));
            r.hi[a] = static_cast<int>(std::max(hi, -1.0));
        }
        if (clamped)
            *clamped = c;
        return r;
    }

    /** Lower coordinate of the voxel with key @p key. */
    inline double keyLower(int key, double resolution)
    {
        return (key - kKeyOffset) * resolution;
    }

    /** Call f(node, base, size) for every leaf: base = smallest key per axis, size = keys per axis. */
    template <typename Node, typename F>
    void forEachLeafRecurs(const octomap::OcTree &tree, Node *node, int depth, const std::array<int, 3> &base, F &f)
    {
        if (!tree.nodeHasChildren(node))
        {
            f(*node, base, 1 << (kTreeDepth - depth));
            return;
        }
        const int half = 1 << (kTreeDepth - depth - 1);
        for (unsigned i = 0; i < 8; ++i)
        {
            if (!tree.nodeChildExists(node, i))
                continue;
            const std::array<int, 3> b{
                {base[0] + ((i & 1) ? half : 0), base[1] + ((i & 2) ? half : 0), base[2] + ((i & 4) ? half : 0)}};
            forEachLeafRecurs(tree, tree.getNodeChild(node, i), depth + 1, b, f);
        }
    }

    /** Call f(const OcTreeNode &leaf, std::array<int,3> base, int size) for every leaf of @p tree. */
    template <typename F>
    void forEachLeaf(const octomap::OcTree &tree, F &&f)
    {
        const octomap::OcTreeNode *root = tree.getRoot();
        if (root)
            forEachLeafRecurs(tree, root, 0, std::array<int, 3>{{0, 0, 0}}, f);
    }

    /** A read-only stream buffer over memory, so that OctoMap's readers parse bytes in place. */
    class MemoryBuffer : public std::streambuf
    {
    public:
        MemoryBuffer(const char *begin, const char *end)
        {
            char *b = const_cast<char *>(begin);
            setg(b, b, const_cast<char *>(end));
        }
        std::size_t consumed() const { return static_cast<std::size_t>(gptr() - eback()); }
    };

    /** Intersection of the cube [base, base + size) with @p r, as an inclusive range. */
    inline KeyRange intersect(const std::array<int, 3> &base, int size, const KeyRange &r)
    {
        KeyRange out;
        for (int a = 0; a < 3; ++a)
        {
            out.lo[a] = std::max(base[a], r.lo[a]);
            out.hi[a] = std::min(base[a] + size - 1, r.hi[a]);
        }
        return out;
    }
}  // namespace errt::detail
