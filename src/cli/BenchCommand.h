#pragma once

namespace CLI
{
    class App;
}

namespace errt::cli
{
    /** @brief Register `bench exploration` (a sweep of missions) on the `bench` command @p bench. */
    void registerBenchExplorationCommand(CLI::App &bench);
    /** @brief Register `bench merge` (join the folders of sharded `bench exploration` runs) on @p bench. */
    void registerBenchMergeCommand(CLI::App &bench);
}  // namespace errt::cli
