#include "CliError.h"
#include "Commands.h"

#include <errt/Exception.h>

#include <CLI/CLI.hpp>
#include <ompl/util/Console.h>

#include <exception>
#include <iostream>

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    CLI::App app{"errt: Exploration-RRT planning, missions and benchmarks"};
    app.require_subcommand(1);
    app.set_help_all_flag("--help-all", "Show help for every subcommand");
    errt::cli::registerWorldCommand(app);
    errt::cli::registerNmpcCommand(app);
    errt::cli::registerPlanCommand(app);
    errt::cli::registerExploreCommand(app);
    errt::cli::registerBenchCommand(app);

    try
    {
        app.parse(argc, argv);
    }
    catch (const CLI::CallForHelp &e)
    {
        return app.exit(e);
    }
    catch (const CLI::CallForAllHelp &e)
    {
        return app.exit(e);
    }
    catch (const CLI::ParseError &e)
    {
        std::cerr << "errt: error: " << e.what() << " (see --help)" << std::endl;
        return 2;
    }
    catch (const errt::cli::CliError &e)
    {
        std::cerr << "errt: error: " << e.what() << std::endl;
        return 2;
    }
    catch (const std::exception &e)
    {
        std::cerr << "errt: error: " << e.what() << std::endl;
        return 1;
    }
    return 0;
}
