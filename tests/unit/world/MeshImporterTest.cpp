#include "WorldTestHelpers.h"

#include <errt/Exception.h>
#include <errt/world/CaveGenerator.h>
#include <errt/world/MeshImporter.h>
#include <errt/world/VoxelGrid.h>
#include <errt/world/World.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using errt::MeshImporter;
using errt::VoxelGrid;
using errt::VoxelState;
using errt::World;
using Vec3 = Eigen::Vector3d;
using Triangle = MeshImporter::Triangle;

namespace
{
    const std::string kMeshDir = ERRT_TEST_MESH_DIR;

    MeshImporter::Options at(double resolution, std::optional<Vec3> start = std::nullopt)
    {
        MeshImporter::Options o;
        o.resolution = resolution;
        o.start = start;
        return o;
    }

    /** Expect @p f to throw errt::Exception with a one-line message containing every fragment. */
    template <typename F>
    void expectError(F &&f, const std::vector<std::string> &fragments)
    {
        try
        {
            f();
            ADD_FAILURE() << "no exception";
        }
        catch (const errt::Exception &e)
        {
            const std::string what = e.what();
            for (const std::string &fragment : fragments)
                EXPECT_NE(what.find(fragment), std::string::npos) << "missing '" << fragment << "' in: " << what;
            EXPECT_EQ(what.find('\n'), std::string::npos) << "message spans lines: " << what;
        }
    }

    /** The 12 triangles of the surface of the box [lo, hi]. */
    std::vector<Triangle> boxSurface(const Vec3 &lo, const Vec3 &hi)
    {
        std::vector<Vec3> v;
        for (int i = 0; i < 8; ++i)
            v.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
        const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {1, 3, 7, 5}, {0, 4, 6, 2}};
        std::vector<Triangle> out;
        for (const auto &q : quads)
        {
            out.push_back({v[q[0]], v[q[1]], v[q[2]]});
            out.push_back({v[q[0]], v[q[2]], v[q[3]]});
        }
        return out;
    }

    /** The room of tests/data/meshes/box_room.*: 6 x 4 x 3 m with a 1 x 1 m pillar at (2.5-3.5, 1.5-2.5). */
    std::vector<Triangle> boxRoom()
    {
        std::vector<Triangle> t = boxSurface(Vec3(0, 0, 0), Vec3(6, 4, 3));
        const std::vector<Triangle> pillar = boxSurface(Vec3(2.5, 1.5, 0), Vec3(3.5, 2.5, 3));
        t.insert(t.end(), pillar.begin(), pillar.end());
        return t;
    }

    // Reference for the open-box test: clip the triangle against the box grown by @p margin on every side
    // (Sutherland-Hodgman) and report whether anything with positive extent is left.
    bool clippedNonEmpty(const Triangle &t, const Vec3 &c, const Vec3 &h, double margin)
    {
        std::vector<Vec3> poly(t.begin(), t.end());
        for (int axis = 0; axis < 3 && !poly.empty(); ++axis)
            for (int side = -1; side <= 1 && !poly.empty(); side += 2)
            {
                const double limit = c[axis] + side * (h[axis] + margin);
                auto inside = [&](const Vec3 &p) { return side < 0 ? p[axis] >= limit : p[axis] <= limit; };
                std::vector<Vec3> out;
                for (std::size_t i = 0; i < poly.size(); ++i)
                {
                    const Vec3 &p = poly[i], &q = poly[(i + 1) % poly.size()];
                    if (inside(p))
                        out.push_back(p);
                    if (inside(p) != inside(q))
                        out.push_back(p + (q - p) * ((limit - p[axis]) / (q[axis] - p[axis])));
                }
                poly = out;
            }
        return !poly.empty();
    }

    // Brute force: barycentric samples of the triangle strictly inside the open box.
    bool sampleInside(const Triangle &t, const Vec3 &c, const Vec3 &h, int n)
    {
        for (int i = 0; i <= n; ++i)
            for (int j = 0; i + j <= n; ++j)
            {
                const double u = double(i) / n, v = double(j) / n;
                const Vec3 p = t[0] + u * (t[1] - t[0]) + v * (t[2] - t[0]);
                if (((p - c).cwiseAbs().array() < h.array()).all())
                    return true;
            }
        return false;
    }

    /** Write the boundary of the free space of @p world (faces between free and non-free voxels) as an OBJ. */
    std::size_t writeBoundaryObj(const World &world, const std::string &path)
    {
        const VoxelGrid g = world.toGrid();
        std::ofstream out(path);
        std::size_t vertices = 0, triangles = 0;
        for (std::size_t i = 0; i < g.size(); ++i)
        {
            const Eigen::Vector3i v = g.voxelAt(i);
            if (g.state(v) != VoxelState::Free)
                continue;
            for (int k = 0; k < 6; ++k)
            {
                Eigen::Vector3i u = v;
                const int axis = k / 2, dir = (k % 2) ? 1 : -1;
                u[axis] += dir;
                if (g.state(u) == VoxelState::Free)
                    continue;
                // The face's four corners.
                const Vec3 lo = g.origin() + v.cast<double>() * g.resolution();
                const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
                Vec3 p0 = lo;
                if (dir > 0)
                    p0[axis] += g.resolution();
                Vec3 p1 = p0, p2 = p0, p3 = p0;
                p1[a1] += g.resolution();
                p2[a1] += g.resolution();
                p2[a2] += g.resolution();
                p3[a2] += g.resolution();
                for (const Vec3 &p : {p0, p1, p2, p3})
                    out << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
                out << "f " << vertices + 1 << " " << vertices + 2 << " " << vertices + 3 << " " << vertices + 4
                    << "\n";
                vertices += 4;
                triangles += 2;
            }
        }
        return triangles;
    }
}  // namespace

// ---------------------------------------------------------------------------------------------------------------
// Overlap tests

TEST(MeshImporterOverlap, OpenBoxHandPickedCases)
{
    const Vec3 c(0.5, 0.5, 0.5), h(0.5, 0.5, 0.5);  // the open unit box (0, 1)^3
    auto meets = [&](const Vec3 &a, const Vec3 &b, const Vec3 &d) {
        return MeshImporter::triangleMeetsOpenBox(a, b, d, c, h);
    };
    // Inside, crossing, covering.
    EXPECT_TRUE(meets(Vec3(0.2, 0.2, 0.5), Vec3(0.8, 0.2, 0.5), Vec3(0.5, 0.8, 0.5)));
    EXPECT_TRUE(meets(Vec3(-5, -5, 0.5), Vec3(5, -5, 0.5), Vec3(0, 5, 0.5)));
    // A large triangle through the box's centre with every vertex far outside (only the plane axis decides).
    EXPECT_TRUE(meets(Vec3(1.5, 0, 0), Vec3(0, 1.5, 0), Vec3(0, 0, 1.5)));
    // The plane x + y + z = 3 touches only the corner (1, 1, 1); 3.1 misses it; 2.9 cuts it.
    EXPECT_FALSE(meets(Vec3(3, 0, 0), Vec3(0, 3, 0), Vec3(0, 0, 3)));
    EXPECT_FALSE(meets(Vec3(3.1, 0, 0), Vec3(0, 3.1, 0), Vec3(0, 0, 3.1)));
    EXPECT_TRUE(meets(Vec3(2.9, 0, 0), Vec3(0, 2.9, 0), Vec3(0, 0, 2.9)));
    // Lying in a face's plane: touching, not overlapping.
    EXPECT_FALSE(meets(Vec3(-1, -1, 0), Vec3(3, -1, 0), Vec3(-1, 3, 0)));
    EXPECT_FALSE(meets(Vec3(-1, -1, 1), Vec3(3, -1, 1), Vec3(-1, 3, 1)));
    EXPECT_TRUE(meets(Vec3(-1, -1, 1e-9), Vec3(3, -1, 1e-9), Vec3(-1, 3, 1e-9)));
    // Touching an edge of the box with an edge or a vertex.
    EXPECT_FALSE(meets(Vec3(1, 1, -1), Vec3(1, 1, 2), Vec3(2, 2, 0)));
    EXPECT_FALSE(meets(Vec3(1, 0.5, 0.5), Vec3(2, 0, 0), Vec3(2, 1, 1)));
    // Disjoint although the bounding boxes overlap (the plane x + y = 2.1 passes beyond the edge x = y = 1), and
    // the same triangle moved to cut the box.
    EXPECT_FALSE(meets(Vec3(1.6, 0.5, 0.5), Vec3(0.5, 1.6, 0.5), Vec3(0.5, 1.6, 0.6)));
    EXPECT_TRUE(meets(Vec3(1.4, 0.5, 0.5), Vec3(0.5, 1.4, 0.5), Vec3(0.5, 1.4, 0.6)));
}

TEST(MeshImporterOverlap, OpenBoxAgreesWithClippingAndSampling)
{
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> coord(-2.0, 2.0), size(0.05, 1.5);
    int hits = 0, misses = 0, sampledHits = 0;
    for (int trial = 0; trial < 20000; ++trial)
    {
        const Vec3 c(coord(rng) * 0.5, coord(rng) * 0.5, coord(rng) * 0.5), h(size(rng), size(rng), size(rng));
        Triangle t{Vec3(coord(rng), coord(rng), coord(rng)), Vec3(coord(rng), coord(rng), coord(rng)),
                   Vec3(coord(rng), coord(rng), coord(rng))};
        if (trial % 4 == 0)  // small triangles near the box's surface
            for (Vec3 &p : t)
                p = c + h.cwiseProduct(Vec3(1.0, 0.3, -0.2)) + 0.3 * (p - c).normalized() * size(rng);
        const bool sat = MeshImporter::triangleMeetsOpenBox(t[0], t[1], t[2], c, h);
        // Clipping against the box shrunk by a hair must imply overlap; against the grown box, its absence
        // must imply no overlap. In between (touching within 1e-9) either answer is exact enough.
        if (clippedNonEmpty(t, c, h, -1e-9))
        {
            EXPECT_TRUE(sat) << "trial " << trial;
            ++hits;
        }
        else if (!clippedNonEmpty(t, c, h, 1e-9))
        {
            EXPECT_FALSE(sat) << "trial " << trial;
            ++misses;
        }
        if (sampleInside(t, c, h, 30))
        {
            EXPECT_TRUE(sat) << "a sample of the triangle lies inside the box, trial " << trial;
            ++sampledHits;
        }
    }
    // Both outcomes occur often enough to make the comparison meaningful.
    EXPECT_GT(hits, 2000);
    EXPECT_GT(misses, 2000);
    EXPECT_GT(sampledHits, 1000);
}

TEST(MeshImporterOverlap, OpenSquare)
{
    // The face x = 1 between voxels (0, 0, 0) and (1, 0, 0): open square 0 < y, z < 1.
    const Vec3 c(1, 0.5, 0.5);
    auto meets = [&](const Vec3 &a, const Vec3 &b, const Vec3 &d) {
        return MeshImporter::triangleMeetsOpenSquare(a, b, d, 0, 1.0, c, 0.5);
    };
    // In the plane: covering, inside, only sharing an edge or a corner, outside.
    EXPECT_TRUE(meets(Vec3(1, -1, -1), Vec3(1, 3, -1), Vec3(1, -1, 3)));
    EXPECT_TRUE(meets(Vec3(1, 0.4, 0.4), Vec3(1, 0.6, 0.4), Vec3(1, 0.5, 0.6)));
    EXPECT_FALSE(meets(Vec3(1, 1, -1), Vec3(1, 1, 3), Vec3(1, 2, 0)));
    EXPECT_FALSE(meets(Vec3(1, 1, 1), Vec3(1, 2, 1), Vec3(1, 1, 2)));
    EXPECT_FALSE(meets(Vec3(1, 1.5, 0), Vec3(1, 2, 0), Vec3(1, 1.5, 1)));
    // The plane y = 0 (a wall) only touches the square's edge: it must not block the face.
    EXPECT_FALSE(meets(Vec3(0, 0, 0), Vec3(6, 0, 0), Vec3(0, 0, 3)));
    // Crossing the plane: through the square's interior, along its edge, beside it.
    EXPECT_TRUE(meets(Vec3(0, 0.5, -1), Vec3(2, 0.5, -1), Vec3(1, 0.5, 3)));
    EXPECT_FALSE(meets(Vec3(0, 1, -1), Vec3(2, 1, -1), Vec3(1, 1, 3)));
    EXPECT_FALSE(meets(Vec3(0, 1.2, -1), Vec3(2, 1.2, -1), Vec3(1, 1.2, 3)));
    // One vertex on the plane inside the square, the rest on one side; and a triangle off the plane.
    EXPECT_TRUE(meets(Vec3(1, 0.5, 0.5), Vec3(2, 0, 0), Vec3(2, 1, 1)));
    EXPECT_FALSE(meets(Vec3(1.1, 0.5, 0.5), Vec3(2, 0, 0), Vec3(2, 1, 1)));
    // An edge on the plane crossing the square.
    EXPECT_TRUE(meets(Vec3(1, -1, 0.5), Vec3(1, 2, 0.5), Vec3(3, 0, 0)));
}

// ---------------------------------------------------------------------------------------------------------------
// Voxelisation of the box room (counts by hand)

TEST(MeshImporter, BoxRoomAtOneMetre)
{
    // 1 m: the room's faces lie on voxel boundaries, the pillar's sides (x = 2.5, 3.5, y = 1.5, 2.5) cut the
    // voxels x in [2, 4), y in [1, 3): 2 x 2 x 3 = 12 surface voxels. Free: 6 * 4 * 3 - 12 = 60 of the padded
    // grid's 8 * 6 * 5 = 240 voxels.
    for (const std::string file : {"box_room.stl", "box_room.obj"})
    {
        MeshImporter::Report r;
        const World w = MeshImporter::import(kMeshDir + "/" + file, at(1.0), &r);
        EXPECT_EQ(r.triangles, 24u) << file;
        EXPECT_EQ(r.degenerateTriangles, 0u);
        EXPECT_EQ(r.surfaceVoxels, 12u);
        EXPECT_EQ(r.freeVoxels, 60u);
        EXPECT_EQ(r.occupiedVoxels, 180u);
        EXPECT_FALSE(r.reachesBorder);
        EXPECT_EQ(r.dims, Eigen::Vector3i(8, 6, 5));
        EXPECT_TRUE(r.meshBounds.min.isApprox(Vec3(0, 0, 0)) && r.meshBounds.max.isApprox(Vec3(6, 4, 3)));
        EXPECT_EQ(w.counts().free, 60u);
        EXPECT_EQ(w.counts().occupied, 180u);
        EXPECT_TRUE(w.bounds().min.isApprox(Vec3(-1, -1, -1)) && w.bounds().max.isApprox(Vec3(7, 5, 4)));
        EXPECT_DOUBLE_EQ(w.resolution(), 1.0);
        // Default start: the enclosed region's voxel nearest its box centre (3, 2, 1.5); eight tie at distance^2
        // 2.5, the first in index order is (2.5, 0.5, 1.5).
        ASSERT_TRUE(w.start());
        EXPECT_TRUE(w.start()->isApprox(Vec3(2.5, 0.5, 1.5))) << w.start()->transpose();
        EXPECT_NE(w.description().find(file), std::string::npos);
        EXPECT_NE(w.description().find("triangles=24"), std::string::npos);
        // Every room voxel off the pillar is free; the pillar, the walls' outside and the padding are not.
        for (double x = 0.5; x < 6; x += 1)
            for (double y = 0.5; y < 4; y += 1)
                for (double z = 0.5; z < 3; z += 1)
                {
                    const bool pillar = x > 1.9 && x < 4.1 && y > 0.9 && y < 3.1;
                    EXPECT_EQ(w.isFree(Vec3(x, y, z)), !pillar) << x << " " << y << " " << z;
                }
        EXPECT_FALSE(w.isFree(Vec3(-0.5, 2, 1.5)));
        EXPECT_FALSE(w.isFree(Vec3(6.5, 2, 1.5)));
        EXPECT_FALSE(w.isFree(Vec3(3, 2, 3.5)));
    }
}

TEST(MeshImporter, BoxRoomAtHalfMetre)
{
    // 0.5 m: every face lies on voxel boundaries. Room 12 * 8 * 6 = 576 voxels, pillar 2 * 2 * 6 = 24 of them:
    // 552 free of 14 * 10 * 8 = 1120. No voxel is cut by the surface.
    MeshImporter::Report r;
    const World w = MeshImporter::import(kMeshDir + "/box_room.stl", at(0.5), &r);
    EXPECT_EQ(r.surfaceVoxels, 0u);
    EXPECT_EQ(r.freeVoxels, 552u);
    EXPECT_EQ(r.occupiedVoxels, 1120u - 552u);
    EXPECT_EQ(r.dims, Eigen::Vector3i(14, 10, 8));
    EXPECT_GT(r.blockedFaces, 0u);
    EXPECT_EQ(w.counts().free, 552u);
    // The default start picks the room (552 voxels), not the pillar's inside (24), and keeps 0.5 m from everything
    // along each axis (Options::startClearance): the voxel nearest the room's centre, (2.75, 1.25, 1.25), is 0.25 m
    // from the pillar, too close for the missions' 0.4 m robot.
    ASSERT_TRUE(w.start());
    EXPECT_TRUE(w.start()->isApprox(Vec3(2.75, 0.75, 1.25))) << w.start()->transpose();
    auto clearAround = [](const World &world, const Vec3 &c, double h) {
        for (double dx : {-h, 0.0, h})
            for (double dy : {-h, 0.0, h})
                for (double dz : {-h, 0.0, h})
                    if (!world.isFree(c + Vec3(dx, dy, dz)))
                        return false;
        return true;
    };
    EXPECT_TRUE(clearAround(w, *w.start(), 0.49));
    MeshImporter::Options nearest = at(0.5);
    nearest.startClearance = 0.0;
    const World w0 = MeshImporter::import(kMeshDir + "/box_room.stl", nearest);
    ASSERT_TRUE(w0.start());
    EXPECT_TRUE(w0.start()->isApprox(Vec3(2.75, 1.25, 1.25))) << w0.start()->transpose();
    EXPECT_FALSE(clearAround(w0, *w0.start(), 0.49));
    // A clearance no voxel has: the nearest voxel after all.
    MeshImporter::Options wide = at(0.5);
    wide.startClearance = 10.0;
    const World w10 = MeshImporter::import(kMeshDir + "/box_room.stl", wide);
    ASSERT_TRUE(w10.start());
    EXPECT_TRUE(w10.start()->isApprox(Vec3(2.75, 1.25, 1.25))) << w10.start()->transpose();
    for (const double bad : {-0.1, std::numeric_limits<double>::quiet_NaN()})
    {
        MeshImporter::Options o = at(0.5);
        o.startClearance = bad;
        expectError([&] { MeshImporter::import(kMeshDir + "/box_room.stl", o); }, {"startClearance"});
    }
    // The pillar is occupied, its surroundings free.
    for (const Vec3 &p : {Vec3(2.75, 1.75, 0.25), Vec3(3.25, 2.25, 1.5), Vec3(3.0, 2.0, 2.75)})
        EXPECT_FALSE(w.isFree(p)) << p.transpose();
    for (const Vec3 &p : {Vec3(2.25, 1.75, 0.25), Vec3(3.75, 2.25, 1.5), Vec3(3.0, 1.25, 2.75), Vec3(0.25, 0.25, 0.25),
                          Vec3(5.75, 3.75, 2.75)})
        EXPECT_TRUE(w.isFree(p)) << p.transpose();
    EXPECT_FALSE(w.isFree(Vec3(-0.25, 2, 1.5)));
    // Same from the OBJ (quads, triangulated by assimp).
    MeshImporter::Report r2;
    MeshImporter::import(kMeshDir + "/box_room.obj", at(0.5), &r2);
    EXPECT_EQ(r2.freeVoxels, 552u);
    EXPECT_EQ(r2.triangles, 24u);
}

TEST(MeshImporter, StartDecidesTheSide)
{
    const std::vector<Triangle> room = boxRoom();
    // Inside the pillar at 0.5 m (no voxel of it is cut): its 24 voxels are the free space. The importer does not
    // use triangle orientation, so it cannot tell a solid's inside from a room (documented).
    MeshImporter::Report r;
    MeshImporter::fromTriangles(room, at(0.5, Vec3(3.1, 2.1, 1.6)), "room", &r);
    EXPECT_EQ(r.freeVoxels, 24u);
    EXPECT_FALSE(r.reachesBorder);
    // In the padding outside the room: the shell of 8 * 6 * 5 - 6 * 4 * 3 = 168 voxels at 1 m, reaching the border.
    MeshImporter::fromTriangles(room, at(1.0, Vec3(-0.5, -0.5, -0.5)), "room", &r);
    EXPECT_EQ(r.freeVoxels, 168u);
    EXPECT_TRUE(r.reachesBorder);
    // An explicit start is kept as given.
    const World w = MeshImporter::fromTriangles(room, at(1.0, Vec3(0.2, 0.3, 0.4)), "room", &r);
    EXPECT_TRUE(w.start()->isApprox(Vec3(0.2, 0.3, 0.4)));
    EXPECT_EQ(r.freeVoxels, 60u);
    // Without padding the room fills the grid; its walls cover the grid's outer faces, so it is still enclosed
    // (and the default start finds it).
    MeshImporter::Options o = at(1.0);
    o.padding = 0;
    MeshImporter::fromTriangles(room, o, "room", &r);
    EXPECT_EQ(r.dims, Eigen::Vector3i(6, 4, 3));
    EXPECT_EQ(r.freeVoxels, 60u);
    EXPECT_FALSE(r.reachesBorder);
    // Without a ceiling the room is open.
    std::vector<Triangle> open = room;
    open.erase(open.begin() + 2, open.begin() + 4);  // the top face (z = 3) of the room
    o.start = Vec3(0.5, 0.5, 0.5);
    MeshImporter::fromTriangles(open, o, "open", &r);
    EXPECT_EQ(r.freeVoxels, 60u);
    EXPECT_TRUE(r.reachesBorder);
    o.start.reset();
    expectError([&] { MeshImporter::fromTriangles(open, o, "open"); }, {"encloses no free space"});
}

TEST(MeshImporter, StartErrors)
{
    const std::vector<Triangle> room = boxRoom();
    // In the pillar at 1 m: a surface voxel.
    expectError([&] { MeshImporter::fromTriangles(room, at(1.0, Vec3(3, 2, 1.5)), "room"); },
                {"'room'", "start (3, 2, 1.5)", "inside an obstacle"});
    // Outside the padded box, and on its far face.
    expectError([&] { MeshImporter::fromTriangles(room, at(1.0, Vec3(10, 2, 1.5)), "room"); },
                {"start (10, 2, 1.5)", "outside the voxelised box (-1, -1, -1) - (7, 5, 4)"});
    expectError([&] { MeshImporter::fromTriangles(room, at(1.0, Vec3(7, 2, 1.5)), "room"); }, {"outside"});
    expectError([&] { MeshImporter::fromTriangles(room, at(1.0, Vec3(1, -1.5, 1)), "room"); }, {"outside"});
    for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
        expectError([&] { MeshImporter::fromTriangles(room, at(1.0, Vec3(1, bad, 1)), "room"); },
                    {"start must be a finite point"});
    // From a file the message names the file.
    expectError([&] { MeshImporter::import(kMeshDir + "/box_room.stl", at(1.0, Vec3(3, 2, 1.5))); },
                {kMeshDir + "/box_room.stl", "inside an obstacle"});
}

TEST(MeshImporter, OpenMeshNeedsAStart)
{
    // A floor alone encloses nothing: with no start it is an error; with one, the space above the floor (and below
    // it) inside the padded box is free.
    const std::vector<Triangle> floor = {{Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(4, 4, 0)},
                                         {Vec3(0, 0, 0), Vec3(4, 4, 0), Vec3(0, 4, 0)}};
    expectError([&] { MeshImporter::fromTriangles(floor, at(1.0), "floor"); }, {"encloses no free space", "start"});
    MeshImporter::Report r;
    MeshImporter::fromTriangles(floor, at(1.0, Vec3(2, 2, 0.5)), "floor", &r);
    EXPECT_EQ(r.dims, Eigen::Vector3i(6, 6, 2));
    // The floor blocks the 4 x 4 faces between z = -1..0 and 0..1 inside it; around it the two layers connect.
    EXPECT_EQ(r.blockedFaces, 16u);
    EXPECT_EQ(r.freeVoxels, 72u);
    EXPECT_TRUE(r.reachesBorder);
}

TEST(MeshImporter, ClosedMeshDoesNotLeakAtAnyOffsetOrRotation)
{
    // The room moved off the voxel lattice and rotated: the fill from inside never reaches the border, and the
    // free volume lies between the room shrunk by two voxel diagonals and the room itself.
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> offset(-3.0, 3.0), angle(0.0, 2.0 * M_PI);
    for (int trial = 0; trial < 30; ++trial)
    {
        const double res = trial % 2 ? 0.25 : 0.5;
        const Eigen::Matrix3d rot =
            trial < 10 ? Eigen::Matrix3d::Identity() : Eigen::AngleAxisd(angle(rng), Vec3::UnitZ()).toRotationMatrix();
        const Vec3 shift(offset(rng), offset(rng), offset(rng));
        std::vector<Triangle> room = boxSurface(Vec3(0, 0, 0), Vec3(6, 4, 3));
        for (Triangle &t : room)
            for (Vec3 &p : t)
                p = rot * p + shift;
        MeshImporter::Report r;
        const World w = MeshImporter::fromTriangles(room, at(res, rot * Vec3(3, 2, 1.5) + shift), "room", &r);
        EXPECT_FALSE(r.reachesBorder) << "trial " << trial;
        const double volume = static_cast<double>(r.freeVoxels) * res * res * res;
        const double d = 2.0 * std::sqrt(3.0) * res;
        EXPECT_LE(volume, 72.0 + 1e-9) << "trial " << trial;
        EXPECT_GE(volume, (6 - d) * (4 - d) * (3 - d)) << "trial " << trial;
        EXPECT_EQ(w.counts().free, r.freeVoxels);
    }
}

TEST(MeshImporter, CaveBoundaryRoundTrip)
{
    // The paper cave's free-space boundary as a mesh: importing it from the cave's start gives the cave back at
    // 1 m, and every voxel split in eight at 0.5 m.
    const errt::test::TempDir dir;
    const World cave = errt::CaveGenerator(errt::CaveOptions::paperCave(1)).generate();
    const std::string obj = dir.file("cave.obj");
    const std::size_t triangles = writeBoundaryObj(cave, obj);
    EXPECT_GT(triangles, 1000u);
    for (double res : {1.0, 0.5})
    {
        MeshImporter::Report r;
        const World w = MeshImporter::import(obj, at(res, *cave.start()), &r);
        EXPECT_EQ(r.triangles, triangles);
        EXPECT_EQ(r.surfaceVoxels, 0u);
        EXPECT_FALSE(r.reachesBorder);
        const double k = 1.0 / (res * res * res);
        EXPECT_EQ(static_cast<double>(w.counts().free), k * static_cast<double>(cave.counts().free));
        const VoxelGrid g = w.toGrid();
        for (std::size_t i = 0; i < g.size(); ++i)
        {
            const Vec3 c = g.centerOf(g.voxelAt(i));
            ASSERT_EQ(g.state(g.voxelAt(i)), cave.state(c)) << "res " << res << " at " << c.transpose();
        }
    }
}

TEST(MeshImporter, ScaleAndPadding)
{
    MeshImporter::Options o = at(0.5);
    o.scale = 0.5;  // the room becomes 3 x 2 x 1.5 m; at 0.5 m voxels it is the 1 m case
    MeshImporter::Report r;
    const World w = MeshImporter::import(kMeshDir + "/box_room.obj", o, &r);
    EXPECT_EQ(r.freeVoxels, 60u);
    EXPECT_TRUE(r.meshBounds.max.isApprox(Vec3(3, 2, 1.5)));
    EXPECT_NE(w.description().find("scale=0.5"), std::string::npos);
    o = at(1.0);
    o.padding = 3;
    MeshImporter::fromTriangles(boxRoom(), o, "room", &r);
    EXPECT_EQ(r.dims, Eigen::Vector3i(12, 10, 9));
    EXPECT_EQ(r.freeVoxels, 60u);
}

TEST(MeshImporter, DegenerateTrianglesAreDroppedAndCounted)
{
    // The file: the room's 12 triangles plus a repeated vertex, three collinear points and three equal points.
    MeshImporter::Report r;
    const World w = MeshImporter::import(kMeshDir + "/degenerate.obj", at(1.0), &r);
    EXPECT_EQ(r.triangles, 15u);
    EXPECT_EQ(r.degenerateTriangles, 3u);
    EXPECT_EQ(r.freeVoxels, 72u);
    EXPECT_NE(w.description().find("degenerate=3"), std::string::npos);
    // Non-finite and zero-area triangles given directly.
    std::vector<Triangle> t = boxSurface(Vec3(0, 0, 0), Vec3(2, 2, 2));
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    t.push_back({Vec3(nan, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)});
    t.push_back({Vec3(inf, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)});
    t.push_back({Vec3(1e300, 0, 0), Vec3(-1e300, 1e300, 0), Vec3(0, -1e300, 1e300)});  // overflowing area
    t.push_back({Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(2, 2, 2)});
    t.push_back({Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(1, 1, 1 + 1e-14)});  // a sliver of relative area 1e-14
    MeshImporter::fromTriangles(t, at(1.0), "box", &r);
    EXPECT_EQ(r.triangles, 17u);
    EXPECT_EQ(r.degenerateTriangles, 5u);
    EXPECT_EQ(r.freeVoxels, 8u);
    EXPECT_TRUE(r.meshBounds.max.isApprox(Vec3(2, 2, 2)));
    // Nothing but degenerate triangles.
    const std::vector<Triangle> bad(t.end() - 5, t.end());
    expectError([&] { MeshImporter::fromTriangles(bad, at(1.0), "bad"); }, {"'bad'", "all 5 triangles are degenerate"});
}

TEST(MeshImporter, FileErrors)
{
    const errt::test::TempDir dir;
    expectError([&] { MeshImporter::import(dir.file("missing.stl"), at(1.0)); },
                {dir.file("missing.stl"), "no such file"});
    expectError([&] { MeshImporter::import(kMeshDir, at(1.0)); }, {"not a regular file"});
    errt::test::writeBytes(dir.file("empty.stl"), "");
    expectError([&] { MeshImporter::import(dir.file("empty.stl"), at(1.0)); }, {"empty.stl", "is empty"});
    // A binary STL whose header announces 1000 facets but holds 120 bytes.
    expectError([&] { MeshImporter::import(kMeshDir + "/truncated.stl", at(1.0)); },
                {"truncated.stl", "cannot be read as a mesh: "});
    errt::test::writeBytes(dir.file("garbage.ply"), "ply\nformat nonsense\n\x01\x02\x03");
    expectError([&] { MeshImporter::import(dir.file("garbage.ply"), at(1.0)); },
                {"garbage.ply", "cannot be read as a mesh"});
    // PLY headers without an `end_header` line (assimp 5.2 read past the end or looped forever: fuzz_mesh_import).
    errt::test::writeBytes(dir.file("cut.ply"),
                           "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\n"
                           "property float y\nproperty float z\nele}ent face\x17");
    expectError([&] { MeshImporter::import(dir.file("cut.ply"), at(1.0)); }, {"cut.ply", "no 'end_header' line"});
    errt::test::writeBytes(dir.file("cut2.ply"), "ply\nformat ascii 1.0\nelement vertex 8\nelement face");
    expectError([&] { MeshImporter::import(dir.file("cut2.ply"), at(1.0)); }, {"cut2.ply", "no 'end_header' line"});
    errt::test::writeBytes(dir.file("misspelt.ply"),
                           "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                           "deend_header\n0\n");
    expectError([&] { MeshImporter::import(dir.file("misspelt.ply"), at(1.0)); },
                {"misspelt.ply", "no 'end_header' line"});
    // Faces without vertex indices, from a zero-length face list or from a file the PLY reader half parsed (a
    // mangled property type, found by fuzz_mesh_import): assimp 5.2's triangulation aborted the process on them.
    expectError([&] { MeshImporter::import(kMeshDir + "/empty_faces.ply", at(1.0)); },
                {"empty_faces.ply", "face 0 of mesh 0 has no vertex indices"});
    errt::test::writeBytes(dir.file("zero_list.ply"),
                           "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
                           "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n0\n");
    expectError([&] { MeshImporter::import(dir.file("zero_list.ply"), at(1.0)); },
                {"zero_list.ply", "has no vertex indices"});
    errt::test::writeBytes(dir.file("mesh.xyz123"), "hello\n");
    expectError([&] { MeshImporter::import(dir.file("mesh.xyz123"), at(1.0)); }, {"mesh.xyz123"});
    // No triangles: a file of vertices and a line, and an empty triangle list.
    expectError([&] { MeshImporter::import(kMeshDir + "/no_triangles.obj", at(1.0)); },
                {"no_triangles.obj' holds no triangles (only 1 point or line primitives)"});
    expectError([&] { MeshImporter::fromTriangles({}, at(1.0), "nothing"); }, {"'nothing' holds no triangles"});
    // Random bytes under mesh names never crash.
    std::mt19937_64 rng(11);
    for (int trial = 0; trial < 60; ++trial)
    {
        std::string bytes(1 + rng() % 400, '\0');
        for (char &c : bytes)
            c = static_cast<char>(rng());
        if (trial % 3 == 0)
            bytes = "solid x\n facet normal 0 0 1\n outer loop\n vertex 0 0 " + bytes;
        const std::string name = dir.file("random" + std::to_string(trial) + (trial % 2 ? ".stl" : ".obj"));
        errt::test::writeBytes(name, bytes);
        try
        {
            MeshImporter::import(name, at(1.0));
        }
        catch (const errt::Exception &e)
        {
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
        }
    }
}

TEST(MeshImporter, OptionErrors)
{
    const std::vector<Triangle> room = boxRoom();
    for (double res : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
        expectError([&] { MeshImporter::fromTriangles(room, at(res), "room"); }, {"resolution", "positive"});
    MeshImporter::Options o = at(1.0);
    o.scale = 0.0;
    expectError([&] { MeshImporter::fromTriangles(room, o, "room"); }, {"scale 0"});
    o = at(1.0);
    o.padding = -1;
    expectError([&] { MeshImporter::fromTriangles(room, o, "room"); }, {"padding -1"});
    o = at(0.01);
    o.maxVoxels = 1000000;
    expectError([&] { MeshImporter::fromTriangles(room, o, "room"); },
                {"602 x 402 x 302 voxels at 0.01 m exceeds maxVoxels 1000000"});
    // Within maxVoxels (the default 200 M) but larger than a world may hold: refused before the voxelisation
    // (a 41 m box at 0.1 m ran 31 s and took 0.8 GB before World refused it).
    o = at(0.01);
    expectError([&] { MeshImporter::fromTriangles(room, o, "room"); },
                {"602 x 402 x 302 voxels at 0.01 m is more than the 67108864 voxels a world may hold"});
    o = at(1e-5);
    expectError([&] { MeshImporter::fromTriangles(room, o, "room"); }, {"OctoMap holds at most"});
}

TEST(MeshImporter, ColladaKeepsItsAxesAndNodeTransforms)
{
    // A Z-up Collada file whose one node moves a unit-cube mesh by (10, 0, 0): the mesh lies at x in [10, 11]
    // with z up as written (no conversion to Y-up).
    const errt::test::TempDir dir;
    std::ostringstream cube;
    const std::vector<Triangle> box = boxSurface(Vec3(0, 0, 0), Vec3(1, 1, 2));
    for (const Triangle &t : box)
        for (const Vec3 &p : t)
            cube << p.x() << " " << p.y() << " " << p.z() << " ";
    std::ostringstream indices;
    for (int i = 0; i < 36; ++i)
        indices << i << " ";
    const std::string dae =
        R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="cube" name="cube"><mesh>
      <source id="cube-pos"><float_array id="cube-pos-array" count="108">)" +
        cube.str() + R"(</float_array>
        <technique_common><accessor source="#cube-pos-array" count="36" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="cube-vtx"><input semantic="POSITION" source="#cube-pos"/></vertices>
      <triangles count="12"><input semantic="VERTEX" source="#cube-vtx" offset="0"/><p>)" +
        indices.str() + R"(</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene"><node id="n" name="n"><translate>10 0 0</translate>
      <instance_geometry url="#cube"/></node></visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
    errt::test::writeBytes(dir.file("cube.dae"), dae);
    MeshImporter::Report r;
    const World w = MeshImporter::import(dir.file("cube.dae"), at(0.5), &r);
    EXPECT_EQ(r.triangles, 12u);
    EXPECT_TRUE(r.meshBounds.min.isApprox(Vec3(10, 0, 0), 1e-6)) << r.meshBounds.min.transpose();
    EXPECT_TRUE(r.meshBounds.max.isApprox(Vec3(11, 1, 2), 1e-6)) << r.meshBounds.max.transpose();
    EXPECT_EQ(r.freeVoxels, 2u * 2u * 4u);
    EXPECT_TRUE(w.isFree(Vec3(10.5, 0.5, 1.5)));
}
