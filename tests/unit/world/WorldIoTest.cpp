#include "WorldTestHelpers.h"

#include <errt/Exception.h>
#include <errt/world/CaveGenerator.h>
#include <errt/world/World.h>

#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>
#include <octomap/OcTreeStamped.h>

#include <gtest/gtest.h>

#include <locale>
#include <random>
#include <sstream>

using errt::VoxelGrid;
using errt::VoxelState;
using errt::World;
using errt::test::expectLoadError;
using errt::test::readBytes;
using errt::test::TempDir;
using errt::test::writeBytes;

namespace
{
    const World &paperCave()
    {
        static const World w = errt::CaveGenerator(errt::CaveOptions::paperCave(1)).generate();
        return w;
    }

    // The bytes of a valid .bt file and the offset where its node data starts.
    std::pair<std::string, std::size_t> caveFile(const TempDir &dir)
    {
        paperCave().save(dir.file("cave.bt"));
        const std::string bytes = readBytes(dir.file("cave.bt"));
        const std::size_t data = bytes.find("\ndata\n") + 6;
        return {bytes, data};
    }
}  // namespace

TEST(WorldFiles, BinaryRoundTripKeepsVoxelsStartAndBytes)
{
    TempDir dir;
    const World &w = paperCave();
    w.save(dir.file("a.bt"));
    const World back = World::load(dir.file("a.bt"));
    EXPECT_TRUE(back.toGrid() == w.toGrid());
    EXPECT_EQ(back.bounds().min, w.bounds().min);
    EXPECT_EQ(back.bounds().max, w.bounds().max);
    EXPECT_EQ(back.resolution(), w.resolution());
    ASSERT_TRUE(back.start().has_value());
    EXPECT_EQ(*back.start(), *w.start());
    EXPECT_EQ(back.description(), w.description());
    EXPECT_EQ(back.counts(), w.counts());
    EXPECT_EQ(back.filledUnknownVoxels(), 0u);
    back.save(dir.file("b.bt"));
    EXPECT_EQ(readBytes(dir.file("a.bt")), readBytes(dir.file("b.bt")));
    // Plain OctoMap reads it too (the errt lines are header comments).
    octomap::OcTree plain(0.1);
    ASSERT_TRUE(plain.readBinary(dir.file("a.bt")));
    EXPECT_EQ(plain.getResolution(), 1.0);
    EXPECT_EQ(plain.size(), w.tree()->size());
}

TEST(WorldFiles, TheHeaderIsTheSameWhateverTheGlobalLocale)
{
    // A host program's global C++ locale that groups digits and writes a decimal comma: the node count used to
    // follow it ("size 1.234", which errt's own reader then refused). (The numbers printf wrote followed the C
    // locale, LC_NUMERIC, which needs an installed locale to test; they are now written with std::to_chars.)
    struct Comma : std::numpunct<char>
    {
        char do_decimal_point() const override { return ','; }
        char do_thousands_sep() const override { return '.'; }
        std::string do_grouping() const override { return "\3"; }
    };
    TempDir dir;
    World w = paperCave();
    w.save(dir.file("classic.bt"));
    const std::locale previous = std::locale::global(std::locale(std::locale::classic(), new Comma));
    std::ostringstream probe;
    probe << 1234567 << ' ' << 0.5;
    w.save(dir.file("comma.bt"));
    std::locale::global(previous);
    ASSERT_EQ(probe.str(), "1.234.567 0,5") << "the test locale was not in effect";
    EXPECT_EQ(readBytes(dir.file("comma.bt")), readBytes(dir.file("classic.bt")));
    EXPECT_TRUE(World::load(dir.file("comma.bt")).toGrid() == w.toGrid());
}

TEST(WorldFiles, FullOtRoundTrip)
{
    TempDir dir;
    const World &w = paperCave();
    w.save(dir.file("a.ot"));
    const World back = World::load(dir.file("a.ot"));
    EXPECT_TRUE(back.toGrid() == w.toGrid());
    EXPECT_EQ(*back.start(), *w.start());
    std::unique_ptr<octomap::AbstractOcTree> plain(octomap::AbstractOcTree::read(dir.file("a.ot")));
    ASSERT_TRUE(plain != nullptr);
    EXPECT_EQ(plain->getTreeType(), "OcTree");
    EXPECT_THROW(w.save(dir.file("a.txt")), errt::Exception);
}

TEST(WorldFiles, PlainOctoMapFilesLoadWithUnknownTreatedAsSolid)
{
    TempDir dir;
    // A tree written by OctoMap itself, with unknown space inside its bounding box and non-clamped values.
    octomap::OcTree tree(0.2);
    for (int x = 0; x < 10; ++x)
        for (int y = 0; y < 6; ++y)
            tree.updateNode(octomap::point3d(0.1f + 0.2f * x, 0.1f + 0.2f * y, 0.1f), (x + y) % 3 == 0);
    tree.updateNode(octomap::point3d(1.1f, 0.3f, 0.9f), true);
    ASSERT_TRUE(tree.writeBinary(dir.file("plain.bt")));
    ASSERT_TRUE(tree.write(dir.file("plain.ot")));
    for (const std::string name : {"plain.bt", "plain.ot"})
    {
        SCOPED_TRACE(name);
        const World w = World::load(dir.file(name));
        EXPECT_FALSE(w.start().has_value());
        EXPECT_TRUE(w.bounds().min.isApprox(Eigen::Vector3d(0, 0, 0), 1e-6));
        EXPECT_TRUE(w.bounds().max.isApprox(Eigen::Vector3d(2.0, 1.2, 1.0), 1e-6));
        EXPECT_EQ(w.dims(), Eigen::Vector3i(10, 6, 5));
        EXPECT_EQ(w.counts().total(), 300u);
        EXPECT_EQ(w.counts().unknown, 0u);
        EXPECT_EQ(w.filledUnknownVoxels(), 300u - 61u);
        EXPECT_EQ(w.counts().free, 40u);
        EXPECT_EQ(w.state(Eigen::Vector3d(0.3, 0.1, 0.1)), VoxelState::Free);
        EXPECT_EQ(w.state(Eigen::Vector3d(0.1, 0.1, 0.1)), VoxelState::Occupied);
        EXPECT_EQ(w.state(Eigen::Vector3d(0.3, 0.1, 0.5)), VoxelState::Occupied);  // was unknown
    }
}

TEST(WorldFiles, MissingEmptyAndNonOctoMapFilesGiveClearErrors)
{
    TempDir dir;
    expectLoadError(dir.file("missing.bt"), "no such file");
    expectLoadError(dir.file(""), "not a regular file");  // the directory itself
    writeBytes(dir.file("empty.bt"), "");
    expectLoadError(dir.file("empty.bt"), "is empty");
    writeBytes(dir.file("text.bt"), "hello world\nthis is not an octree\n");
    expectLoadError(dir.file("text.bt"), "not an OctoMap file");
    std::mt19937_64 rng(11);
    for (int k = 0; k < 50; ++k)
    {
        std::string bytes(1 + rng() % 4096, '\0');
        for (char &c : bytes)
            c = static_cast<char>(rng());
        writeBytes(dir.file("random.bt"), bytes);
        expectLoadError(dir.file("random.bt"), "not an OctoMap file");
    }
}

TEST(WorldFiles, BrokenHeadersGiveClearErrors)
{
    TempDir dir;
    const std::string head = "# Octomap OcTree binary file\n";
    const std::string validData(2, '\0');
    struct Case
    {
        std::string bytes, fragment;
    };
    const std::vector<Case> cases = {
        {head, "no 'data' line"},
        {head + "id OcTree\nsize 1\nres 0.1\n", "no 'data' line"},
        {head + "size 1\nres 0.1\ndata\n" + validData, "no 'id'"},
        {head + "id OcTree\nsize 1\ndata\n" + validData, "'res'"},
        {head + "id OcTree\nsize 1\nres -0.1\ndata\n" + validData, "'res'"},
        {head + "id OcTree\nsize 1\nres nan\ndata\n" + validData, "'res'"},
        {head + "id OcTree\nsize abc\nres 0.1\ndata\n" + validData, "'size'"},
        {head + "id OcTree\nsize -3\nres 0.1\ndata\n" + validData, "'size'"},
        {head + "id OcTree\nsize 99999999999\nres 0.1\ndata\n" + validData, "'size'"},
        {head + "id OcTree\nres 0.1\ndata\n" + validData, "'size'"},
        {head + "id OcTree\nsize 0\nres 0.1\ndata\n", "empty tree"},
        {head + "id OcTree\nsize 1\nres 0.1\ndata\n" + validData, "empty tree"},
        {head + "# errt-start: 1 2\nid OcTree\nsize 1\nres 0.1\ndata\n" + validData, "errt-start"},
        {head + "id OcTree\nsize 5\nres 0.1\ndata\n" + validData, "announces 5 nodes"},
        {head + "id OcTree\nsize 2\nres 0.1\ndata\n" + std::string("\x01\x01", 2), "more nodes than"},
    };
    for (std::size_t i = 0; i < cases.size(); ++i)
    {
        SCOPED_TRACE("case " + std::to_string(i));
        writeBytes(dir.file("bad.bt"), cases[i].bytes);
        expectLoadError(dir.file("bad.bt"), cases[i].fragment);
    }
    // A chain of 17 inner nodes is deeper than OctoMap's 16 levels.
    std::string deep;
    for (int i = 0; i < 17; ++i)
        deep += std::string("\x03\x00", 2);
    writeBytes(dir.file("deep.bt"), head + "id OcTree\nsize 100\nres 0.1\ndata\n" + deep);
    expectLoadError(dir.file("deep.bt"), "deeper than");
    // The same for a full .ot: 17 nested nodes with one child each.
    std::string deepOt;
    for (int i = 0; i < 18; ++i)
        deepOt += std::string("\0\0\0\0\x01", 5);
    writeBytes(dir.file("deep.ot"), "# Octomap OcTree file\nid OcTree\nsize 100\nres 0.1\ndata\n" + deepOt);
    expectLoadError(dir.file("deep.ot"), "deeper than");
    // Non-finite log-odds in a .ot.
    const float inf = std::numeric_limits<float>::infinity();
    std::string nanOt(reinterpret_cast<const char *>(&inf), sizeof(float));
    nanOt += std::string("\0", 1);
    writeBytes(dir.file("inf.ot"), "# Octomap OcTree file\nid OcTree\nsize 1\nres 0.1\ndata\n" + nanOt);
    expectLoadError(dir.file("inf.ot"), "non-finite");
}

TEST(WorldFiles, EmptyTreesAndOtherTreeTypesAreRejected)
{
    TempDir dir;
    octomap::OcTree empty(0.1);
    ASSERT_TRUE(empty.writeBinary(dir.file("empty-tree.bt")));
    expectLoadError(dir.file("empty-tree.bt"), "empty tree");
    ASSERT_TRUE(empty.write(dir.file("empty-tree.ot")));
    expectLoadError(dir.file("empty-tree.ot"), "empty tree");

    octomap::ColorOcTree color(0.1);
    color.updateNode(octomap::point3d(0.5f, 0.5f, 0.5f), true);
    ASSERT_TRUE(color.write(dir.file("color.ot")));
    expectLoadError(dir.file("color.ot"), "type 'ColorOcTree'");
    octomap::OcTreeStamped stamped(0.1);
    stamped.updateNode(octomap::point3d(0.5f, 0.5f, 0.5f), true);
    ASSERT_TRUE(stamped.write(dir.file("stamped.ot")));
    expectLoadError(dir.file("stamped.ot"), "type 'OcTreeStamped'");
    // Its binary form carries only occupancy, which is a valid world.
    ASSERT_TRUE(color.writeBinary(dir.file("color.bt")));
    EXPECT_NO_THROW(World::load(dir.file("color.bt")));
}

TEST(WorldFiles, EveryTruncationIsDetected)
{
    TempDir dir;
    const auto [bytes, data] = caveFile(dir);
    ASSERT_GT(bytes.size(), data + 10);
    for (std::size_t cut = 0; cut < bytes.size(); ++cut)
    {
        writeBytes(dir.file("cut.bt"), bytes.substr(0, cut));
        try
        {
            World::load(dir.file("cut.bt"));
            ADD_FAILURE() << "truncation at byte " << cut << " of " << bytes.size() << " was not detected";
        }
        catch (const errt::Exception &e)
        {
            const std::string what = e.what();
            if (cut > data)
            {
                EXPECT_NE(what.find("truncated"), std::string::npos) << "cut " << cut << ": " << what;
            }
        }
    }
    // The same for the .ot form.
    paperCave().save(dir.file("cave.ot"));
    const std::string ot = readBytes(dir.file("cave.ot"));
    const std::size_t otData = ot.find("\ndata\n") + 6;
    for (std::size_t cut = otData; cut < ot.size(); cut += 3)
    {
        writeBytes(dir.file("cut.ot"), ot.substr(0, cut));
        expectLoadError(dir.file("cut.ot"), "truncated");
    }
}

TEST(WorldFiles, CorruptDataNeverCrashes)
{
    TempDir dir;
    const auto [bytes, data] = caveFile(dir);
    std::mt19937_64 rng(3);
    int loaded = 0, rejected = 0;
    for (int k = 0; k < 300; ++k)
    {
        std::string b = bytes;
        const int flips = 1 + static_cast<int>(rng() % 4);
        for (int f = 0; f < flips; ++f)
            b[data + rng() % (b.size() - data)] = static_cast<char>(rng());
        if (k % 3 == 0)  // random tail instead of the real data
            for (std::size_t i = data; i < b.size(); ++i)
                b[i] = static_cast<char>(rng());
        writeBytes(dir.file("corrupt.bt"), b);
        try
        {
            const World w = World::load(dir.file("corrupt.bt"));
            ++loaded;
            EXPECT_EQ(w.counts().unknown, 0u);
        }
        catch (const errt::Exception &)
        {
            ++rejected;
        }
    }
    EXPECT_GT(rejected, 100);
    EXPECT_GT(loaded, 0) << "no corrupt file loaded: the check of a loaded one never ran";
}

TEST(WorldFiles, TrailingBytesAreIgnored)
{
    TempDir dir;
    const auto [bytes, data] = caveFile(dir);
    (void)data;
    writeBytes(dir.file("tail.bt"), bytes + "trailing junk");
    EXPECT_TRUE(World::load(dir.file("tail.bt")).toGrid() == paperCave().toGrid());
}

TEST(WorldFiles, StartInRockIsRejected)
{
    TempDir dir;
    const auto [bytes, data] = caveFile(dir);
    (void)data;
    std::string b = bytes;
    const std::size_t at = b.find("# errt-start:");
    ASSERT_NE(at, std::string::npos);
    const std::size_t eol = b.find('\n', at);
    b.replace(at, eol - at, "# errt-start: 0.5 0.5 0.5");
    writeBytes(dir.file("rock.bt"), b);
    expectLoadError(dir.file("rock.bt"), "not in a free voxel");
}

TEST(WorldFiles, UnwritableOutputGivesAClearError)
{
    TempDir dir;
    const World &w = paperCave();
    try
    {
        w.save(dir.file("no/such/dir/cave.bt"));
        ADD_FAILURE() << "no exception";
    }
    catch (const errt::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("cannot write the OctoMap file"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
    }
    EXPECT_THROW(w.save(dir.file("")), errt::Exception);  // a directory
    EXPECT_THROW(w.save(dir.file("cave.png")), errt::Exception);
}
