#pragma once

namespace CLI
{
    class App;
}

namespace errt::cli
{
    /** @brief Register `errt world ...` (generate, info). */
    void registerWorldCommand(CLI::App &app);

    /** @brief Register `errt nmpc` (actuation cost of a path). */
    void registerNmpcCommand(CLI::App &app);

    /** @brief Register `errt plan` (one exploration planning call on a known map). */
    void registerPlanCommand(CLI::App &app);
    /** @brief Register `errt explore` (an exploration mission in simulation). */
    void registerExploreCommand(CLI::App &app);
    /** @brief Register `errt bench ...` (exploration, merge). */
    void registerBenchCommand(CLI::App &app);
}  // namespace errt::cli
