#include <errt/world/MeshImporter.h>

#include "common/MessageText.h"
#include "sensor/WindowAny.h"

#include <errt/Exception.h>
#include <errt/world/VoxelGrid.h>

#include <ompl/util/Console.h>

#include <Eigen/Geometry>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>

using errt::detail::numberText;
using errt::detail::pointText;

namespace
{
    using Vec3 = Eigen::Vector3d;

    // Voxel flags of the working grid.
    constexpr std::uint8_t kSurface = 1;     // a triangle meets the voxel's open interior
    constexpr std::uint8_t kBlockedX = 2;    // ... meets the open face towards the +x neighbour (4: +y, 8: +z)
    constexpr std::uint8_t kSeen = 16;       // reached by a flood fill
    constexpr std::uint8_t kOuterLowX = 32;  // ... meets the grid's outer face at x = 0 (64: y = 0, 128: z = 0)

    // Coordinates within this many voxels of a voxel boundary are moved onto it, so that a surface meant to lie
    // on a boundary (e.g. at 0.3 m with 0.1 m voxels) is not split by rounding. Relative to the coordinate.
    constexpr double kSnap = 1e-9;

    // True when the closed interval [lo, hi] and the open interval (-r, r) are disjoint.
    bool separated(double lo, double hi, double r)
    {
        return hi <= -r || lo >= r;
    }

    // Separating-axis test of a closed convex 2-D point set (its hull) against the open square of centre 0 and
    // half edge h: the axes are the square's two axes and the normals of the hull's edges (points in order).
    template <std::size_t N>
    bool meets2d(const std::array<Eigen::Vector2d, N> &pts, std::size_t n, double h)
    {
        for (int a = 0; a < 2; ++a)
        {
            double lo = pts[0][a], hi = pts[0][a];
            for (std::size_t i = 1; i < n; ++i)
            {
                lo = std::min(lo, pts[i][a]);
                hi = std::max(hi, pts[i][a]);
            }
            if (separated(lo, hi, h))
                return false;
        }
        if (n < 2)
            return true;
        const std::size_t edges = n == 2 ? 1 : n;
        for (std::size_t e = 0; e < edges; ++e)
        {
            const Eigen::Vector2d d = pts[(e + 1) % n] - pts[e];
            const Eigen::Vector2d axis(-d.y(), d.x());
            if (axis.x() == 0.0 && axis.y() == 0.0)
                continue;  // a zero axis separates nothing
            double lo = axis.dot(pts[0]), hi = lo;
            for (std::size_t i = 1; i < n; ++i)
            {
                const double p = axis.dot(pts[i]);
                lo = std::min(lo, p);
                hi = std::max(hi, p);
            }
            if (separated(lo, hi, h * (std::abs(axis.x()) + std::abs(axis.y()))))
                return false;
        }
        return true;
    }

    // Zero area (relative to the longest edge, so independent of units) or not finite.
    bool isDegenerate(const Vec3 &a, const Vec3 &b, const Vec3 &c)
    {
        if (!a.allFinite() || !b.allFinite() || !c.allFinite())
            return true;
        const Vec3 e0 = b - a, e1 = c - b, e2 = a - c;
        const double longest = std::max({e0.squaredNorm(), e1.squaredNorm(), e2.squaredNorm()});
        const double cross = e0.cross(-e2).norm();
        return !std::isfinite(cross) || !std::isfinite(longest) || longest == 0.0 || cross <= 1e-12 * longest;
    }

    double snap(double s)
    {
        const double r = std::round(s);
        return std::abs(s - r) <= kSnap * std::max(1.0, std::abs(s)) ? r : s;
    }

    // Collect the triangles of an assimp scene (node transforms applied), counting what is not a triangle.
    /**
     * Throws when @p path is a `.ply` whose first MiB holds no `end_header` line: assimp 5.2's PLY reader reads past
     * the end of, or loops forever on, such a header (cut short or misspelt; found by tests/fuzz/fuzz_mesh_import).
     */
    void rejectPlyWithoutEndHeader(const std::string &path, const std::string &where)
    {
        std::string ext = std::filesystem::path(path).extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
        if (ext != ".ply")
            return;
        std::ifstream in(path, std::ios::binary);
        std::string head(1 << 20, '\0');
        in.read(head.data(), static_cast<std::streamsize>(head.size()));
        head.resize(static_cast<std::size_t>(in.gcount()));
        std::istringstream lines(head);
        std::string line;
        while (std::getline(lines, line))
        {
            const auto first = line.find_first_not_of(" \t\r"), last = line.find_last_not_of(" \t\r");
            if (first != std::string::npos && line.compare(first, last + 1 - first, "end_header") == 0)
                return;
        }
        throw errt::Exception(where + " cannot be read as a mesh: its PLY header has no 'end_header' line");
    }

    /// Throws when a mesh of the scene has a face with no vertex indices (which assimp's triangulation aborts on).
    void rejectEmptyFaces(const aiScene &scene, const std::string &where)
    {
        for (unsigned m = 0; m < scene.mNumMeshes; ++m)
        {
            const aiMesh *mesh = scene.mMeshes[m];
            for (unsigned f = 0; mesh && f < mesh->mNumFaces; ++f)
                if (mesh->mFaces[f].mNumIndices == 0)
                    throw errt::Exception(where + " cannot be read as a mesh: face " + std::to_string(f) + " of mesh " +
                                          std::to_string(m) + " has no vertex indices");
        }
    }

    std::vector<errt::MeshImporter::Triangle> sceneTriangles(const aiScene &scene, errt::MeshImporter::Report &report)
    {
        std::vector<errt::MeshImporter::Triangle> out;
        if (!scene.mRootNode)
            return out;
        std::vector<std::pair<const aiNode *, aiMatrix4x4>> stack{{scene.mRootNode, scene.mRootNode->mTransformation}};
        while (!stack.empty())
        {
            const auto [node, transform] = stack.back();
            stack.pop_back();
            for (unsigned m = 0; m < node->mNumMeshes; ++m)
            {
                if (node->mMeshes[m] >= scene.mNumMeshes || !scene.mMeshes[node->mMeshes[m]])
                    continue;
                const aiMesh &mesh = *scene.mMeshes[node->mMeshes[m]];
                ++report.meshes;
                for (unsigned f = 0; f < mesh.mNumFaces; ++f)
                {
                    const aiFace &face = mesh.mFaces[f];
                    if (face.mNumIndices != 3)
                    {
                        ++report.otherPrimitives;  // points and lines (Triangulate leaves no larger polygons)
                        continue;
                    }
                    errt::MeshImporter::Triangle t;
                    bool valid = true;
                    for (int k = 0; k < 3; ++k)
                    {
                        if (face.mIndices[k] >= mesh.mNumVertices)
                        {
                            valid = false;
                            break;
                        }
                        const aiVector3D v = transform * mesh.mVertices[face.mIndices[k]];
                        t[k] = Vec3(v.x, v.y, v.z);
                    }
                    if (!valid)
                        t[0] = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());  // counted as degenerate
                    out.push_back(t);
                }
            }
            for (unsigned c = 0; c < node->mNumChildren; ++c)
                if (node->mChildren[c])
                    stack.emplace_back(node->mChildren[c], transform * node->mChildren[c]->mTransformation);
        }
        return out;
    }
}  // namespace

bool errt::MeshImporter::triangleMeetsOpenBox(const Vec3 &a, const Vec3 &b, const Vec3 &c, const Vec3 &center,
                                              const Vec3 &halfSize)
{
    const Vec3 v[3] = {a - center, b - center, c - center};
    const Vec3 &h = halfSize;
    // The box's face normals.
    for (int k = 0; k < 3; ++k)
        if (separated(std::min({v[0][k], v[1][k], v[2][k]}), std::max({v[0][k], v[1][k], v[2][k]}), h[k]))
            return false;
    const Vec3 e[3] = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
    auto separatedOn = [&](const Vec3 &axis) {
        if (axis.x() == 0.0 && axis.y() == 0.0 && axis.z() == 0.0)
            return false;  // a zero axis separates nothing
        const double p0 = axis.dot(v[0]), p1 = axis.dot(v[1]), p2 = axis.dot(v[2]);
        return separated(std::min({p0, p1, p2}), std::max({p0, p1, p2}), h.dot(axis.cwiseAbs()));
    };
    // The triangle's plane.
    if (separatedOn(e[0].cross(e[1])))
        return false;
    // Edge x box-axis cross products.
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k)
            if (separatedOn(e[i].cross(Vec3::Unit(k))))
                return false;
    return true;
}

bool errt::MeshImporter::triangleMeetsOpenSquare(const Vec3 &a, const Vec3 &b, const Vec3 &c, int axis, double level,
                                                 const Vec3 &center, double halfSize)
{
    const Vec3 *v[3] = {&a, &b, &c};
    const double d[3] = {a[axis] - level, b[axis] - level, c[axis] - level};
    if ((d[0] > 0 && d[1] > 0 && d[2] > 0) || (d[0] < 0 && d[1] < 0 && d[2] < 0))
        return false;
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;
    auto planar = [&](const Vec3 &p) { return Eigen::Vector2d(p[u] - center[u], p[w] - center[w]); };
    std::array<Eigen::Vector2d, 3> pts;
    std::size_t n = 0;
    if (d[0] == 0 && d[1] == 0 && d[2] == 0)
    {
        for (int i = 0; i < 3; ++i)
            pts[n++] = planar(*v[i]);  // the triangle lies in the face's plane
        return meets2d(pts, n, halfSize);
    }
    // The triangle cuts the plane in a segment (or touches it in a point): its vertices on the plane and the
    // crossings of its edges whose ends lie strictly on opposite sides.
    for (int i = 0; i < 3 && n < 3; ++i)
    {
        if (d[i] == 0)
            pts[n++] = planar(*v[i]);
        const int j = (i + 1) % 3;
        if ((d[i] < 0 && d[j] > 0) || (d[i] > 0 && d[j] < 0))
            pts[n++] = planar(*v[i] + (*v[j] - *v[i]) * (d[i] / (d[i] - d[j])));
    }
    if (n == 3)
        n = 2;  // cannot happen for a plane cut (at most two distinct points); keep the segment's ends
    return n > 0 && meets2d(pts, n, halfSize);
}

errt::World errt::MeshImporter::fromTriangles(const std::vector<Triangle> &triangles, const Options &options,
                                              const std::string &name, Report *reportOut)
{
    const std::string where = "MeshImporter: '" + name + "'";
    if (!(options.resolution > 0.0) || !std::isfinite(options.resolution))
        throw Exception(where + ": resolution " + numberText(options.resolution) + " must be positive and finite");
    if (!(options.scale > 0.0) || !std::isfinite(options.scale))
        throw Exception(where + ": scale " + numberText(options.scale) + " must be positive and finite");
    if (options.padding < 0 || options.padding > 16)
        throw Exception(where + ": padding " + std::to_string(options.padding) + " must lie in [0, 16] voxels");
    if (!std::isfinite(options.startClearance) || options.startClearance < 0.0)
        throw Exception(where + ": startClearance " + numberText(options.startClearance) + " must be finite and >= 0");
    if (options.start && !options.start->allFinite())
        throw Exception(where + ": the start must be a finite point");

    Report local;
    Report &report = reportOut ? *reportOut : local;
    const std::string keepSource = report.source.empty() ? name : report.source;
    const std::uint64_t keepMeshes = report.meshes, keepOther = report.otherPrimitives;
    report = Report{};
    report.source = keepSource;
    report.meshes = keepMeshes;
    report.otherPrimitives = keepOther;
    report.triangles = triangles.size();
    if (triangles.empty())
        throw Exception(where + " holds no triangles" +
                        (report.otherPrimitives > 0
                             ? " (only " + std::to_string(report.otherPrimitives) + " point or line primitives)"
                             : std::string()));

    // Vertices in voxel units (metres / resolution), snapped onto voxel boundaries they lie within kSnap of.
    const double res = options.resolution;
    std::vector<Triangle> kept;
    kept.reserve(triangles.size());
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const Triangle &t : triangles)
    {
        Triangle s;
        for (int k = 0; k < 3; ++k)
            s[k] = (t[k] * (options.scale / res)).unaryExpr([](double x) { return snap(x); });
        if (isDegenerate(s[0], s[1], s[2]))
        {
            ++report.degenerateTriangles;
            continue;
        }
        for (int k = 0; k < 3; ++k)
        {
            lo = lo.cwiseMin(s[k]);
            hi = hi.cwiseMax(s[k]);
        }
        kept.push_back(s);
    }
    if (report.degenerateTriangles > 0)
        OMPL_WARN("%s: dropped %llu of %llu triangles as degenerate (zero area or non-finite vertices)", where.c_str(),
                  static_cast<unsigned long long>(report.degenerateTriangles),
                  static_cast<unsigned long long>(report.triangles));
    if (kept.empty())
        throw Exception(where + ": all " + std::to_string(report.triangles) +
                        " triangles are degenerate (zero area or non-finite vertices)");
    report.meshBounds.min = lo * res;
    report.meshBounds.max = hi * res;

    // The grid: the mesh's box rounded out to whole voxels, plus the padding; at least one voxel per axis.
    Eigen::Vector3i dims;
    Vec3 origin;  // in voxel units (integers)
    long double total = 1;
    for (int a = 0; a < 3; ++a)
    {
        const double first = std::floor(lo[a]) - options.padding;
        double last = std::ceil(hi[a]) + options.padding;
        if (last <= first)
            last = first + 1;
        const double n = last - first;
        if (!(n < 65536.0) || std::abs(first) > 1e9)
            throw Exception(where + ": the mesh spans " + numberText(n) + " voxels of " + numberText(res) +
                            " m along axis " + std::to_string(a) + " (OctoMap holds at most 65536)");
        dims[a] = static_cast<int>(n);
        origin[a] = first;
        total *= n;
    }
    if (total > static_cast<long double>(options.maxVoxels) || total >= 4294967296.0L)
        throw Exception(where + ": a grid of " + std::to_string(dims.x()) + " x " + std::to_string(dims.y()) + " x " +
                        std::to_string(dims.z()) + " voxels at " + numberText(res) + " m exceeds maxVoxels " +
                        std::to_string(options.maxVoxels) + "; use a coarser resolution or raise the limit");
    // The world it becomes must fit World's limit too: checked before the voxelisation spends time and memory.
    if (total > static_cast<long double>(World::kMaxVoxels))
        throw Exception(where + ": a grid of " + std::to_string(dims.x()) + " x " + std::to_string(dims.y()) + " x " +
                        std::to_string(dims.z()) + " voxels at " + numberText(res) + " m is more than the " +
                        std::to_string(World::kMaxVoxels) + " voxels a world may hold; use a coarser resolution");
    report.dims = dims;
    report.gridBounds.min = origin * res;
    report.gridBounds.max = (origin + dims.cast<double>()) * res;
    for (Triangle &t : kept)
        for (Vec3 &p : t)
            p -= origin;  // exact: both are (snapped) multiples of one voxel of moderate size

    const std::size_t sx = 1, sy = static_cast<std::size_t>(dims.x()),
                      sz = static_cast<std::size_t>(dims.x()) * static_cast<std::size_t>(dims.y());
    const std::size_t stride[3] = {sx, sy, sz};
    const std::size_t size = sz * static_cast<std::size_t>(dims.z());
    std::vector<std::uint8_t> flags(size, 0);
    auto index = [&](int x, int y, int z) {
        return static_cast<std::size_t>(x) * sx + static_cast<std::size_t>(y) * sy + static_cast<std::size_t>(z) * sz;
    };

    // Pass 1: surface voxels. Only voxels in the triangle's box can meet it: voxel i's open interval (i, i+1)
    // meets [tmin, tmax] when floor(tmin) <= i <= ceil(tmax) - 1.
    const Vec3 half = Vec3::Constant(0.5);
    for (const Triangle &t : kept)
    {
        const Vec3 tmin = t[0].cwiseMin(t[1]).cwiseMin(t[2]), tmax = t[0].cwiseMax(t[1]).cwiseMax(t[2]);
        Eigen::Vector3i a, b;
        for (int k = 0; k < 3; ++k)
        {
            a[k] = std::max(0, static_cast<int>(std::floor(tmin[k])));
            b[k] = std::min(dims[k] - 1, static_cast<int>(std::ceil(tmax[k])) - 1);
        }
        for (int z = a.z(); z <= b.z(); ++z)
            for (int y = a.y(); y <= b.y(); ++y)
                for (int x = a.x(); x <= b.x(); ++x)
                {
                    std::uint8_t &f = flags[index(x, y, z)];
                    if (!(f & kSurface) &&
                        triangleMeetsOpenBox(t[0], t[1], t[2], Vec3(x + 0.5, y + 0.5, z + 0.5), half))
                        f |= kSurface;
                }
    }
    // Pass 2: blocked faces of non-surface voxels. The face between voxels k-1 and k along an axis lies at level
    // k; the triangle reaches it when tmin <= k <= tmax. Levels 0 and dims are the grid's outer faces: a region
    // whose outer faces are all blocked (or that never touches them) is enclosed by the mesh.
    for (const Triangle &t : kept)
    {
        const Vec3 tmin = t[0].cwiseMin(t[1]).cwiseMin(t[2]), tmax = t[0].cwiseMax(t[1]).cwiseMax(t[2]);
        for (int axis = 0; axis < 3; ++axis)
        {
            const int u = (axis + 1) % 3, w = (axis + 2) % 3;
            const int k0 = std::max(0, static_cast<int>(std::ceil(tmin[axis])));
            const int k1 = std::min(dims[axis], static_cast<int>(std::floor(tmax[axis])));
            const int u0 = std::max(0, static_cast<int>(std::floor(tmin[u])));
            const int u1 = std::min(dims[u] - 1, static_cast<int>(std::ceil(tmax[u])) - 1);
            const int w0 = std::max(0, static_cast<int>(std::floor(tmin[w])));
            const int w1 = std::min(dims[w] - 1, static_cast<int>(std::ceil(tmax[w])) - 1);
            for (int k = k0; k <= k1; ++k)
                for (int j = w0; j <= w1; ++j)
                    for (int i = u0; i <= u1; ++i)
                    {
                        // The face is stored on the voxel below it (bit +axis), or for level 0 on the voxel
                        // above it (bit -axis).
                        Eigen::Vector3i v;
                        v[axis] = k == 0 ? 0 : k - 1;
                        v[u] = i;
                        v[w] = j;
                        const std::size_t at = index(v.x(), v.y(), v.z());
                        const auto bit = static_cast<std::uint8_t>(k == 0 ? kOuterLowX << axis : kBlockedX << axis);
                        std::uint8_t &f = flags[at];
                        if ((f & (kSurface | bit)) ||
                            (k > 0 && k < dims[axis] && (flags[at + stride[axis]] & kSurface)))
                            continue;
                        if (triangleMeetsOpenSquare(t[0], t[1], t[2], axis, k, v.cast<double>() + half, 0.5))
                        {
                            f |= bit;
                            ++report.blockedFaces;
                        }
                    }
        }
    }
    for (std::uint8_t f : flags)
        report.surfaceVoxels += (f & kSurface) ? 1 : 0;

    // 6-connected flood fill through non-surface voxels and unblocked faces, marking @p mark. Returns the number
    // of voxels reached and whether the region reaches an unblocked outer face of the grid.
    std::vector<std::uint32_t> stack;
    auto fill = [&](std::size_t seed, std::uint8_t mark, std::vector<std::uint32_t> *members) {
        std::pair<std::uint64_t, bool> result{0, false};
        flags[seed] |= mark;
        stack.assign(1, static_cast<std::uint32_t>(seed));
        while (!stack.empty())
        {
            const std::size_t i = stack.back();
            stack.pop_back();
            ++result.first;
            if (members)
                members->push_back(static_cast<std::uint32_t>(i));
            const int x = static_cast<int>(i % sy), y = static_cast<int>((i / sy) % dims.y()),
                      z = static_cast<int>(i / sz);
            const int c[3] = {x, y, z};
            for (int a = 0; a < 3; ++a)
            {
                const auto bit = static_cast<std::uint8_t>(kBlockedX << a);
                // An unblocked outer face: the region would continue outside the grid.
                if ((c[a] == 0 && !(flags[i] & (kOuterLowX << a))) || (c[a] == dims[a] - 1 && !(flags[i] & bit)))
                    result.second = true;
                if (c[a] + 1 < dims[a] && !(flags[i] & bit))
                {
                    const std::size_t n = i + stride[a];
                    if (!(flags[n] & (kSurface | mark)))
                    {
                        flags[n] |= mark;
                        stack.push_back(static_cast<std::uint32_t>(n));
                    }
                }
                if (c[a] > 0)
                {
                    const std::size_t n = i - stride[a];
                    if (!(flags[n] & (kSurface | mark | bit)))
                    {
                        flags[n] |= mark;
                        stack.push_back(static_cast<std::uint32_t>(n));
                    }
                }
            }
        }
        return result;
    };

    std::size_t seed = 0;
    std::optional<Vec3> start = options.start;
    const Vec3 gridMin = report.gridBounds.min, gridMax = report.gridBounds.max;
    if (start)
    {
        // The same arithmetic as OctoMap's coordToKey (floor(p * (1 / resolution))), so the voxel is the world's.
        const Vec3 s = *start * (1.0 / res) - origin;
        const Eigen::Vector3i v(static_cast<int>(std::floor(std::clamp(s.x(), -1.0, 1e9))),
                                static_cast<int>(std::floor(std::clamp(s.y(), -1.0, 1e9))),
                                static_cast<int>(std::floor(std::clamp(s.z(), -1.0, 1e9))));
        if ((v.array() < 0).any() || (v.array() >= dims.array()).any())
            throw Exception(where + ": the start " + pointText(*start) + " lies outside the voxelised box " +
                            pointText(gridMin) + " - " + pointText(gridMax) + " (the mesh's box padded by " +
                            std::to_string(options.padding) + " voxels)");
        seed = index(v.x(), v.y(), v.z());
        if (flags[seed] & kSurface)
            throw Exception(where + ": the start " + pointText(*start) +
                            " lies in a voxel the mesh surface passes through (inside an obstacle); choose a point "
                            "at least one voxel from the surface");
    }
    else
    {
        // Default: the largest region enclosed by the mesh (a component with no unblocked outer face).
        std::uint64_t best = 0;
        bool found = false;
        for (std::size_t i = 0; i < size; ++i)
            if (!(flags[i] & (kSurface | kSeen)))
            {
                const auto [count, border] = fill(i, kSeen, nullptr);
                if (!border && count > best)
                {
                    best = count;
                    seed = i;
                    found = true;
                }
            }
        if (!found)
            throw Exception(where + " encloses no free space at " + numberText(res) +
                            " m (every region reaches the box's border: the mesh is open or has holes); give a start");
    }
    std::vector<std::uint32_t> members;
    for (std::uint8_t &f : flags)
        f &= static_cast<std::uint8_t>(~kSeen);
    const auto [freeCount, border] = fill(seed, kSeen, &members);
    report.freeVoxels = freeCount;
    report.occupiedVoxels = size - freeCount;
    report.reachesBorder = border;
    if (border)
        OMPL_DEBUG("%s: the free space reaches the border of the voxelised box (open mesh or a start outside it)",
                   where.c_str());

    VoxelGrid grid(origin * res, res, dims, VoxelState::Occupied);
    std::vector<std::uint8_t> &states = grid.data();
    for (std::uint32_t i : members)
        states[i] = static_cast<std::uint8_t>(VoxelState::Free);
    if (!start)
    {
        // The free voxel nearest the centre of the component's box (first in index order on ties), among those
        // startClearance clear of every other voxel along each axis when there are any. A voxel k voxels away along
        // an axis is (k - 0.5) voxels from this centre: the voxels within `reach` can be too close.
        Vec3 cmin = Vec3::Constant(std::numeric_limits<double>::infinity()), cmax = -cmin;
        for (std::uint32_t i : members)
        {
            const Vec3 c = grid.centerOf(grid.voxelAt(i));
            cmin = cmin.cwiseMin(c);
            cmax = cmax.cwiseMax(c);
        }
        const Vec3 mid = 0.5 * (cmin + cmax);
        std::sort(members.begin(), members.end());
        // (No offset needs to reach further than the grid: the clearance is clamped to it before the conversion.)
        const double wanted = std::ceil(options.startClearance / res + 0.5 - 1e-9) - 1.0;
        const int reach = static_cast<int>(std::min(wanted, static_cast<double>(dims.maxCoeff())));
        std::vector<std::uint8_t> crowded;
        if (reach > 0)
        {
            std::vector<std::uint8_t> blocked(states.size());
            for (std::size_t i = 0; i < states.size(); ++i)
                blocked[i] = states[i] != static_cast<std::uint8_t>(VoxelState::Free);
            crowded.resize(states.size());
            detail::windowAny(blocked, crowded, dims, 0, -reach, reach);
            detail::windowAny(crowded, blocked, dims, 1, -reach, reach);
            detail::windowAny(blocked, crowded, dims, 2, -reach, reach);
        }
        for (const bool clearOnly : {true, false})
        {
            double bestDistance = std::numeric_limits<double>::infinity();
            for (std::uint32_t i : members)
            {
                if (clearOnly && !crowded.empty() && crowded[i])
                    continue;
                const Vec3 c = grid.centerOf(grid.voxelAt(i));
                const double dist = (c - mid).squaredNorm();
                if (dist < bestDistance)
                {
                    bestDistance = dist;
                    start = c;
                }
            }
            if (start)
                break;
        }
    }
    report.start = *start;

    std::ostringstream description;
    description << "mesh " << report.source << " resolution=" << res;
    if (options.scale != 1.0)
        description << " scale=" << options.scale;
    description << " triangles=" << report.triangles << " degenerate=" << report.degenerateTriangles;
    try
    {
        return World::fromGrid(grid, start, description.str());
    }
    catch (const Exception &e)
    {
        throw Exception(where + ": " + e.what());
    }
}

errt::World errt::MeshImporter::import(const std::string &path, const Options &options, Report *reportOut)
{
    const std::string where = "MeshImporter: '" + path + "'";
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(status))
        throw Exception("MeshImporter: cannot open '" + path + "': no such file");
    if (!std::filesystem::is_regular_file(status))
        throw Exception(where + " is not a regular file");
    if (std::filesystem::file_size(path, ec) == 0 && !ec)
        throw Exception(where + " is empty (0 bytes), not a mesh file");

    rejectPlyWithoutEndHeader(path, where);

    Assimp::Importer importer;
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);  // keep the file's axes
    const auto readError = [&] {
        std::string message = importer.GetErrorString();
        std::replace_if(
            message.begin(), message.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
        while (!message.empty() && message.back() == ' ')
            message.pop_back();
        return Exception(where + " cannot be read as a mesh: " + (message.empty() ? "unknown error" : message));
    };
    // Read and validate first, triangulate after: assimp 5.2 aborts the process in its triangulation step on a face
    // with no vertex indices (a PLY face list of length 0, or one its reader could not parse; fuzz_mesh_import),
    // and its validation step does not catch them, so they are rejected here in between.
    const aiScene *scene = importer.ReadFile(path, aiProcess_ValidateDataStructure);
    if (!scene)
        throw readError();
    rejectEmptyFaces(*scene, where);
    scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
    if (!scene)
        throw readError();

    Report local;
    Report &report = reportOut ? *reportOut : local;
    report = Report{};
    report.source = std::filesystem::path(path).filename().string();
    const std::vector<Triangle> triangles = sceneTriangles(*scene, report);
    try
    {
        return fromTriangles(triangles, options, report.source, &report);
    }
    catch (const Exception &e)
    {
        // Name the file as given.
        std::string what = e.what();
        const std::string prefix = "MeshImporter: '" + report.source + "'";
        if (what.rfind(prefix, 0) == 0)
            what = where + what.substr(prefix.size());
        throw Exception(what);
    }
}
