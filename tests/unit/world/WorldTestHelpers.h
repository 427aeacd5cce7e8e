#pragma once
// Helpers shared by the world tests: temporary files, brute-force reference computations.

#include <errt/Exception.h>
#include <errt/world/VoxelGrid.h>
#include <errt/world/World.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <unistd.h>

namespace errt::test
{
    /** A fresh directory for the current test, removed at destruction. */
    class TempDir
    {
    public:
        TempDir()
        {
            const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
            path_ = std::filesystem::temp_directory_path() /
                    ("errt_world_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
            std::filesystem::remove_all(path_);
            std::filesystem::create_directories(path_);
        }
        ~TempDir()
        {
            std::error_code ec;
            std::filesystem::remove_all(path_, ec);
        }
        std::string file(const std::string &name) const { return (path_ / name).string(); }

    private:
        std::filesystem::path path_;
    };

    inline std::string readBytes(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }

    inline void writeBytes(const std::string &path, const std::string &bytes)
    {
        // A new file each time: truncating an existing one makes ext4 flush it to disk on close (slow).
        std::error_code ec;
        std::filesystem::remove(path, ec);
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    }

    /** Expect World::load(path) to throw errt::Exception whose message starts with "World::load: " and contains
     *  @p fragment. */
    inline void expectLoadError(const std::string &path, const std::string &fragment)
    {
        try
        {
            World::load(path);
            ADD_FAILURE() << "World::load(" << path << ") did not throw";
        }
        catch (const errt::Exception &e)
        {
            const std::string what = e.what();
            EXPECT_NE(what.find(fragment), std::string::npos) << "message: " << what;
            EXPECT_EQ(what.find('\n'), std::string::npos) << "message spans lines: " << what;
            // Named once: the reader shared with `errt plan --map` adds no prefix of its own.
            EXPECT_EQ(what.rfind("World::load: ", 0), 0u) << "message: " << what;
            EXPECT_EQ(what.find("World::load", 1), std::string::npos) << "message: " << what;
        }
    }

    /** Free voxels reached by a 6-connected flood fill from @p start (a mask over the grid). */
    inline std::vector<bool> floodFill(const VoxelGrid &grid, const Eigen::Vector3i &start)
    {
        std::vector<bool> seen(grid.size(), false);
        if (grid.state(start) != VoxelState::Free)
            return seen;
        std::vector<Eigen::Vector3i> stack{start};
        seen[grid.linearIndex(start)] = true;
        while (!stack.empty())
        {
            const Eigen::Vector3i v = stack.back();
            stack.pop_back();
            for (int k = 0; k < 6; ++k)
            {
                Eigen::Vector3i u = v;
                u[k / 2] += (k % 2) ? 1 : -1;
                if (grid.state(u) == VoxelState::Free && !seen[grid.linearIndex(u)])
                {
                    seen[grid.linearIndex(u)] = true;
                    stack.push_back(u);
                }
            }
        }
        return seen;
    }
}  // namespace errt::test
