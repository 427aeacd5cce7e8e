#pragma once

namespace CLI
{
    class App;
}

namespace errt::cli
{
    /** @brief Register `errt world ...` (generate, info). */
    void registerWorldCommand(CLI::App &app);
}  // namespace errt::cli
