#include <errt/world/World.h>

#include "common/MessageText.h"
#include "OcTreeFile.h"
#include "OcTreeKeys.h"

#include <errt/Exception.h>

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

using errt::detail::numberText;

using errt::detail::pointText;

namespace
{
    // Make every absent voxel of the key range @p r below @p node (at @p depth, smallest key @p base) an occupied
    // leaf, using the coarsest nodes that fit. Returns the number of voxels filled.
    std::uint64_t fillUnknown(octomap::OcTree &tree, octomap::OcTreeNode *node, int depth,
                              const std::array<int, 3> &base, const errt::detail::KeyRange &r, float occupiedLogOdds)
    {
        using namespace errt::detail;
        std::uint64_t filled = 0;
        const int half = 1 << (kTreeDepth - depth - 1);
        for (unsigned i = 0; i < 8; ++i)
        {
            const std::array<int, 3> b{
                {base[0] + ((i & 1) ? half : 0), base[1] + ((i & 2) ? half : 0), base[2] + ((i & 4) ? half : 0)}};
            const KeyRange in = intersect(b, half, r);
            if (in.empty())
                continue;
            if (!tree.nodeChildExists(node, i))
            {
                octomap::OcTreeNode *child = tree.createNodeChild(node, i);
                child->setLogOdds(occupiedLogOdds);
                if (in.volume() == static_cast<std::uint64_t>(half) * half * half)
                    filled += in.volume();  // the whole child lies inside: one coarse occupied leaf
                else
                    filled += fillUnknown(tree, child, depth + 1, b, r, occupiedLogOdds);
            }
            else
            {
                octomap::OcTreeNode *child = tree.getNodeChild(node, i);
                if (tree.nodeHasChildren(child))
                    filled += fillUnknown(tree, child, depth + 1, b, r, occupiedLogOdds);
            }
        }
        return filled;
    }
}  // namespace

errt::World::World(std::shared_ptr<octomap::OcTree> tree, const Bounds &bounds, std::optional<Eigen::Vector3d> start,
                   std::string description)
    : bounds_(bounds), start_(std::move(start)), description_(std::move(description))
{
    if (!tree)
        throw Exception("World: the octree is null");
    if (!tree->getRoot() || !tree->nodeHasChildren(tree->getRoot()))
        throw Exception("World: the octree is empty (no voxels)");
    if (!bounds.isValid())
        throw Exception("World: bounds " + pointText(bounds.min) + " - " + pointText(bounds.max) +
                        " are invalid (need finite min < max on every axis)");
    resolution_ = tree->getResolution();
    bool clamped = false;
    const detail::KeyRange range = detail::keyRangeOf(bounds, resolution_, &clamped);
    if (clamped)
        throw Exception("World: bounds " + pointText(bounds.min) + " - " + pointText(bounds.max) +
                        " exceed OctoMap's key range (32768 voxels of " + numberText(resolution_) +
                        " m either side of the origin)");
    if (range.empty())
        throw Exception("World: bounds " + pointText(bounds.min) + " - " + pointText(bounds.max) +
                        " hold no voxel centre");
    dims_ =
        Eigen::Vector3i(range.hi[0] - range.lo[0] + 1, range.hi[1] - range.lo[1] + 1, range.hi[2] - range.lo[2] + 1);
    const std::uint64_t voxels = static_cast<std::uint64_t>(dims_.x()) * static_cast<std::uint64_t>(dims_.y()) *
                                 static_cast<std::uint64_t>(dims_.z());
    if (voxels > kMaxVoxels)
        throw Exception("World: bounds " + pointText(bounds.min) + " - " + pointText(bounds.max) + " span " +
                        std::to_string(dims_.x()) + " x " + std::to_string(dims_.y()) + " x " +
                        std::to_string(dims_.z()) + " = " + std::to_string(voxels) + " voxels of " +
                        numberText(resolution_) + " m, more than the " + std::to_string(kMaxVoxels) +
                        " a world may hold");

    // Ground truth: unknown voxels inside the bounds are solid.
    filledUnknown_ = fillUnknown(*tree, tree->getRoot(), 0, {{0, 0, 0}}, range, tree->getClampingThresMaxLog());
    tree->updateInnerOccupancy();
    tree->toMaxLikelihood();
    tree->prune();
    counts_ = countVoxels(*tree, bounds_);
    tree_ = std::move(tree);

    if (description_.find_first_of("\r\n") != std::string::npos)
        std::replace_if(
            description_.begin(), description_.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
    if (start_)
    {
        if (!start_->allFinite())
            throw Exception("World: the start must be a finite point");
        if (!bounds_.contains(*start_))
            throw Exception("World: the start " + pointText(*start_) + " lies outside the bounds " +
                            pointText(bounds_.min) + " - " + pointText(bounds_.max));
        if (state(*start_) != VoxelState::Free)
            throw Exception("World: the start " + pointText(*start_) + " is not in a free voxel");
    }
}

errt::World errt::World::load(const std::string &path)
{
    detail::OcTreeFileContents file;
    try
    {
        file = detail::readOcTreeFile(path);
    }
    catch (const Exception &e)
    {
        throw Exception(std::string("World::load: ") + e.what());
    }
    // Bounds: the metric bounding box of the known voxels.
    std::array<int, 3> lo{{detail::kKeyCount, detail::kKeyCount, detail::kKeyCount}}, hi{{-1, -1, -1}};
    detail::forEachLeaf(*file.tree, [&](const octomap::OcTreeNode &, const std::array<int, 3> &b, int size) {
        for (int a = 0; a < 3; ++a)
        {
            lo[a] = std::min(lo[a], b[a]);
            hi[a] = std::max(hi[a], b[a] + size - 1);
        }
    });
    const double res = file.tree->getResolution();
    Bounds bounds;
    for (int a = 0; a < 3; ++a)
    {
        bounds.min[a] = detail::keyLower(lo[a], res);
        bounds.max[a] = detail::keyLower(hi[a] + 1, res);
    }
    try
    {
        return World(file.tree, bounds, file.start, file.description);
    }
    catch (const Exception &e)
    {
        throw Exception("World::load: '" + path + "': " + e.what());
    }
}

errt::World errt::World::fromGrid(const VoxelGrid &grid, std::optional<Eigen::Vector3d> start, std::string description)
{
    VoxelGrid solid = grid;
    std::uint64_t unknown = 0;
    for (std::uint8_t &s : solid.data())
        if (s == static_cast<std::uint8_t>(VoxelState::Unknown))
        {
            s = static_cast<std::uint8_t>(VoxelState::Occupied);
            ++unknown;
        }
    World world(solid.toOcTree(), grid.bounds(), std::move(start), std::move(description));
    world.filledUnknown_ = unknown;
    return world;
}

void errt::World::save(const std::string &path) const
{
    detail::writeOcTreeFile(path, *tree_, start_, description_);
}

errt::VoxelState errt::World::state(const Eigen::Vector3d &p) const
{
    if (!p.allFinite() || !bounds_.contains(p))
        return VoxelState::Occupied;
    octomap::OcTreeKey key;
    if (!tree_->coordToKeyChecked(p.x(), p.y(), p.z(), key))
        return VoxelState::Occupied;
    const octomap::OcTreeNode *node = tree_->search(key);
    return (node && !tree_->isNodeOccupied(node)) ? VoxelState::Free : VoxelState::Occupied;
}

errt::VoxelGrid errt::World::toGrid() const
{
    return VoxelGrid::fromOcTree(*tree_, bounds_);
}

std::shared_ptr<octomap::OcTree> errt::World::partiallyKnown(double fraction, std::optional<Eigen::Vector3d> from) const
{
    if (!(fraction > 0.0 && fraction <= 1.0))
        throw Exception("World::partiallyKnown: fraction " + numberText(fraction) + " must lie in (0, 1]");
    if (!from)
        from = start_;
    if (!from)
        throw Exception("World::partiallyKnown: the world has no start; give the point to explore from");
    const VoxelGrid grid = toGrid();
    const Eigen::Vector3i seed = grid.indexOf(*from);
    if (!from->allFinite() || grid.state(seed) != VoxelState::Free)
        throw Exception("World::partiallyKnown: the point " + pointText(*from) + " is not in a free voxel");

    // Breadth-first flood fill through free space (6-connected, fixed neighbour order: deterministic).
    const Eigen::Vector3i &d = grid.dims();
    const std::size_t sx = 1, sy = static_cast<std::size_t>(d.x()),
                      sz = static_cast<std::size_t>(d.x()) * static_cast<std::size_t>(d.y());
    std::vector<std::uint8_t> seen(grid.size(), 0);
    std::vector<std::uint32_t> order;
    order.reserve(grid.counts().free);
    const auto freeCode = static_cast<std::uint8_t>(VoxelState::Free);
    const std::size_t s0 = grid.linearIndex(seed);
    seen[s0] = 1;
    order.push_back(static_cast<std::uint32_t>(s0));
    for (std::size_t head = 0; head < order.size(); ++head)
    {
        const std::size_t i = order[head];
        const Eigen::Vector3i v = grid.voxelAt(i);
        const bool can[6] = {v.x() > 0, v.x() + 1 < d.x(), v.y() > 0, v.y() + 1 < d.y(), v.z() > 0, v.z() + 1 < d.z()};
        const std::size_t next[6] = {i - sx, i + sx, i - sy, i + sy, i - sz, i + sz};
        for (int k = 0; k < 6; ++k)
            if (can[k] && !seen[next[k]] && grid.data()[next[k]] == freeCode)
            {
                seen[next[k]] = 1;
                order.push_back(static_cast<std::uint32_t>(next[k]));
            }
    }
    const std::size_t known = std::clamp<std::size_t>(
        static_cast<std::size_t>(std::ceil(fraction * double(order.size()) - 1e-9)), 1, order.size());

    VoxelGrid out(grid.origin(), grid.resolution(), d, VoxelState::Unknown);
    for (std::size_t k = 0; k < known; ++k)
    {
        const Eigen::Vector3i v = grid.voxelAt(order[k]);
        out.setState(v, VoxelState::Free);
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                {
                    const Eigen::Vector3i u = v + Eigen::Vector3i(dx, dy, dz);
                    if (grid.state(u) == VoxelState::Occupied)
                        out.setState(u, VoxelState::Occupied);
                }
    }
    return out.toOcTree();
}

std::shared_ptr<octomap::OcTree> errt::World::knownAround(const Eigen::Vector3d &center, double radius) const
{
    if (!center.allFinite())
        throw Exception("World::knownAround: the centre must be a finite point");
    if (!(radius >= 0.0) || !std::isfinite(radius))
        throw Exception("World::knownAround: radius " + numberText(radius) + " must be finite and >= 0");
    const VoxelGrid grid = toGrid();
    VoxelGrid out(grid.origin(), grid.resolution(), grid.dims(), VoxelState::Unknown);
    const Eigen::Vector3i lo = grid.indexOf(center - Eigen::Vector3d::Constant(radius)).cwiseMax(0);
    const Eigen::Vector3i hi =
        grid.indexOf(center + Eigen::Vector3d::Constant(radius)).cwiseMin(grid.dims() - Eigen::Vector3i::Ones());
    const double r2 = radius * radius;
    for (int z = lo.z(); z <= hi.z(); ++z)
        for (int y = lo.y(); y <= hi.y(); ++y)
            for (int x = lo.x(); x <= hi.x(); ++x)
            {
                const Eigen::Vector3i v(x, y, z);
                if ((grid.centerOf(v) - center).squaredNorm() <= r2)
                    out.setState(v, grid.state(v));
            }
    return out.toOcTree();
}

errt::World errt::World::pooled(double resolution) const
{
    if (!(std::isfinite(resolution) && resolution > 0.0))
        throw Exception("World::pooled: resolution " + numberText(resolution) + " must be finite and > 0");
    const VoxelGrid fine = toGrid();
    const Eigen::Vector3d lo = (fine.origin() / resolution).array().floor().matrix() * resolution;
    const Eigen::Vector3d fineMax = fine.origin() + fine.dims().cast<double>() * fine.resolution();
    const Eigen::Vector3d hiCount = ((fineMax - lo) / resolution).array().ceil().matrix();
    // A World holds at most kMaxVoxels voxels: checked before the grid is made (at 2^31 it took about 2 GB first).
    if (hiCount.prod() > static_cast<double>(kMaxVoxels))
        throw Exception("World::pooled: resolution " + numberText(resolution) + " gives " + numberText(hiCount.prod()) +
                        " voxels, more than the " + std::to_string(kMaxVoxels) + " a world may have");
    const Eigen::Vector3i dims = hiCount.cast<int>();
    VoxelGrid coarse(lo, resolution, dims, VoxelState::Free);
    const double r0 = fine.resolution();
    const double eps = 1e-9 * r0;
    for (int z = 0; z < dims.z(); ++z)
        for (int y = 0; y < dims.y(); ++y)
            for (int x = 0; x < dims.x(); ++x)
            {
                const Eigen::Vector3i v(x, y, z);
                const Eigen::Vector3d boxLo = lo + v.cast<double>() * resolution;
                const Eigen::Vector3d boxHi = boxLo + Eigen::Vector3d::Constant(resolution);
                // Fine voxels overlapping the open box (boxLo, boxHi). The indices are clipped to one beyond the
                // grid before the cast to int (a huge resolution overflowed it): every index outside is Unknown.
                const Eigen::Array3d below = Eigen::Array3d::Constant(-1.0),
                                     beyond = fine.dims().cast<double>().array();
                const Eigen::Vector3i a = ((boxLo - fine.origin()).array() / r0 + eps / r0)
                                              .floor()
                                              .max(below)
                                              .min(beyond)
                                              .cast<int>()
                                              .matrix();
                const Eigen::Vector3i b = ((boxHi - fine.origin()).array() / r0 - eps / r0 - 1.0)
                                              .ceil()
                                              .max(below)
                                              .min(beyond)
                                              .cast<int>()
                                              .matrix();
                bool occupied = false;
                for (int k = a.z(); k <= b.z() && !occupied; ++k)
                    for (int j = a.y(); j <= b.y() && !occupied; ++j)
                        for (int i = a.x(); i <= b.x() && !occupied; ++i)
                            occupied = fine.state(Eigen::Vector3i(i, j, k)) != VoxelState::Free;
                if (occupied)
                    coarse.setState(v, VoxelState::Occupied);
            }
    // The start moves to the centre of its new voxel, where a robot that fits a voxel fits.
    std::optional<Eigen::Vector3d> start = start_;
    if (start)
        start = coarse.centerOf(coarse.indexOf(*start));
    if (start && coarse.state(coarse.indexOf(*start)) != VoxelState::Free)
        throw Exception("World::pooled: at resolution " + numberText(resolution) + " the start " + pointText(*start) +
                        " lies in an occupied voxel");
    std::ostringstream description;
    description << description_ << (description_.empty() ? "" : ", ") << "pooled to " << resolution << " m";
    return fromGrid(coarse, start, description.str());
}
