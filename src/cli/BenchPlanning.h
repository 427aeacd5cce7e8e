#pragma once

namespace CLI
{
    class App;
}

namespace errt::cli
{
    /**
     * @brief Register `bench planning` on the `bench` command @p bench: an ompl::tools::Benchmark of ERRT, OMPL's
     * RRTstar, the NBV-style planner and ERRT without NMPC on the shipped exploration snapshots.
     */
    void registerBenchPlanningCommand(CLI::App &bench);
}  // namespace errt::cli
