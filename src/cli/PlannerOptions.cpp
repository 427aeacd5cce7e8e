#include "PlannerOptions.h"

#include "CliError.h"
#include "IntegerOption.h"
#include "PlannerConfig.h"

#include <CLI/CLI.hpp>

void errt::cli::PlannerOptions::add(CLI::App &command, const std::string &iterationsHelp, const std::string &seedHelp)
{
    command.add_option("--config", config_,
                       "Planner parameters: a YAML file (Table I keys) or a preset: greedy, conservative; the options "
                       "below override it");
    goalsOption_ = command.add_option("--goals", goals_, "n_goal: candidate goals")
                       ->capture_default_str()
                       ->transform(integerIn(std::size_t{1}, std::size_t{10000}));
    iterationsOption_ = command.add_option("--iterations", iterations_, iterationsHelp)
                            ->capture_default_str()
                            ->transform(integerIn(1u, ExplorationProblem::Parameters::kMaxIterations));
    seedOption_ = command.add_option("--seed", seed_, seedHelp)
                      ->capture_default_str()
                      ->transform(integerIn(std::uint64_t{1}, std::uint64_t{4294967295u}));
}

errt::ExplorationProblem::Parameters errt::cli::PlannerOptions::parameters() const
{
    ExplorationProblem::Parameters p;
    if (!config_.empty())
    {
        try
        {
            loadPlannerConfig(config_, p);
        }
        catch (const CliError &e)
        {
            throw CliError(std::string("--config: ") + e.what());
        }
    }
    const auto given = [&](const CLI::Option *option) { return config_.empty() || (option && option->count() > 0); };
    if (given(goalsOption_))
        p.nGoal = goals_;
    if (given(iterationsOption_))
        p.iter = iterations_;
    if (given(seedOption_))
        p.seed = seed_;
    return p;
}
