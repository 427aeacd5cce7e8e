#include <errt/world/VoxelGrid.h>

#include "common/MessageText.h"
#include "OcTreeKeys.h"

#include <errt/Exception.h>

#include <octomap/OcTree.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <istream>
#include <limits>
#include <string>

using errt::detail::numberText;

namespace
{
    // Codes of the block pyramid used by toOcTree(), equal to the 2-bit child codes of OctoMap's .bt format.
    constexpr std::uint8_t kAbsent = 0;    // every voxel unknown (or outside the grid)
    constexpr std::uint8_t kFree = 1;      // every voxel free
    constexpr std::uint8_t kOccupied = 2;  // every voxel occupied
    constexpr std::uint8_t kMixed = 3;     // anything else: an inner node

    // One level of the pyramid: cells of 2^level keys per axis, indexed from lo (absolute cell index).
    struct Level
    {
        std::array<int, 3> lo{};
        std::array<int, 3> n{};
        std::vector<std::uint8_t> codes;

        std::uint8_t at(int x, int y, int z) const
        {
            x -= lo[0];
            y -= lo[1];
            z -= lo[2];
            if (x < 0 || y < 0 || z < 0 || x >= n[0] || y >= n[1] || z >= n[2])
                return kAbsent;
            return codes[static_cast<std::size_t>(x) +
                         static_cast<std::size_t>(n[0]) *
                             (static_cast<std::size_t>(y) +
                              static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(z))];
        }
    };

    // Writes the .bt node stream of the pyramid, depth first, exactly as OctoMap's writeBinaryNode would.
    void emitNode(const std::vector<Level> &levels, int level, const std::array<int, 3> &cell, std::string &out,
                  std::uint64_t &nodes)
    {
        const Level &below = levels[level - 1];
        std::uint8_t codes[8];
        unsigned bits = 0;
        for (unsigned i = 0; i < 8; ++i)
        {
            codes[i] =
                below.at(2 * cell[0] + (i & 1 ? 1 : 0), 2 * cell[1] + (i & 2 ? 1 : 0), 2 * cell[2] + (i & 4 ? 1 : 0));
            bits |= static_cast<unsigned>(codes[i]) << (2 * i);
            if (codes[i] != kAbsent)
                ++nodes;
        }
        out.push_back(static_cast<char>(bits & 0xFFu));
        out.push_back(static_cast<char>((bits >> 8) & 0xFFu));
        for (unsigned i = 0; i < 8; ++i)
            if (codes[i] == kMixed)
                emitNode(
                    levels, level - 1,
                    {{2 * cell[0] + (i & 1 ? 1 : 0), 2 * cell[1] + (i & 2 ? 1 : 0), 2 * cell[2] + (i & 4 ? 1 : 0)}},
                    out, nodes);
    }
}  // namespace

errt::VoxelGrid::VoxelGrid(const Eigen::Vector3d &origin, double resolution, const Eigen::Vector3i &dims,
                           VoxelState fill)
    : origin_(origin), resolution_(resolution), dims_(dims)
{
    if (!(resolution > 0.0) || !std::isfinite(resolution))
        throw Exception("VoxelGrid: resolution " + numberText(resolution) + " must be positive and finite");
    if (!origin.allFinite())
        throw Exception("VoxelGrid: origin must be finite");
    if ((dims.array() < 0).any())
        throw Exception("VoxelGrid: dimensions must be >= 0");
    const double n = double(dims.x()) * double(dims.y()) * double(dims.z());
    if (n > double(std::numeric_limits<std::uint32_t>::max()))
        throw Exception("VoxelGrid: " + std::to_string(dims.x()) + " x " + std::to_string(dims.y()) + " x " +
                        std::to_string(dims.z()) + " voxels exceed the limit of 2^32");
    states_.assign(static_cast<std::size_t>(n), static_cast<std::uint8_t>(fill));
}

errt::Bounds errt::VoxelGrid::bounds() const
{
    Bounds b;
    b.min = origin_;
    b.max = origin_ + dims_.cast<double>() * resolution_;
    return b;
}

Eigen::Vector3i errt::VoxelGrid::voxelAt(std::size_t i) const
{
    const std::size_t nx = static_cast<std::size_t>(dims_.x()), ny = static_cast<std::size_t>(dims_.y());
    return Eigen::Vector3i(static_cast<int>(i % nx), static_cast<int>((i / nx) % ny), static_cast<int>(i / (nx * ny)));
}

Eigen::Vector3i errt::VoxelGrid::indexOf(const Eigen::Vector3d &p) const
{
    Eigen::Vector3i v;
    for (int a = 0; a < 3; ++a)
    {
        const double f = std::floor((p[a] - origin_[a]) / resolution_);
        v[a] = (f >= -1e9 && f <= 1e9) ? static_cast<int>(f) : (f > 0 ? 1000000000 : -1000000000);
    }
    return v;
}

void errt::VoxelGrid::fillBox(const Eigen::Vector3i &lo, const Eigen::Vector3i &hi, VoxelState s)
{
    const Eigen::Vector3i a = lo.cwiseMax(Eigen::Vector3i::Zero());
    const Eigen::Vector3i b = hi.cwiseMin(dims_ - Eigen::Vector3i::Ones());
    if ((a.array() > b.array()).any())
        return;
    const auto value = static_cast<std::uint8_t>(s);
    for (int z = a.z(); z <= b.z(); ++z)
        for (int y = a.y(); y <= b.y(); ++y)
        {
            const std::size_t i = linearIndex(Eigen::Vector3i(a.x(), y, z));
            std::fill(states_.begin() + static_cast<std::ptrdiff_t>(i),
                      states_.begin() + static_cast<std::ptrdiff_t>(i + static_cast<std::size_t>(b.x() - a.x() + 1)),
                      value);
        }
}

void errt::VoxelGrid::fillAll(VoxelState s)
{
    std::fill(states_.begin(), states_.end(), static_cast<std::uint8_t>(s));
}

errt::VoxelCounts errt::VoxelGrid::counts() const
{
    std::uint64_t n[3] = {0, 0, 0};
    for (std::uint8_t s : states_)
        ++n[s < 3 ? s : 2];
    VoxelCounts c;
    c.free = n[static_cast<int>(VoxelState::Free)];
    c.occupied = n[static_cast<int>(VoxelState::Occupied)];
    c.unknown = n[static_cast<int>(VoxelState::Unknown)];
    return c;
}

bool errt::VoxelGrid::operator==(const VoxelGrid &other) const
{
    return origin_ == other.origin_ && resolution_ == other.resolution_ && dims_ == other.dims_ &&
           states_ == other.states_;
}

std::shared_ptr<octomap::OcTree> errt::VoxelGrid::toOcTree() const
{
    using namespace detail;
    // Keys of voxel (0, 0, 0): the grid must sit on the octree's voxel lattice.
    std::array<int, 3> base{};
    for (int a = 0; a < 3; ++a)
    {
        const double k = origin_[a] / resolution_;
        const double r = std::round(k);
        if (std::abs(k - r) > 1e-6 * std::max(1.0, std::abs(r)))
            throw Exception("VoxelGrid::toOcTree: origin " + numberText(origin_[a]) + " on axis " + std::to_string(a) +
                            " is not a multiple of the resolution " + numberText(resolution_));
        if (r + kKeyOffset < 0.0 || r + kKeyOffset + dims_[a] > double(kKeyCount))
            throw Exception("VoxelGrid::toOcTree: the grid exceeds OctoMap's key range of " +
                            std::to_string(kKeyCount) + " voxels centred on the origin (axis " + std::to_string(a) +
                            ")");
        base[a] = static_cast<int>(r) + kKeyOffset;
    }
    auto tree = std::make_shared<octomap::OcTree>(resolution_);
    if (states_.empty())
        return tree;

    // Pyramid of uniform blocks: level l holds cells of 2^l keys per axis aligned on multiples of 2^l.
    std::vector<Level> levels(kTreeDepth + 1);
    for (int l = 0; l <= kTreeDepth; ++l)
    {
        Level &L = levels[l];
        std::size_t count = 1;
        for (int a = 0; a < 3; ++a)
        {
            L.lo[a] = base[a] >> l;
            L.n[a] = ((base[a] + dims_[a] - 1) >> l) - L.lo[a] + 1;
            count *= static_cast<std::size_t>(L.n[a]);
        }
        L.codes.assign(count, kAbsent);
    }
    {
        std::vector<std::uint8_t> &c = levels[0].codes;
        for (std::size_t i = 0; i < states_.size(); ++i)
        {
            const auto s = static_cast<VoxelState>(states_[i]);
            c[i] = s == VoxelState::Free ? kFree : (s == VoxelState::Occupied ? kOccupied : kAbsent);
        }
    }
    for (int l = 1; l <= kTreeDepth; ++l)
    {
        const Level &B = levels[l - 1];
        Level &L = levels[l];
        std::size_t i = 0;
        for (int z = 0; z < L.n[2]; ++z)
            for (int y = 0; y < L.n[1]; ++y)
                for (int x = 0; x < L.n[0]; ++x, ++i)
                {
                    const int cx = 2 * (L.lo[0] + x), cy = 2 * (L.lo[1] + y), cz = 2 * (L.lo[2] + z);
                    const std::uint8_t first = B.at(cx, cy, cz);
                    bool uniform = first != kMixed;
                    for (unsigned k = 1; k < 8 && uniform; ++k)
                        uniform = B.at(cx + (k & 1 ? 1 : 0), cy + (k & 2 ? 1 : 0), cz + (k & 4 ? 1 : 0)) == first;
                    L.codes[i] = uniform ? first : kMixed;
                }
    }
    if (levels[kTreeDepth].codes[0] == kAbsent)
        return tree;  // nothing known

    // Serialise as OctoMap's binary node stream (the root is always an inner node) and let OctoMap build it:
    // leaves get the clamping thresholds' log-odds, inner nodes the maximum of their children.
    std::string stream;
    std::uint64_t nodes = 1;
    emitNode(levels, kTreeDepth, {{0, 0, 0}}, stream, nodes);
    MemoryBuffer buffer(stream.data(), stream.data() + stream.size());
    std::istream in(&buffer);
    tree->readBinaryData(in);
    if (!in || buffer.consumed() != stream.size() || tree->size() != nodes)
        throw Exception("VoxelGrid::toOcTree: internal error while building the octree");
    return tree;
}

errt::VoxelGrid errt::VoxelGrid::fromOcTree(const octomap::OcTree &tree, const Bounds &bounds)
{
    using namespace detail;
    if (!bounds.isValid())
        throw Exception("VoxelGrid::fromOcTree: the bounds are invalid (need finite min < max on every axis)");
    const double res = tree.getResolution();
    const KeyRange range = keyRangeOf(bounds, res);
    if (range.empty())
        throw Exception("VoxelGrid::fromOcTree: the bounds hold no voxel centre of the octree");
    const Eigen::Vector3i dims(range.hi[0] - range.lo[0] + 1, range.hi[1] - range.lo[1] + 1,
                               range.hi[2] - range.lo[2] + 1);
    const Eigen::Vector3d origin(keyLower(range.lo[0], res), keyLower(range.lo[1], res), keyLower(range.lo[2], res));
    VoxelGrid grid(origin, res, dims, VoxelState::Unknown);
    forEachLeaf(tree, [&](const octomap::OcTreeNode &leaf, const std::array<int, 3> &b, int size) {
        const KeyRange r = intersect(b, size, range);
        if (r.empty())
            return;
        const VoxelState s = tree.isNodeOccupied(leaf) ? VoxelState::Occupied : VoxelState::Free;
        grid.fillBox(Eigen::Vector3i(r.lo[0] - range.lo[0], r.lo[1] - range.lo[1], r.lo[2] - range.lo[2]),
                     Eigen::Vector3i(r.hi[0] - range.lo[0], r.hi[1] - range.lo[1], r.hi[2] - range.lo[2]), s);
    });
    return grid;
}
