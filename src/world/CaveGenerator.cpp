#include <errt/world/CaveGenerator.h>

#include "common/MessageText.h"

#include <errt/Exception.h>

#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <utility>

using errt::detail::numberText;

namespace
{
    using errt::CaveLayout;
    using errt::VoxelBox;
    using errt::VoxelGrid;
    using errt::VoxelState;

    // Random numbers from std::mt19937_64 (whose output sequence the standard fixes) through integer rejection
    // sampling, so that a seed gives the same cave with every standard library.
    class Random
    {
    public:
        explicit Random(std::uint64_t seed) : engine_(seed) {}

        /** Uniform integer in [lo, hi]; lo when hi <= lo. */
        int range(int lo, int hi)
        {
            if (hi <= lo)
                return lo;
            const std::uint64_t span = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo) + 1;
            const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
            const std::uint64_t limit = max - max % span;
            std::uint64_t x;
            do
                x = engine_();
            while (x >= limit);
            return static_cast<int>(static_cast<std::int64_t>(lo) + static_cast<std::int64_t>(x % span));
        }
        bool coin() { return (engine_() >> 63) != 0; }

    private:
        std::mt19937_64 engine_;
    };

    VoxelBox makeBox(const Eigen::Vector3i &lo, const Eigen::Vector3i &hi)
    {
        VoxelBox b;
        b.min = lo.cwiseMin(hi);
        b.max = lo.cwiseMax(hi);
        return b;
    }

    bool intersects(const VoxelBox &a, const VoxelBox &b)
    {
        return (a.min.array() <= b.max.array()).all() && (b.min.array() <= a.max.array()).all();
    }

    // True when at least @p gap voxels separate the boxes along some axis.
    bool separated(const VoxelBox &a, const VoxelBox &b, int gap)
    {
        for (int k = 0; k < 3; ++k)
            if (b.min[k] - a.max[k] - 1 >= gap || a.min[k] - b.max[k] - 1 >= gap)
                return true;
        return false;
    }

    VoxelBox grow(const VoxelBox &b, int dxy)
    {
        VoxelBox g = b;
        g.min.head<2>().array() -= dxy;
        g.max.head<2>().array() += dxy;
        return g;
    }

    class Builder
    {
    public:
        explicit Builder(const errt::CaveOptions &o) : o_(o), rng_(o.seed)
        {
            for (int a = 0; a < 3; ++a)
                n_[a] = static_cast<int>(std::lround(o.size[a] / o.resolution));
            wall_ = vox(o.wallThickness);
        }

        VoxelGrid build(CaveLayout &layout)
        {
            grid_ = VoxelGrid(Eigen::Vector3d::Zero(), o_.resolution, n_, VoxelState::Occupied);
            placeChambers(layout);
            for (const auto &c : layout.chambers)
                grid_.fillBox(c.box.min, c.box.max, VoxelState::Free);
            carvePassages(layout);
            placePillars(layout);
            placeNooks(layout);
            chooseStart(layout);
            layout.removedVoxels = removeUnreachable(layout.startVoxel);
            if (layout.removedVoxels > 0)
                OMPL_DEBUG("CaveGenerator: removed %zu free voxels not connected to the start", layout.removedVoxels);
            return std::move(grid_);
        }

    private:
        // Whole voxels for a length in metres (at least one; never shorter than the length).
        int vox(double metres) const { return std::max(1, static_cast<int>(std::ceil(metres / o_.resolution - 1e-9))); }

        std::string sizeText() const
        {
            std::ostringstream ss;
            ss << o_.size.x() << " x " << o_.size.y() << " x " << o_.size.z() << " m";
            return ss.str();
        }

        std::optional<VoxelBox> tryPlace(const Eigen::Vector3i &extent, bool floorAtZero,
                                         const std::vector<VoxelBox> &placed)
        {
            const int xMax = n_.x() - kMargin - extent.x(), yMax = n_.y() - kMargin - extent.y();
            const int zMax = n_.z() - extent.z();
            if (xMax < kMargin || yMax < kMargin || zMax < 0)
                return std::nullopt;
            for (int attempt = 0; attempt < kPlacementAttempts; ++attempt)
            {
                const Eigen::Vector3i lo(rng_.range(kMargin, xMax), rng_.range(kMargin, yMax),
                                         floorAtZero ? 0 : rng_.range(0, zMax));
                const VoxelBox box = makeBox(lo, lo + extent - Eigen::Vector3i::Ones());
                if (std::all_of(placed.begin(), placed.end(),
                                [&](const VoxelBox &p) { return separated(box, p, wall_); }))
                    return box;
            }
            return std::nullopt;
        }

        // Rooms and voids at random places; when one does not fit, the whole arrangement is drawn again (the
        // random stream continues, so this stays deterministic), up to kLayoutRestarts times.
        void placeChambers(CaveLayout &layout)
        {
            std::string failure;
            for (int restart = 0; restart < kLayoutRestarts; ++restart)
            {
                layout.chambers.clear();
                if (tryPlaceChambers(layout, failure))
                    return;
            }
            throw errt::Exception(failure);
        }

        bool tryPlaceChambers(CaveLayout &layout, std::string &failure)
        {
            std::vector<VoxelBox> placed, rooms, voids;
            const int voidEdge = vox(o_.voidSize), voidHeight = std::min(vox(o_.voidHeight), n_.z());
            for (int v = 0; v < o_.voids; ++v)
            {
                auto box = tryPlace(Eigen::Vector3i(voidEdge, voidEdge, voidHeight), false, placed);
                if (!box)
                {
                    failure = "CaveGenerator: could place only " + std::to_string(v) + " of the " +
                              std::to_string(o_.voids) + " voids of " + numberText(o_.voidSize) + " m in the " +
                              sizeText() + " box; reduce voids or voidSize, or enlarge size";
                    return false;
                }
                placed.push_back(*box);
                voids.push_back(*box);
            }
            const int sizeMin = vox(o_.roomSizeMin), sizeMax = vox(o_.roomSizeMax);
            const int heightMin = std::min(vox(o_.roomHeightMin), n_.z());
            const int heightMax = std::max(heightMin, std::min(vox(o_.roomHeightMax), n_.z()));
            // Room 0 holds the start: its floor is the box's floor and it is tall enough for the robot there.
            const int startZ = startLayer();
            const int startRoomHeight =
                std::min(n_.z(), static_cast<int>(std::ceil(startZ + 0.5 + o_.robotRadius / o_.resolution - 1e-9)));
            for (int r = 0; r < o_.rooms; ++r)
            {
                Eigen::Vector3i extent(rng_.range(sizeMin, sizeMax), rng_.range(sizeMin, sizeMax),
                                       rng_.range(heightMin, heightMax));
                if (r == 0)
                    extent.z() = std::max(extent.z(), startRoomHeight);
                auto box = tryPlace(extent, r == 0, placed);
                if (!box)
                    box = tryPlace(Eigen::Vector3i(sizeMin, sizeMin, extent.z()), r == 0, placed);
                if (!box)
                {
                    failure = "CaveGenerator: could place only " + std::to_string(r) + " of the " +
                              std::to_string(o_.rooms) + " rooms in the " + sizeText() +
                              " box; reduce rooms or roomSizeMax, or enlarge size";
                    return false;
                }
                placed.push_back(*box);
                rooms.push_back(*box);
            }
            for (const auto &b : rooms)
                layout.chambers.push_back({b, false});
            for (const auto &b : voids)
                layout.chambers.push_back({b, true});
            return true;
        }

        void carvePassages(CaveLayout &layout)
        {
            const int count = static_cast<int>(layout.chambers.size());
            auto centre = [&](int i) {
                const VoxelBox &b = layout.chambers[static_cast<std::size_t>(i)].box;
                return Eigen::Vector3d(0.5 * (b.min + b.max).cast<double>());
            };
            auto distance = [&](int a, int b) { return (centre(a) - centre(b)).norm(); };
            std::set<std::pair<int, int>> edges;
            auto edge = [](int a, int b) { return std::make_pair(std::min(a, b), std::max(a, b)); };

            // Minimum spanning tree of the chambers (Prim from room 0; ties by index): every chamber reachable.
            std::vector<bool> inTree(static_cast<std::size_t>(count), false);
            std::vector<double> best(static_cast<std::size_t>(count), std::numeric_limits<double>::infinity());
            std::vector<int> parent(static_cast<std::size_t>(count), -1);
            best[0] = 0.0;
            for (int step = 0; step < count; ++step)
            {
                int u = -1;
                for (int i = 0; i < count; ++i)
                    if (!inTree[i] && (u < 0 || best[i] < best[u]))
                        u = i;
                inTree[u] = true;
                if (parent[u] >= 0)
                {
                    edges.insert(edge(parent[u], u));
                    layout.passages.push_back(carvePassage(layout, parent[u], u));
                }
                for (int i = 0; i < count; ++i)
                    if (!inTree[i] && distance(u, i) < best[i])
                    {
                        best[i] = distance(u, i);
                        parent[i] = u;
                    }
            }
            // Extra passages to one of the three nearest chambers not yet joined: loops.
            for (int k = 0; k < o_.extraPassages && count > 1; ++k)
            {
                const int a = rng_.range(0, count - 1);
                std::vector<std::pair<double, int>> candidates;
                for (int b = 0; b < count; ++b)
                    if (b != a && !edges.count(edge(a, b)))
                        candidates.emplace_back(distance(a, b), b);
                if (candidates.empty())
                    continue;
                std::sort(candidates.begin(), candidates.end());
                const int pick = rng_.range(0, std::min<int>(3, static_cast<int>(candidates.size())) - 1);
                const int b = candidates[static_cast<std::size_t>(pick)].second;
                edges.insert(edge(a, b));
                layout.passages.push_back(carvePassage(layout, a, b));
            }
        }

        // An axis-aligned passage from a point of chamber a to a point of chamber b: along x and y at one height,
        // then (when the chambers share no height) a vertical shaft into b.
        CaveLayout::Passage carvePassage(const CaveLayout &layout, int a, int b)
        {
            const VoxelBox &A = layout.chambers[static_cast<std::size_t>(a)].box;
            const VoxelBox &B = layout.chambers[static_cast<std::size_t>(b)].box;
            const Eigen::Vector3i ea = A.extent(), eb = B.extent();
            int w = rng_.range(vox(o_.passageWidthMin), vox(o_.passageWidthMax));
            int h = rng_.range(vox(o_.passageHeightMin), vox(o_.passageHeightMax));
            w = std::min({w, ea.x(), ea.y(), eb.x(), eb.y()});
            h = std::min({h, ea.z(), eb.z()});
            Eigen::Vector3i pa(rng_.range(A.min.x(), A.max.x() - w + 1), rng_.range(A.min.y(), A.max.y() - w + 1), 0);
            Eigen::Vector3i pb(rng_.range(B.min.x(), B.max.x() - w + 1), rng_.range(B.min.y(), B.max.y() - w + 1), 0);
            const int shareLo = std::max(A.min.z(), B.min.z()), shareHi = std::min(A.max.z(), B.max.z()) - h + 1;
            if (shareLo <= shareHi)
                pa.z() = pb.z() = rng_.range(shareLo, shareHi);
            else
            {
                pa.z() = rng_.range(A.min.z(), A.max.z() - h + 1);
                pb.z() = rng_.range(B.min.z(), B.max.z() - h + 1);
            }
            const Eigen::Vector3i cross(w - 1, w - 1, h - 1);
            CaveLayout::Passage passage;
            passage.from = a;
            passage.to = b;
            // The corner of the L: first along x then y, or first along y then x.
            const Eigen::Vector3i corner =
                rng_.coin() ? Eigen::Vector3i(pb.x(), pa.y(), pa.z()) : Eigen::Vector3i(pa.x(), pb.y(), pa.z());
            const Eigen::Vector3i end(pb.x(), pb.y(), pa.z());
            passage.segments.push_back(makeBox(pa.cwiseMin(corner), pa.cwiseMax(corner) + cross));
            passage.segments.push_back(makeBox(corner.cwiseMin(end), corner.cwiseMax(end) + cross));
            if (pb.z() != pa.z())
                passage.segments.push_back(
                    makeBox(end.cwiseMin(pb), end.cwiseMax(pb) + Eigen::Vector3i(w - 1, w - 1, h - 1)));
            for (const VoxelBox &s : passage.segments)
                grid_.fillBox(s.min, s.max, VoxelState::Free);
            return passage;
        }

        // Square rock columns through the full height of each void, clear of its walls, of passages and of one
        // another, so that the free space around them stays connected.
        void placePillars(CaveLayout &layout)
        {
            const int pw = vox(1.0);
            for (const auto &c : layout.chambers)
            {
                if (!c.isVoid)
                    continue;
                const VoxelBox &v = c.box;
                for (int p = 0; p < o_.voidPillars; ++p)
                {
                    for (int attempt = 0; attempt < 200; ++attempt)
                    {
                        const int xHi = v.max.x() - 2 * pw + 1, yHi = v.max.y() - 2 * pw + 1;
                        if (xHi < v.min.x() + pw || yHi < v.min.y() + pw)
                            break;
                        const Eigen::Vector3i lo(rng_.range(v.min.x() + pw, xHi), rng_.range(v.min.y() + pw, yHi),
                                                 v.min.z());
                        const VoxelBox pillar =
                            makeBox(lo, Eigen::Vector3i(lo.x() + pw - 1, lo.y() + pw - 1, v.max.z()));
                        const VoxelBox keepOut = grow(pillar, 1);
                        bool clear = std::none_of(layout.pillars.begin(), layout.pillars.end(),
                                                  [&](const VoxelBox &q) { return intersects(keepOut, grow(q, 1)); });
                        for (const auto &passage : layout.passages)
                            for (const VoxelBox &s : passage.segments)
                                clear = clear && !intersects(keepOut, s);
                        if (!clear)
                            continue;
                        grid_.fillBox(pillar.min, pillar.max, VoxelState::Occupied);
                        layout.pillars.push_back(pillar);
                        break;
                    }
                }
            }
        }

        // Small pockets cut into the top of a chamber's wall: straight (one block) or around a corner (a second
        // block behind the chamber's side wall). Each touches free space through the entry block's inner face
        // only.
        void placeNooks(CaveLayout &layout)
        {
            if (o_.nooks == 0)
                return;
            const int ns = vox(o_.nookSize);
            const int high = vox(2.0);
            // Preferred chambers: those tall enough for a nook at least 2 m above their floor; then any chamber.
            std::vector<int> tall, all;
            for (int i = 0; i < static_cast<int>(layout.chambers.size()); ++i)
            {
                const VoxelBox &b = layout.chambers[static_cast<std::size_t>(i)].box;
                if (b.max.z() - ns + 1 >= b.min.z() + high)
                    tall.push_back(i);
                all.push_back(i);
            }
            const int attempts = 2000;
            for (int k = 0; k < o_.nooks; ++k)
            {
                // Odd nooks go around a corner where one fits, else they are straight.
                std::optional<CaveLayout::Nook> nook;
                for (const std::vector<int> *candidates : {&tall, &all})
                    for (const bool corner : {k % 2 == 1, false})
                        for (int attempt = 0; attempt < attempts && !nook && !candidates->empty(); ++attempt)
                            nook = tryNook(layout, *candidates, corner, ns);
                if (!nook)
                    throw errt::Exception("CaveGenerator: could place only " + std::to_string(k) + " of the " +
                                          std::to_string(o_.nooks) + " nooks in the " + sizeText() +
                                          " box; reduce nooks or nookSize");
                for (const VoxelBox &b : nook->blocks)
                    grid_.fillBox(b.min, b.max, VoxelState::Free);
                layout.nooks.push_back(*nook);
            }
        }

        std::optional<CaveLayout::Nook> tryNook(const CaveLayout &layout, const std::vector<int> &candidates,
                                                bool corner, int ns)
        {
            const int ci = candidates[static_cast<std::size_t>(rng_.range(0, static_cast<int>(candidates.size()) - 1))];
            const VoxelBox &room = layout.chambers[static_cast<std::size_t>(ci)].box;
            const int side = rng_.range(0, 3);
            const int axis = side / 2, lateral = 1 - axis;
            const bool positive = side % 2 == 1;
            if (room.extent()[lateral] < ns || room.extent().z() < ns)
                return std::nullopt;
            VoxelBox entry;
            entry.min.z() = room.max.z() - ns + 1;
            entry.max.z() = room.max.z();
            entry.min[axis] = positive ? room.max[axis] + 1 : room.min[axis] - ns;
            entry.max[axis] = entry.min[axis] + ns - 1;
            bool towardsMax = false;
            if (corner)
            {
                towardsMax = rng_.coin();
                entry.min[lateral] = towardsMax ? room.max[lateral] - ns + 1 : room.min[lateral];
            }
            else
                entry.min[lateral] = rng_.range(room.min[lateral], room.max[lateral] - ns + 1);
            entry.max[lateral] = entry.min[lateral] + ns - 1;
            CaveLayout::Nook nook;
            nook.chamber = ci;
            nook.corner = corner;
            nook.blocks.push_back(entry);
            if (corner)
            {
                VoxelBox end = entry;
                end.min[lateral] += towardsMax ? ns : -ns;
                end.max[lateral] += towardsMax ? ns : -ns;
                nook.blocks.push_back(end);
            }
            if (!nookFits(nook, room, axis, positive))
                return std::nullopt;
            return nook;
        }

        bool nookFits(const CaveLayout::Nook &nook, const VoxelBox &room, int axis, bool positive) const
        {
            auto inNook = [&](const Eigen::Vector3i &v) {
                return std::any_of(nook.blocks.begin(), nook.blocks.end(),
                                   [&](const VoxelBox &b) { return b.contains(v); });
            };
            for (const VoxelBox &b : nook.blocks)
            {
                if (b.min.x() < kMargin || b.min.y() < kMargin || b.max.x() > n_.x() - 1 - kMargin ||
                    b.max.y() > n_.y() - 1 - kMargin || b.min.z() < 0 || b.max.z() > n_.z() - 1)
                    return false;
                for (int z = b.min.z(); z <= b.max.z(); ++z)
                    for (int y = b.min.y(); y <= b.max.y(); ++y)
                        for (int x = b.min.x(); x <= b.max.x(); ++x)
                        {
                            const Eigen::Vector3i v(x, y, z);
                            if (grid_.state(v) != VoxelState::Occupied)
                                return false;
                            for (int k = 0; k < 6; ++k)
                            {
                                Eigen::Vector3i u = v;
                                u[k / 2] += (k % 2) ? 1 : -1;
                                if (inNook(u) || !grid_.isInside(u))
                                    continue;  // outside the box is solid
                                // The only free neighbours allowed: the room, through the entry block's inner face.
                                const bool innerFace = &b == &nook.blocks.front() && k / 2 == axis &&
                                                       ((k % 2 == 1) != positive) && room.contains(u);
                                const VoxelState s = grid_.state(u);
                                if (innerFace ? s != VoxelState::Free : s != VoxelState::Occupied)
                                    return false;
                            }
                        }
            }
            return true;
        }

        int startLayer() const
        {
            const int z = static_cast<int>(std::floor(o_.startHeight / o_.resolution + 1e-9));
            return std::clamp(z, 0, n_.z() - 1);
        }

        void chooseStart(CaveLayout &layout)
        {
            const VoxelBox &room = layout.chambers.front().box;
            const Eigen::Vector3i e = room.extent();
            layout.startVoxel = Eigen::Vector3i(room.min.x() + e.x() / 2, room.min.y() + e.y() / 2,
                                                std::min(room.min.z() + startLayer(), room.max.z()));
            layout.start = grid_.centerOf(layout.startVoxel);
            const double c = clearance(layout.start);
            if (c < o_.robotRadius)
                throw errt::Exception("CaveGenerator: the start has a clearance of " + numberText(c) +
                                      " m, less than robotRadius = " + numberText(o_.robotRadius) +
                                      " m; raise roomSizeMin or roomHeightMin, or lower startHeight");
        }

        // Distance from p to the nearest voxel that is not free (outside the box counts as solid).
        double clearance(const Eigen::Vector3d &p) const
        {
            const int reach = static_cast<int>(std::ceil(o_.robotRadius / o_.resolution)) + 1;
            const Eigen::Vector3i c = grid_.indexOf(p);
            double best = std::numeric_limits<double>::infinity();
            for (int dz = -reach; dz <= reach; ++dz)
                for (int dy = -reach; dy <= reach; ++dy)
                    for (int dx = -reach; dx <= reach; ++dx)
                    {
                        const Eigen::Vector3i v = c + Eigen::Vector3i(dx, dy, dz);
                        if (grid_.state(v) == VoxelState::Free)
                            continue;
                        const Eigen::Vector3d lo = grid_.centerOf(v).array() - 0.5 * o_.resolution;
                        const Eigen::Vector3d hi = lo.array() + o_.resolution;
                        best = std::min(best, (p - p.cwiseMax(lo).cwiseMin(hi)).norm());
                    }
            return best;
        }

        // 6-connected flood fill from the start; free voxels it does not reach become rock.
        std::size_t removeUnreachable(const Eigen::Vector3i &start)
        {
            std::vector<std::uint8_t> &s = grid_.data();
            const auto freeCode = static_cast<std::uint8_t>(VoxelState::Free);
            std::vector<std::uint8_t> seen(s.size(), 0);
            std::vector<std::size_t> stack{grid_.linearIndex(start)};
            seen[stack.back()] = 1;
            const std::size_t sy = static_cast<std::size_t>(n_.x()),
                              sz = static_cast<std::size_t>(n_.x()) * static_cast<std::size_t>(n_.y());
            while (!stack.empty())
            {
                const std::size_t i = stack.back();
                stack.pop_back();
                const Eigen::Vector3i v = grid_.voxelAt(i);
                const bool can[6] = {v.x() > 0,          v.x() + 1 < n_.x(), v.y() > 0,
                                     v.y() + 1 < n_.y(), v.z() > 0,          v.z() + 1 < n_.z()};
                const std::size_t next[6] = {i - 1, i + 1, i - sy, i + sy, i - sz, i + sz};
                for (int k = 0; k < 6; ++k)
                    if (can[k] && !seen[next[k]] && s[next[k]] == freeCode)
                    {
                        seen[next[k]] = 1;
                        stack.push_back(next[k]);
                    }
            }
            std::size_t removed = 0;
            for (std::size_t i = 0; i < s.size(); ++i)
                if (s[i] == freeCode && !seen[i])
                {
                    s[i] = static_cast<std::uint8_t>(VoxelState::Occupied);
                    ++removed;
                }
            return removed;
        }

        static constexpr int kMargin = 1;  // rock ring along the box's vertical faces
        static constexpr int kPlacementAttempts = 2000;
        static constexpr int kLayoutRestarts = 20;

        const errt::CaveOptions &o_;
        Random rng_;
        Eigen::Vector3i n_{Eigen::Vector3i::Zero()};
        int wall_{1};
        VoxelGrid grid_;
    };
}  // namespace

errt::CaveGenerator::CaveGenerator(const CaveOptions &options) : options_(options)
{
    options_.validate();
}

errt::VoxelGrid errt::CaveGenerator::generateGrid(CaveLayout *layout) const
{
    CaveLayout local;
    Builder builder(options_);
    VoxelGrid grid = builder.build(local);
    if (layout)
        *layout = std::move(local);
    return grid;
}

errt::World errt::CaveGenerator::generate(CaveLayout *layout) const
{
    CaveLayout local;
    VoxelGrid grid = generateGrid(&local);
    World world = World::fromGrid(grid, local.start, describe());
    if (layout)
        *layout = std::move(local);
    return world;
}

std::string errt::CaveGenerator::describe() const
{
    std::ostringstream ss;
    ss << "cave seed=" << options_.seed << " size=" << options_.size.x() << "x" << options_.size.y() << "x"
       << options_.size.z() << " resolution=" << options_.resolution << " rooms=" << options_.rooms
       << " voids=" << options_.voids << " nooks=" << options_.nooks;
    return ss.str();
}
