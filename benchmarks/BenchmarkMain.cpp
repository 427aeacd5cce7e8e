// The micro-benchmarks' main: Google Benchmark's, with OMPL's log lowered to warnings first, so that the planners'
// information lines do not run into the results (and `--benchmark_format=json` stays valid JSON).

#include <benchmark/benchmark.h>
#include <ompl/util/Console.h>

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
