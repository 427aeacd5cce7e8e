#pragma once

#include <errt/mission/ExplorationMission.h>
#include <errt/mission/MissionSummary.h>

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace errt::cli
{
    /** @brief The summary as the JSON object of summary.json (NaN figures are null). */
    nlohmann::json summaryJson(const MissionSummary &summary);

    /**
     * @brief Write a finished mission's files into @p dir (created if needed): summary.json, coverage.csv,
     * trajectory.csv, plans.csv, candidates.csv, map_topdown.csv, final_map.bt and tuning.yaml (the mission's
     * options as a tuning file, writeMissionTuning()). @p extra is merged into
     * summary.json (world, planner, tuning, seed, ...). An earlier mission's summary.json and pictures in @p dir are
     * removed first (a folder without a summary.json keeps its pictures); summary.json is written last, so a folder
     * without one holds no complete mission.
     * @throws CliError when a file cannot be written.
     */
    void writeMissionOutputs(const std::string &dir, const ExplorationMission &mission, const MissionSummary &summary,
                             const nlohmann::json &extra);

    /** @brief The names of the files a mission writes into its folder (writeMissionOutputs(), plotMission()). */
    const std::vector<std::string> &missionOutputNames();

    /**
     * @brief Throw CliError when one of @p inputs (flag, path) is a file that a mission writes in @p dir (it would be
     * overwritten, e.g. `--world DIR/final_map.bt --out DIR`). Call before the mission.
     */
    void refuseInputsAmongOutputs(const std::string &dir,
                                  const std::vector<std::pair<std::string, std::string>> &inputs);

    /**
     * @brief Draw the mission's pictures (coverage.png, map.png) from the files in @p dir with the plotting
     * script and Debian's python3 + matplotlib. Returns an empty string on success, else why it failed (the
     * mission's files stay valid).
     */
    std::string plotMission(const std::string &dir);

    /**
     * @brief Run the plotting script @p scriptName (found next to the sources in the build tree, or in
     * share/errt/scripts once installed) with Debian's python3 (or $ERRT_PYTHON) and @p arguments. Returns an
     * empty string on success, else why it failed (the script's last output line).
     */
    std::string runPlotScript(const std::string &scriptName, const std::vector<std::string> &arguments);
}  // namespace errt::cli
