// The exploration snapshots shipped in benchmarks/data (used by `errt bench planning`): each file listed in
// snapshots.yaml is exactly World::partiallyKnown(explored) of the paper cave of its seed, its start and bounds are
// the world's, and the start is a free known voxel. Set ERRT_WRITE_TEST_DATA=1 to rewrite the .bt files.
#include <errt/map/PlanningMap.h>
#include <errt/world/CaveGenerator.h>
#include <errt/world/CaveOptions.h>
#include <errt/world/World.h>

#include <octomap/OcTree.h>
#include <yaml-cpp/yaml.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <string>

namespace
{
    std::string readFile(const std::string &file)
    {
        std::ifstream in(file, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }

    Eigen::Vector3d vector3(const YAML::Node &node)
    {
        return {node[0].as<double>(), node[1].as<double>(), node[2].as<double>()};
    }
}  // namespace

TEST(BenchSnapshots, IndexListsTheThreeSnapshots)
{
    const YAML::Node index = YAML::LoadFile(std::string(ERRT_SNAPSHOT_DIR) + "/snapshots.yaml");
    const YAML::Node list = index["snapshots"];
    ASSERT_TRUE(list.IsSequence());
    ASSERT_EQ(list.size(), 3u);
    const double fractions[] = {0.1, 0.3, 0.6};
    for (std::size_t i = 0; i < 3; ++i)
        EXPECT_DOUBLE_EQ(list[i]["explored"].as<double>(), fractions[i]);
}

TEST(BenchSnapshots, FilesArePartlyKnownPaperCaves)
{
    const std::string dir = ERRT_SNAPSHOT_DIR;
    const YAML::Node list = YAML::LoadFile(dir + "/snapshots.yaml")["snapshots"];
    ASSERT_TRUE(list.IsSequence());
    for (const YAML::Node &entry : list)
    {
        const std::string name = entry["name"].as<std::string>();
        SCOPED_TRACE(name);
        ASSERT_EQ(entry["world"].as<std::string>(), "paper_cave");
        const auto seed = entry["seed"].as<std::uint64_t>();
        const double explored = entry["explored"].as<double>();
        const errt::World world = errt::CaveGenerator(errt::CaveOptions::paperCave(seed)).generate();
        const std::shared_ptr<octomap::OcTree> known = world.partiallyKnown(explored);
        std::stringstream bytes;
        ASSERT_TRUE(known->writeBinary(bytes));
        const std::string file = dir + "/" + entry["file"].as<std::string>();
        if (std::getenv("ERRT_WRITE_TEST_DATA") != nullptr)
            std::ofstream(file, std::ios::binary) << bytes.str();
        EXPECT_EQ(readFile(file), bytes.str()) << file;

        const Eigen::Vector3d start = vector3(entry["start"]);
        ASSERT_TRUE(world.start().has_value());
        EXPECT_EQ(start, *world.start());
        const YAML::Node b = entry["bounds"];
        ASSERT_EQ(b.size(), 6u);
        EXPECT_EQ(Eigen::Vector3d(b[0].as<double>(), b[1].as<double>(), b[2].as<double>()), world.bounds().min);
        EXPECT_EQ(Eigen::Vector3d(b[3].as<double>(), b[4].as<double>(), b[5].as<double>()), world.bounds().max);

        // The start is known free in the snapshot, and about `explored` of the free space is known.
        const errt::PlanningMap map(known, world.bounds(), errt::PlanningMap::Options{});
        EXPECT_EQ(map.stateAt(start), errt::VoxelState::Free);
        const double knownFree = static_cast<double>(map.count(errt::VoxelState::Free));
        const double free = static_cast<double>(world.counts().free);
        EXPECT_NEAR(knownFree / free, explored, 0.05);
    }
}

TEST(BenchSnapshots, TestCopyOfTheThirtyPercentSnapshotIsTheSame)
{
    // tests/data/cave1_known30.bt (the `errt plan` tests) and the benchmark's copy are one map.
    EXPECT_EQ(readFile(std::string(ERRT_TEST_DATA_DIR) + "/cave1_known30.bt"),
              readFile(std::string(ERRT_SNAPSHOT_DIR) + "/cave1_known30.bt"));
}
