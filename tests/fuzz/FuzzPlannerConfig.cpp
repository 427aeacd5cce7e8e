// libFuzzer target: the YAML reading of every configuration (yamlLoadText: one document, the line of an error), the
// YAML planner configuration (parsePlannerConfig) and the mission tuning
// (loadMissionTuning, planner keys plus a `mission:` section) of the CLI. CliError and yaml-cpp's exceptions are
// expected rejections; anything else is a finding, as is an accepted configuration that does not validate.

#include "FuzzCommon.h"

#include "CliError.h"
#include "MissionConfig.h"
#include "PlannerConfig.h"
#include "YamlFields.h"

#include <errt/mission/MissionOptions.h>

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
    errt::fuzz::quietOmpl();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    bool accepted = false;
    try
    {
        errt::ExplorationProblem::Parameters parameters;
        const auto sections = errt::cli::parsePlannerConfig(errt::cli::yamlLoadText(text, "fuzz.yaml"), "fuzz.yaml",
                                                            parameters, {"mission"});
        if (!parameters.validate().empty())
            __builtin_trap();  // an accepted configuration is a valid one
        accepted = true;
        (void)sections;
    }
    catch (const errt::cli::CliError &)
    {
    }
    catch (const YAML::Exception &)
    {
    }
    if (!accepted)
        return 0;
    // The same text as a mission tuning file: planner keys and the `mission:` section.
    static const errt::fuzz::TempFile file(".yaml");
    if (!file.write(data, size))
        return 0;
    try
    {
        errt::MissionOptions options;
        errt::cli::loadMissionTuning(file.path(), options);
        if (!options.validate().empty() || !options.planner.validate().empty())
            __builtin_trap();
    }
    catch (const errt::cli::CliError &)
    {
    }
    catch (const YAML::Exception &)
    {
    }
    return 0;
}
