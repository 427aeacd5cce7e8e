#pragma once

#include <errt/planners/ExplorationProblem.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace CLI
{
    class App;
    class Option;
}  // namespace CLI

namespace errt::cli
{
    /**
     * @brief The planner options that `errt plan` and `errt bench planning` share: --config (a YAML file or a
     *        preset), --goals (n_goal), --iterations (iter) and --seed; the three numbers override the file.
     */
    class PlannerOptions
    {
    public:
        /** @brief Register the four options on @p command, with the help texts of --iterations and --seed. */
        void add(CLI::App &command, const std::string &iterationsHelp, const std::string &seedHelp);

        /**
         * @brief The planner parameters: --config first (loadPlannerConfig(); errors prefixed "--config: "), then
         *        --goals, --iterations and --seed where given, or always without --config (so that their defaults
         *        hold). Not validated.
         * @throws CliError
         */
        ExplorationProblem::Parameters parameters() const;

        /** @brief --config as given ("" when absent). */
        const std::string &config() const { return config_; }

    private:
        std::string config_;
        std::size_t goals_{40};
        unsigned int iterations_{1500};
        std::uint64_t seed_{1};
        const CLI::Option *goalsOption_{nullptr};
        const CLI::Option *iterationsOption_{nullptr};
        const CLI::Option *seedOption_{nullptr};
    };
}  // namespace errt::cli
