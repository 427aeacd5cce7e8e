// NMPC actuation cost (errt::NmpcSolver): per-solve time, cold and warm-started, on cave-shaped paths, and the
// NMPC stage of one ERRT call (40 candidate paths). Counters: iterations per solve, time per iteration, and the
// median and 95th percentile of the per-solve wall time (ms). See docs/nmpc.md for the figures.

#include "BenchmarkStatistics.h"

#include <errt/nmpc/NmpcSolver.h>
#include <errt/nmpc/UavModel.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace
{
    using Path = std::vector<Eigen::Vector3d>;

    constexpr double kSpacing = 0.75;  // the paper's interpolation length

    /** Straight, turning and climbing paths from one start, like the candidates of one ERRT call in a cave. */
    std::vector<Path> cavePaths(int count, unsigned int seed)
    {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> uniform(0.0, 1.0);
        const Eigen::Vector3d start(0.0, 0.0, 1.5);
        // Four trunks leave the start (tree branches share prefixes).
        std::vector<Path> trunks;
        for (int t = 0; t < 4; ++t)
        {
            Path p{start};
            double yaw = t * M_PI / 2 + (uniform(rng) - 0.5);
            for (int i = 0; i < 30; ++i)
            {
                if (uniform(rng) < 0.15)
                    yaw += (uniform(rng) - 0.5) * M_PI / 2;
                const double dz = uniform(rng) < 0.2 ? (uniform(rng) - 0.5) * 0.6 : 0.0;
                p.push_back(p.back() + kSpacing * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), dz).normalized());
            }
            trunks.push_back(p);
        }
        std::vector<Path> paths;
        for (int c = 0; c < count; ++c)
        {
            const Path &trunk = trunks[static_cast<std::size_t>(c % 4)];
            const int length = 10 + static_cast<int>(uniform(rng) * 51);  // 10..60 points
            const int shared = std::min(length, 3 + static_cast<int>(uniform(rng) * std::min(length - 3, 27)));
            Path p(trunk.begin(), trunk.begin() + shared);
            const Eigen::Vector3d d = (p[shared - 1] - p[shared - 2]).normalized();
            double yaw = std::atan2(d.y(), d.x());
            if (uniform(rng) < 0.5)  // a turn at the branch, up to 90 degrees
                yaw += (uniform(rng) < 0.5 ? 1 : -1) * M_PI / 2 * uniform(rng);
            while (static_cast<int>(p.size()) < length)
            {
                if (uniform(rng) < 0.1)
                    yaw += (uniform(rng) - 0.5) * M_PI / 2;
                const double dz = uniform(rng) < 0.15 ? (uniform(rng) - 0.5) * 0.8 : 0.0;
                p.push_back(p.back() + kSpacing * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), dz).normalized());
            }
            paths.push_back(p);
        }
        return paths;
    }

    Path shapedPath(int shape)
    {
        const Eigen::Vector3d start(0.0, 0.0, 1.5);
        Path p{start};
        for (int i = 1; i < 40; ++i)
        {
            Eigen::Vector3d step = Eigen::Vector3d::UnitX();
            if (shape == 1 && i > 15)  // a sharp 90 degree turn
                step = Eigen::Vector3d::UnitY();
            if (shape == 2 && i > 10 && i <= 20)  // a climb of 45 degrees
                step = Eigen::Vector3d(1, 0, 1).normalized();
            p.push_back(p.back() + kSpacing * step);
        }
        return p;
    }

    const char *shapeName(int shape)
    {
        return shape == 0 ? "straight" : shape == 1 ? "turn90" : "climb";
    }

    errt::NmpcOptions optionsFor(int formulation, int hessian, int linearSolver = 0)
    {
        errt::NmpcOptions o;
        o.linearSolver =
            linearSolver == 0 ? errt::NmpcOptions::LinearSolver::Frontal : errt::NmpcOptions::LinearSolver::Mumps;
        o.formulation = formulation == 0 ? errt::NmpcOptions::Formulation::MultipleShooting
                                         : errt::NmpcOptions::Formulation::SingleShooting;
        o.hessian = hessian == 0   ? errt::NmpcOptions::Hessian::Exact
                    : hessian == 1 ? errt::NmpcOptions::Hessian::GaussNewton
                                   : errt::NmpcOptions::Hessian::LimitedMemory;
        return o;
    }

    /** Adds median/p95 per-solve wall time [ms], iterations per solve and time per iteration [ms]. */
    void report(benchmark::State &state, std::vector<double> times, long iterations, int failures)
    {
        if (times.empty())
            return;
        double total = 0.0;
        for (double t : times)
            total += t;
        const auto n = static_cast<double>(times.size());
        state.counters["median_ms"] = 1e3 * errt::bench::median(times);
        state.counters["p95_ms"] = 1e3 * errt::bench::quantile(times, 0.95);
        state.counters["iter_per_solve"] = static_cast<double>(iterations) / n;
        state.counters["ms_per_iter"] = iterations > 0 ? 1e3 * total / static_cast<double>(iterations) : 0.0;
        state.counters["failures"] = failures;
    }

    /** One cold solve (default start) per benchmark iteration, cycling through the cave paths. */
    void BM_NmpcColdSolve(benchmark::State &state)
    {
        auto model = std::make_shared<errt::UavModel>();
        errt::NmpcSolver solver(model, optionsFor(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                                                  static_cast<int>(state.range(2))));
        const std::vector<Path> paths = cavePaths(40, 7);
        const Eigen::VectorXd x0 = model->restState(paths[0][0]);
        std::vector<double> times;
        long iterations = 0;
        int failures = 0;
        std::size_t k = 0;
        for (auto _ : state)
        {
            const errt::NmpcSummary s = solver.solve(paths[k++ % paths.size()], x0);
            times.push_back(s.solveTime);
            iterations += s.iterations;
            failures += s.succeeded() ? 0 : 1;
        }
        report(state, times, iterations, failures);
        state.SetLabel(std::string(state.range(0) == 0 ? "multiple-shooting" : "single-shooting") + ", " +
                       (state.range(1) == 0   ? "exact"
                        : state.range(1) == 1 ? "gauss-newton"
                                              : "l-bfgs") +
                       (state.range(2) == 0 ? ", frontal" : ", mumps"));
    }
    BENCHMARK(BM_NmpcColdSolve)
        ->ArgNames({"formulation", "hessian", "solver"})
        ->Args({0, 0, 0})
        ->Args({0, 0, 1})
        ->Args({0, 1, 0})
        ->Args({0, 1, 1})
        ->Args({0, 2, 0})
        ->Args({1, 0, 0})
        ->Args({1, 0, 1})
        ->Args({1, 1, 0})
        ->Unit(benchmark::kMillisecond);

    /** Cold and warm (from the path's own previous solution) solves of straight, turning and climbing paths. */
    void BM_NmpcShapes(benchmark::State &state)
    {
        auto model = std::make_shared<errt::UavModel>();
        errt::NmpcSolver solver(model, optionsFor(0, 0, static_cast<int>(state.range(2))));
        const Path path = shapedPath(static_cast<int>(state.range(0)));
        const bool warm = state.range(1) != 0;
        const Eigen::VectorXd x0 = model->restState(path[0]);
        const errt::NmpcSummary first = solver.solve(path, x0);
        std::vector<double> times;
        long iterations = 0;
        int failures = 0;
        for (auto _ : state)
        {
            const errt::NmpcSummary s = warm ? solver.solve(path, x0, first.inputs) : solver.solve(path, x0);
            times.push_back(s.solveTime);
            iterations += s.iterations;
            failures += s.succeeded() ? 0 : 1;
        }
        report(state, times, iterations, failures);
        state.SetLabel(std::string(shapeName(static_cast<int>(state.range(0)))) + (warm ? ", warm" : ", cold") +
                       (state.range(2) == 0 ? ", frontal" : ", mumps"));
    }
    BENCHMARK(BM_NmpcShapes)
        ->ArgNames({"shape", "warm", "solver"})
        ->ArgsProduct({{0, 1, 2}, {0, 1}, {0, 1}})
        ->Unit(benchmark::kMillisecond);

    /**
     * The NMPC stage of one ERRT call: 40 candidate paths from the same measured state, solved one after the
     * other. Mode 0: every solve from the default start. Mode 1: each warm-started from the solution of the
     * previous candidate (a different path). Mode 2: each warm-started from its own solution of an earlier
     * call (the same candidates solved again, e.g. by a replanning loop that keeps its tree).
     */
    void BM_Nmpc40Candidates(benchmark::State &state)
    {
        auto model = std::make_shared<errt::UavModel>();
        errt::NmpcSolver solver(model, optionsFor(0, 0, static_cast<int>(state.range(1))));
        const std::vector<Path> paths = cavePaths(40, 7);
        const Eigen::VectorXd x0 = model->restState(paths[0][0]);
        const int mode = static_cast<int>(state.range(0));
        std::vector<std::vector<Eigen::VectorXd>> own;
        for (const Path &p : paths)
            own.push_back(solver.solve(p, x0).inputs);
        std::vector<double> times;
        long iterations = 0;
        int failures = 0;
        for (auto _ : state)
        {
            std::vector<Eigen::VectorXd> previous;
            for (std::size_t i = 0; i < paths.size(); ++i)
            {
                errt::NmpcSummary s;
                if (mode == 1 && !previous.empty())
                    s = solver.solve(paths[i], x0, previous);
                else if (mode == 2)
                    s = solver.solve(paths[i], x0, own[i]);
                else
                    s = solver.solve(paths[i], x0);
                previous = s.inputs;
                times.push_back(s.solveTime);
                iterations += s.iterations;
                failures += s.succeeded() ? 0 : 1;
            }
        }
        report(state, times, iterations, failures);
        state.SetLabel(std::string(mode == 0   ? "cold"
                                   : mode == 1 ? "warm from previous candidate"
                                               : "warm from own solution") +
                       (state.range(1) == 0 ? ", frontal" : ", mumps"));
    }
    BENCHMARK(BM_Nmpc40Candidates)
        ->ArgNames({"mode", "solver"})
        ->ArgsProduct({{0, 1, 2}, {0, 1}})
        ->Unit(benchmark::kMillisecond);
}  // namespace
