// The command line's stop on SIGINT / SIGTERM (src/cli/StopSignal.h) and its file writing (src/cli/OutputFiles.h).

#include "CliError.h"
#include "OutputFiles.h"
#include "StopSignal.h"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

namespace
{
    /** Sets @p signal's action for the test and restores it after. */
    struct SignalAction
    {
        SignalAction(int signal, void (*handler)(int)) : signal_(signal) { previous_ = std::signal(signal, handler); }
        ~SignalAction() { std::signal(signal_, previous_); }
        int signal_;
        void (*previous_)(int);
    };

    std::string read(const std::filesystem::path &path)
    {
        std::ifstream in(path);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }

    std::filesystem::path scratch(const std::string &name)
    {
        const auto dir =
            std::filesystem::temp_directory_path() / ("errt-stop-signal-test-" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir);
        return dir / name;
    }
}  // namespace

TEST(StopSignal, RecordsTheFirstSignalInsteadOfEndingTheProcess)
{
    const SignalAction intDefault(SIGINT, SIG_DFL), termDefault(SIGTERM, SIG_DFL);
    {
        const errt::cli::StopSignal stop;
        EXPECT_FALSE(stop.received());
        EXPECT_STREQ(stop.name(), "");
        std::raise(SIGINT);
        EXPECT_TRUE(stop.received());
        EXPECT_EQ(stop.signal(), SIGINT);
        EXPECT_STREQ(stop.name(), "SIGINT");
        EXPECT_THROW(errt::cli::StopSignal(), std::logic_error);  // one at a time
    }
    // Destroyed: the previous (default) action is back.
    EXPECT_EQ(std::signal(SIGINT, SIG_DFL), SIG_DFL);
    const errt::cli::CliError e = errt::cli::CliError::stoppedBy(SIGINT, "stopped");
    EXPECT_EQ(e.exitStatus(), 130);
    EXPECT_EQ(e.signal(), SIGINT);
    EXPECT_EQ(errt::cli::CliError("bad input").signal(), 0);
}

TEST(StopSignalDeathTest, TheNextSignalOfEitherKindEndsTheProcess)
{
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_EXIT(
        {
            std::signal(SIGINT, SIG_DFL);
            std::signal(SIGTERM, SIG_DFL);
            const errt::cli::StopSignal stop;
            std::raise(SIGINT);
            if (!stop.received())
                std::_Exit(3);
            std::raise(SIGTERM);  // another kind: still the end
            std::_Exit(0);
        },
        ::testing::KilledBySignal(SIGTERM), "");
}

TEST(StopSignal, AnIgnoredSignalStaysIgnored)
{
    const SignalAction ignored(SIGINT, SIG_IGN), termDefault(SIGTERM, SIG_DFL);
    const errt::cli::StopSignal stop;
    std::raise(SIGINT);
    EXPECT_FALSE(stop.received());
    // Also after the other signal was taken (its handler resets only the signals it handles).
    std::raise(SIGTERM);
    EXPECT_EQ(stop.signal(), SIGTERM);
    EXPECT_EQ(std::signal(SIGINT, SIG_IGN), SIG_IGN);
}

TEST(OutputFiles, AFileIsReplacedWithItsPermissionsAndThroughItsLink)
{
    const auto path = scratch("keep.txt");
    errt::cli::writeTextFile(path, "first\n");
    ::chmod(path.c_str(), 0640);
    errt::cli::writeTextFile(path, "second\n");
    EXPECT_EQ(read(path), "second\n");
    struct stat st
    {
    };
    ASSERT_EQ(::stat(path.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0640u) << "the earlier file's permissions are kept";
    // Through a link: the target is replaced, the link stays a link.
    const auto link = scratch("link.txt");
    std::filesystem::remove(link);
    std::filesystem::create_symlink(path, link);
    errt::cli::writeTextFile(link, "third\n");
    EXPECT_TRUE(std::filesystem::is_symlink(link));
    EXPECT_EQ(read(path), "third\n");
    // A dangling link (relative): the file it names is made, the link stays.
    const auto dangling = scratch("dangling.txt");
    std::filesystem::remove(dangling);
    std::filesystem::create_symlink("made.txt", dangling);
    errt::cli::writeTextFile(dangling, "made\n");
    EXPECT_TRUE(std::filesystem::is_symlink(dangling));
    EXPECT_EQ(read(scratch("made.txt")), "made\n");
    // A file with another hard link is written in place: both names see the new text.
    const auto hard = scratch("hard.txt");
    std::filesystem::remove(hard);
    std::filesystem::create_hard_link(path, hard);
    errt::cli::writeTextFile(path, "fourth\n");
    EXPECT_EQ(read(hard), "fourth\n");
    std::filesystem::remove(hard);
    // A device is written in place: /dev/full fails with the system's reason.
    try
    {
        errt::cli::writeTextFile("/dev/full", "x");
        ADD_FAILURE() << "/dev/full accepted a write";
    }
    catch (const errt::cli::CliError &e)
    {
        EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos) << e.what();
    }
    // No partial file is left, and the folder probe leaves nothing either.
    errt::cli::createOutputFolder(path.parent_path().string());
    for (const auto &entry : std::filesystem::directory_iterator(path.parent_path()))
    {
        const std::string name = entry.path().filename().string();
        EXPECT_TRUE(name == "keep.txt" || name == "link.txt" || name == "dangling.txt" || name == "made.txt")
            << "left behind: " << name;
    }
    std::filesystem::remove_all(path.parent_path());
}
