// `errt bench`: benchmarks. One registration function per subcommand (declared in BenchCommand.h).

#include "BenchCommand.h"
#include "BenchPlanning.h"
#include "Commands.h"

#include <CLI/CLI.hpp>

void errt::cli::registerBenchCommand(CLI::App &app)
{
    CLI::App *bench = app.add_subcommand(
        "bench",
        "Benchmarks: exploration missions over seeds, tunings and worlds (exploration, merge) and planning calls "
        "on saved snapshots (planning)");
    bench->require_subcommand(1);
    // Exploration missions and the merging of their shards (BenchExploration.cpp).
    registerBenchExplorationCommand(*bench);
    registerBenchMergeCommand(*bench);
    registerBenchPlanningCommand(*bench);  // ompl::tools::Benchmark on saved snapshots
}
