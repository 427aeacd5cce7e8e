// errt_soak: many consecutive exploration calls on changing maps in one process, with the resident memory
// printed as it goes, then two planners solving at once in two threads compared with the same calls made one
// after the other.
//
//   errt_soak [--calls N] [--goals N] [--iterations N] [--bound-mb MB] [--skip-soak] [--skip-threads]
//
// Soak: a simulated mission in the paper cave (seed 1). The known map starts as the ball of 1.5 m around the start
// plus one scan; after every call the selected path is flown (one scan from each of its points) and the next call
// starts at its end. When a call selects nothing (exploration complete, no candidate, invalid start) the mission
// starts over with a new discovery simulator. Every call gets its own seed. The resident set size (from
// /proc/self/statm) is printed every 100 calls; the program fails when it grows by more than --bound-mb between
// call 200 and the last call.
//
// Threads: the same two calls (one map, one state, seeds A and B) are made one after the other and then at the same
// time in two threads, each with its own ExplorationProblem, several times. The check runs in a child process so
// that a crash is reported, not suffered. The outcome line says whether the results were the same.
//
// Exit code: 0 when both checks pass, 1 when the memory grew past the bound (default 4 MiB), 3 when only the thread
// check failed (different results, a crash or an exception), 2 for bad arguments.

#include <errt/mission/DiscoverableSpace.h>
#include <errt/mission/DiscoverySimulator.h>
#include <errt/planners/ExplorationProblem.h>
#include <errt/sensor/LidarModel.h>
#include <errt/world/CaveGenerator.h>
#include <errt/world/CaveOptions.h>
#include <errt/world/World.h>

#include <ompl/util/Console.h>
#include <octomap/OcTree.h>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace
{
    using Problem = errt::ExplorationProblem;

    struct Options
    {
        std::size_t calls{1000};
        std::size_t goals{20};
        unsigned int iterations{800};
        double boundMb{4.0};
        bool soak{true};
        bool threads{true};
    };

    /** Resident set size in MiB (second field of /proc/self/statm, in pages). */
    double residentMb()
    {
        std::ifstream statm("/proc/self/statm");
        unsigned long size = 0;
        unsigned long resident = 0;
        statm >> size >> resident;
        return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
    }

    double seconds(std::chrono::steady_clock::time_point since)
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
    }

    Problem::Parameters parameters(const Options &options, std::uint64_t seed)
    {
        Problem::Parameters p;  // the paper's Table I values
        p.nGoal = options.goals;
        p.iter = options.iterations;
        p.seed = seed;
        return p;
    }

    /** Everything of a result that a planning call decides (no times). */
    std::string fingerprint(const Problem::Result &r)
    {
        std::ostringstream out;
        out.precision(17);
        out << errt::toString(r.outcome) << " selected " << r.selected << " goals";
        for (const Eigen::Vector3d &g : r.goals)
            out << ' ' << g.x() << ',' << g.y() << ',' << g.z();
        out << " evaluations";
        for (const auto &e : r.evaluations)
            out << ' ' << e.goal << ':' << static_cast<int>(e.state) << ':' << e.length << ':' << e.gain << ':'
                << e.actuation << ':' << e.total;
        out << " path";
        for (const Eigen::Vector3d &q : r.path)
            out << ' ' << q.x() << ',' << q.y() << ',' << q.z();
        return out.str();
    }

    /** One mission's discovery, restarted when a call selects nothing. */
    class Mission
    {
    public:
        Mission(const errt::World &world, std::shared_ptr<const errt::SensorModel> sensor,
                std::shared_ptr<const errt::DiscoverableSpace> space, const Eigen::Vector3d &start)
            : world_(world), sensor_(std::move(sensor)), space_(std::move(space)), start_(start)
        {
            restart();
        }

        void restart()
        {
            sim_ = std::make_unique<errt::DiscoverySimulator>(world_, sensor_, space_);
            sim_->revealAround(start_, 1.5);
            sim_->observe(start_);
            position_ = start_;
            ++missions_;
        }

        /** Fly the selected path: one scan from each point; the next call starts at its end. */
        void fly(const std::vector<Eigen::Vector3d> &path)
        {
            for (const Eigen::Vector3d &q : path)
                sim_->observe(q);
            position_ = path.back();
        }

        std::shared_ptr<const octomap::OcTree> known() const { return sim_->knownMap(); }
        const Eigen::Vector3d &position() const { return position_; }
        double coverage() const { return sim_->coverage(); }
        std::size_t missions() const { return missions_; }

    private:
        const errt::World &world_;
        std::shared_ptr<const errt::SensorModel> sensor_;
        std::shared_ptr<const errt::DiscoverableSpace> space_;
        Eigen::Vector3d start_;
        std::unique_ptr<errt::DiscoverySimulator> sim_;
        Eigen::Vector3d position_;
        std::size_t missions_{0};
    };

    /** The soak; true when the memory stayed within the bound. */
    bool soak(const Options &options, const errt::World &world)
    {
        const Eigen::Vector3d start = *world.start();
        const double sensorRange = Problem::Parameters{}.rS + 1.0;  // the mission's discovery range (r_s + 1 m)
        auto sensor = std::make_shared<errt::LidarModel>(sensorRange);
        auto space =
            std::make_shared<errt::DiscoverableSpace>(world, *sensor, start, Problem::Parameters{}.robotRadius);
        Mission mission(world, sensor, space, start);
        Problem problem;

        std::printf("soak: %zu calls, n_goal %zu, iter %u, paper cave (seed 1), maps of a mission in progress\n",
                    options.calls, options.goals, options.iterations);
        std::printf("%6s %9s %9s %9s %9s %9s %8s %9s\n", "call", "rss_MiB", "selected", "complete", "no_cand",
                    "invalid", "missions", "elapsed_s");
        std::map<Problem::Outcome, std::size_t> outcomes;
        const auto t0 = std::chrono::steady_clock::now();
        double rss200 = 0.0;
        double rssPeak = 0.0;
        double rssLast = residentMb();
        std::printf("%6d %9.1f\n", 0, rssLast);
        for (std::size_t call = 1; call <= options.calls; ++call)
        {
            const Problem::Result r = problem.solve(mission.known(), world.bounds(),
                                                    Problem::uavState(mission.position()), parameters(options, call));
            ++outcomes[r.outcome];
            if (r.outcome == Problem::Outcome::Selected && !r.path.empty())
                mission.fly(r.path);
            else
                mission.restart();
            const double rss = residentMb();
            if (call >= 200)
                rssPeak = std::max(rssPeak, rss);
            if (call == 200)
                rss200 = rss;
            rssLast = rss;
            if (call % 100 == 0 || call == options.calls)
            {
                std::printf("%6zu %9.1f %9zu %9zu %9zu %9zu %8zu %9.1f\n", call, rss,
                            outcomes[Problem::Outcome::Selected], outcomes[Problem::Outcome::ExplorationComplete],
                            outcomes[Problem::Outcome::NoCandidate], outcomes[Problem::Outcome::InvalidStart],
                            mission.missions(), seconds(t0));
                std::fflush(stdout);
            }
        }
        if (options.calls < 200)
        {
            std::printf("soak: fewer than 200 calls, no memory check\n");
            return true;
        }
        const double growth = rssLast - rss200;
        const bool ok = growth <= options.boundMb;
        std::printf(
            "soak: RSS %.2f MiB at call 200, %.2f MiB at call %zu (peak %.2f), growth %.0f KiB, bound %.0f "
            "KiB: %s\n",
            rss200, rssLast, options.calls, rssPeak, growth * 1024.0, options.boundMb * 1024.0, ok ? "PASS" : "FAIL");
        return ok;
    }

    /** Two calls on one map in two threads at once versus one after the other; exit code of the child. */
    int threadCheck(const Options &options, const errt::World &world)
    {
        const std::shared_ptr<const octomap::OcTree> known = world.partiallyKnown(0.3);
        const Eigen::VectorXd x0 = Problem::uavState(*world.start());
        const std::array<std::uint64_t, 2> seeds = {11, 12};

        std::array<std::string, 2> sequential;
        for (std::size_t i = 0; i < 2; ++i)
        {
            Problem problem;
            sequential[i] = fingerprint(problem.solve(known, world.bounds(), x0, parameters(options, seeds[i])));
        }
        // Sequential calls with the same seed agree with each other, so a difference below is the threads'.
        {
            Problem problem;
            if (fingerprint(problem.solve(known, world.bounds(), x0, parameters(options, seeds[0]))) != sequential[0])
            {
                std::printf("threads: the same call made twice one after the other gave different results\n");
                return 5;
            }
        }

        // Thread B starts 0, 0.25, ..., 4.75 ms after thread A (twice each), so that every stage of one call meets
        // every stage of the other at some trial.
        constexpr int kTrials = 40;
        int differing = 0;
        for (int trial = 0; trial < kTrials; ++trial)
        {
            const auto offset = std::chrono::microseconds(250 * (trial % 20));
            std::array<std::string, 2> concurrent;
            std::array<std::string, 2> errors;
            std::mutex mutex;
            std::condition_variable cv;
            int ready = 0;
            auto work = [&](std::size_t i) {
                try
                {
                    Problem problem;
                    {
                        // Start both solves at the same moment (B after its offset).
                        std::unique_lock<std::mutex> lock(mutex);
                        ++ready;
                        cv.notify_all();
                        cv.wait(lock, [&] { return ready == 2; });
                    }
                    if (i == 1)
                        std::this_thread::sleep_for(offset);
                    concurrent[i] =
                        fingerprint(problem.solve(known, world.bounds(), x0, parameters(options, seeds[i])));
                }
                catch (const std::exception &e)
                {
                    errors[i] = e.what();
                }
            };
            std::thread a(work, 0);
            std::thread b(work, 1);
            a.join();
            b.join();
            std::printf("threads: trial %2d (B %4lld us later):", trial + 1, static_cast<long long>(offset.count()));
            for (std::size_t i = 0; i < 2; ++i)
            {
                const bool same = errors[i].empty() && concurrent[i] == sequential[i];
                if (!same)
                    ++differing;
                std::printf(" seed %llu %s%s", static_cast<unsigned long long>(seeds[i]),
                            errors[i].empty() ? (same ? "same" : "DIFFERENT") : "exception: ", errors[i].c_str());
            }
            std::printf("\n");
            std::fflush(stdout);
        }
        std::printf("threads: %d of %d concurrent results differ from the sequential ones\n", differing, 2 * kTrials);
        return differing == 0 ? 0 : 3;
    }

    bool parse(int argc, char **argv, Options &options)
    {
        for (int i = 1; i < argc; ++i)
        {
            const std::string a = argv[i];
            auto value = [&]() -> const char * { return i + 1 < argc ? argv[++i] : nullptr; };
            const char *v = nullptr;
            if (a == "--skip-soak")
                options.soak = false;
            else if (a == "--skip-threads")
                options.threads = false;
            else if ((a == "--calls" || a == "--goals" || a == "--iterations" || a == "--bound-mb") &&
                     (v = value()) != nullptr)
            {
                char *end = nullptr;
                const double x = std::strtod(v, &end);
                if (end == v || *end != '\0' || !(x >= 1.0) || !(x <= 1e8))
                {
                    std::fprintf(stderr, "errt_soak: %s must be a number in [1, 1e8], got '%s'\n", a.c_str(), v);
                    return false;
                }
                if (a == "--calls")
                    options.calls = static_cast<std::size_t>(x);
                else if (a == "--goals")
                    options.goals = static_cast<std::size_t>(x);
                else if (a == "--iterations")
                    options.iterations = static_cast<unsigned int>(x);
                else
                    options.boundMb = x;
            }
            else
            {
                std::fprintf(stderr,
                             "usage: errt_soak [--calls N] [--goals N] [--iterations N] [--bound-mb MB] "
                             "[--skip-soak] [--skip-threads]\n");
                return false;
            }
        }
        return true;
    }
}  // namespace

int main(int argc, char **argv)
{
    Options options;
    if (!parse(argc, argv, options))
        return 2;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    try
    {
        const errt::World world = errt::CaveGenerator(errt::CaveOptions::paperCave(1)).generate();
        bool memoryOk = true;
        bool threadsOk = true;
        if (options.threads)
        {
            // In a child process: a crash of the concurrent calls is reported, and the soak below starts afresh.
            std::fflush(stdout);
            const pid_t child = fork();
            if (child < 0)
            {
                std::perror("errt_soak: fork");
                return 1;
            }
            if (child == 0)
            {
                int code = 4;
                try
                {
                    code = threadCheck(options, world);
                }
                catch (const std::exception &e)
                {
                    std::printf("threads: exception: %s\n", e.what());
                }
                std::fflush(stdout);
                _exit(code);
            }
            int status = 0;
            waitpid(child, &status, 0);
            if (WIFSIGNALED(status))
            {
                std::printf("threads: RESULT crash (signal %d: %s)\n", WTERMSIG(status), strsignal(WTERMSIG(status)));
                threadsOk = false;
            }
            else
            {
                const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 4;
                std::printf("threads: RESULT %s\n", code == 0 ? "same results concurrently as sequentially"
                                                    : code == 3
                                                        ? "different results concurrently than sequentially (no crash)"
                                                    : code == 5 ? "sequential calls are not reproducible"
                                                                : "the check failed (exception)");
                threadsOk = code == 0;
            }
            std::fflush(stdout);
        }
        if (options.soak)
            memoryOk = soak(options, world);
        return !memoryOk ? 1 : !threadsOk ? 3 : 0;
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "errt_soak: %s\n", e.what());
        return 1;
    }
}
