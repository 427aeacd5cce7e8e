// libFuzzer target: the YAML reading of every configuration (yamlLoadText: one document, the line of an error), the
// YAML planner configuration (parsePlannerConfig), the mission tuning (loadMissionTuning, planner keys plus a
// `mission:` section) and the NMPC configuration of `errt nmpc --config` (parseNmpcConfig) of the CLI. CliError and
// yaml-cpp's exceptions are expected rejections; anything else is a finding, as is an accepted configuration that
// does not validate.

#include "FuzzCommon.h"

#include "CliError.h"
#include "MissionConfig.h"
#include "NmpcConfig.h"
#include "PlannerConfig.h"
#include "YamlFields.h"

#include <errt/mission/MissionOptions.h>
#include <errt/nmpc/UavModel.h>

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
    YAML::Node node;
    try
    {
        node = errt::cli::yamlLoadText(text, "fuzz.yaml");
    }
    catch (const errt::cli::CliError &)
    {
        return 0;
    }
    // The same document as an NMPC configuration: an accepted one is valid for its model.
    try
    {
        const errt::cli::NmpcConfig nmpc = errt::cli::parseNmpcConfig(node, "fuzz.yaml");
        if (!nmpc.model.isValid(nullptr) || !nmpc.options.isValid(errt::UavModel(nmpc.model), nullptr) ||
            nmpc.ipoptOptionWhere.size() != nmpc.options.ipoptOptions.size())
            __builtin_trap();
    }
    catch (const errt::cli::CliError &)
    {
    }
    catch (const YAML::Exception &)
    {
    }
    bool accepted = false;
    try
    {
        errt::ExplorationProblem::Parameters parameters;
        const auto sections = errt::cli::parsePlannerConfig(node, "fuzz.yaml", parameters, {"mission"});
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
