#include "MissionOutputs.h"
#include "OutputFiles.h"

#include "CliError.h"
#include "DataDirectories.h"
#include "MissionConfig.h"
#include "YamlFields.h"
#include "world/OcTreeFile.h"

#include <errt/Exception.h>

#include <errt/mission/DiscoverableSpace.h>
#include <errt/mission/DiscoverySimulator.h>

#include <octomap/OcTree.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <vector>

#ifndef ERRT_SCRIPT_DIR
#define ERRT_SCRIPT_DIR ""
#endif

namespace
{
    nlohmann::json number(double v)
    {
        return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
    }

    /** Top-down view of the known map: per (x, y) column of the world, the numbers of free, occupied and unknown
     *  voxels known at the end. */
    void writeTopDown(const std::filesystem::path &path, const errt::ExplorationMission &mission)
    {
        const auto &tree = *mission.discovery().knownMap();
        const errt::World &world = mission.world();
        const double res = world.resolution();
        const Eigen::Vector3i dims = world.dims();
        const Eigen::Vector3d lo = world.bounds().min;
        // Voxel centres of the world: the first centre at or above the lower bound.
        const Eigen::Vector3d first = ((lo / res).array().floor() + 0.5).matrix() * res;
        auto out = errt::cli::openOutputFile(path);
        out << "x,y,free,occupied,unknown,truth_free\n";
        for (int ix = 0; ix < dims.x(); ++ix)
            for (int iy = 0; iy < dims.y(); ++iy)
            {
                int nFree = 0, nOcc = 0, nUnknown = 0, nTruthFree = 0;
                const double x = first.x() + ix * res, y = first.y() + iy * res;
                for (int iz = 0; iz < dims.z(); ++iz)
                {
                    const Eigen::Vector3d c(x, y, first.z() + iz * res);
                    nTruthFree += world.isFree(c) ? 1 : 0;
                    const octomap::OcTreeNode *node = tree.search(c.x(), c.y(), c.z());
                    if (node == nullptr)
                        ++nUnknown;
                    else if (tree.isNodeOccupied(node))
                        ++nOcc;
                    else
                        ++nFree;
                }
                out << x << ',' << y << ',' << nFree << ',' << nOcc << ',' << nUnknown << ',' << nTruthFree << '\n';
            }
        errt::cli::closeOutputFile(out, path);
    }
}  // namespace

nlohmann::json errt::cli::summaryJson(const MissionSummary &s)
{
    nlohmann::json j;
    j["outcome"] = toString(s.outcome);
    j["message"] = s.message;
    j["coverage_final"] = s.coverageFinal;
    j["discoverable_voxels"] = s.discoverableVoxels;
    j["discovered_voxels"] = s.discoveredVoxels;
    j["known_voxels"] = s.knownVoxels;
    j["world_voxels"] = s.worldVoxels;
    j["time_to_90_s"] = number(s.timeTo90);
    j["time_to_100_s"] = number(s.timeTo100);
    j["distance_to_90_m"] = number(s.distanceTo90);
    j["distance_to_100_m"] = number(s.distanceTo100);
    j["mission_time_s"] = s.missionTime;
    j["flight_time_s"] = s.flightTime;
    j["planning_time_s"] = s.planningTime;
    j["charged_planning_time_s"] = s.chargedPlanningTime;
    j["distance_m"] = s.distance;
    j["planning_calls"] = s.planningCalls;
    j["in_flight_replans"] = s.inFlightReplans;
    j["goal_fallbacks"] = s.goalFallbacks;
    j["failed_plans"] = s.failedPlans;
    j["rejected_turns"] = s.rejectedTurns;
    j["planning_time_p50_s"] = s.planningTimeP50;
    j["planning_time_p95_s"] = s.planningTimeP95;
    j["planning_time_max_s"] = s.planningTimeMax;
    j["planning_stages_s"] = {{"goals_s", s.stageGoals}, {"tree_s", s.stageTree}, {"improve_s", s.stageImprove},
                              {"gain_s", s.stageGain},   {"nmpc_s", s.stageNmpc}, {"select_s", s.stageSelect}};
    j["collisions"] = s.collisions;
    return j;
}

const std::vector<std::string> &errt::cli::missionOutputNames()
{
    static const std::vector<std::string> names{"summary.json", "tuning.yaml",    "coverage.csv",    "trajectory.csv",
                                                "plans.csv",    "candidates.csv", "map_topdown.csv", "final_map.bt",
                                                "coverage.png", "map.png"};
    return names;
}

void errt::cli::refuseInputsAmongOutputs(const std::string &dir,
                                         const std::vector<std::pair<std::string, std::string>> &inputs)
{
    namespace fs = std::filesystem;
    for (const auto &[flag, path] : inputs)
        for (const std::string &name : missionOutputNames())
        {
            std::error_code ec;
            if (fs::equivalent(path, fs::path(dir) / name, ec) && !ec)
                throw CliError("--out " + dir + ": the " + flag + " file " + path + " is the mission's " + name +
                               " there, which the mission would overwrite; give another --out (or copy the file)");
        }
}

void errt::cli::writeMissionOutputs(const std::string &dir, const ExplorationMission &mission,
                                    const MissionSummary &summary, const nlohmann::json &extra)
{
    namespace fs = std::filesystem;
    createOutputFolder(dir);
    const fs::path root(dir);
    const MissionLog &log = mission.log();
    // An earlier mission's results (a summary.json) are replaced as a whole: its summary goes first, and so do
    // its pictures (they must not sit next to this mission's results with --no-plots, or when drawing fails); a
    // folder without a summary.json keeps its pictures. This summary is written last: a folder without one holds
    // no complete mission (e.g. after a write error).
    std::error_code ignored;
    if (fs::exists(root / "summary.json", ignored))
        for (const char *earlier : {"summary.json", "coverage.png", "map.png"})
        {
            std::error_code ec;
            fs::remove(root / earlier, ec);
            if (ec)
                throw CliError("cannot remove the earlier " + (root / earlier).string() + ": " + ec.message());
        }

    {
        // The tuning the mission ran with, flags and seed included: `--tuning DIR/tuning.yaml` on the same world
        // and start flies the same mission.
        const fs::path path = root / "tuning.yaml";
        auto out = errt::cli::openOutputFile(path);
        const Eigen::Vector3d &start = mission.start();
        const std::string world = extra.contains("world") && extra["world"].is_string()
                                      ? extra["world"].get<std::string>()
                                      : mission.world().description();
        out << "# The tuning this mission ran with (command-line flags and the mission seed included). To fly it\n"
            << "# again:\n#   errt explore --world " << world << " --start " << yamlNumberText(start.x()) << " "
            << yamlNumberText(start.y()) << " " << yamlNumberText(start.z()) << " --resolution "
            << yamlNumberText(mission.world().resolution()) << " --tuning " << path.string() << "\n";
        writeMissionTuning(out, mission.options());
        errt::cli::closeOutputFile(out, path);
    }
    {
        const fs::path path = root / "coverage.csv";
        auto out = errt::cli::openOutputFile(path);
        out << "time_s,distance_m,coverage,known_voxels\n";
        for (const auto &c : log.coverage)
            out << c.time << ',' << c.distance << ',' << c.coverage << ',' << c.knownVoxels << '\n';
        errt::cli::closeOutputFile(out, path);
    }
    {
        const fs::path path = root / "trajectory.csv";
        auto out = errt::cli::openOutputFile(path);
        out << "t,flight_t,x,y,z,vx,vy,vz,thrust,roll_ref,pitch_ref\n";
        for (const auto &s : log.trajectory)
            out << s.time << ',' << s.flightTime << ',' << s.position.x() << ',' << s.position.y() << ','
                << s.position.z() << ',' << s.velocity.x() << ',' << s.velocity.y() << ',' << s.velocity.z() << ','
                << s.input.x() << ',' << s.input.y() << ',' << s.input.z() << '\n';
        errt::cli::closeOutputFile(out, path);
    }
    {
        const fs::path path = root / "plans.csv";
        auto out = errt::cli::openOutputFile(path);
        out << "time_s,in_flight,outcome,goals,reached,goal_fallback,rejected_turn,iterations,selected_length_m,"
               "selected_gain,"
               "coverage,total_s,goals_s,tree_s,improve_s,gain_s,nmpc_s,select_s\n";
        for (const auto &p : log.plans)
            out << p.time << ',' << (p.inFlight ? 1 : 0) << ',' << toString(p.outcome) << ',' << p.goals << ','
                << p.reached << ',' << (p.goalFallback ? 1 : 0) << ',' << (p.rejectedTurn ? 1 : 0) << ','
                << p.iterations << ',' << p.selectedLength << ',' << p.selectedGain << ',' << p.coverage << ','
                << p.times.total << ',' << p.times.goals << ',' << p.times.tree << ',' << p.times.improve << ','
                << p.times.gain << ',' << p.times.nmpc << ',' << p.times.select << '\n';
        errt::cli::closeOutputFile(out, path);
    }
    {
        const fs::path path = root / "candidates.csv";
        auto out = errt::cli::openOutputFile(path);
        out << "candidate,selected,point,x,y,z\n";
        const auto &set = log.lastCandidates;
        for (std::size_t i = 0; i < set.paths.size(); ++i)
            for (std::size_t k = 0; k < set.paths[i].size(); ++k)
            {
                const auto &p = set.paths[i][k];
                out << i << ',' << (static_cast<int>(i) == set.selected ? 1 : 0) << ',' << k << ',' << p.x() << ','
                    << p.y() << ',' << p.z() << '\n';
            }
        errt::cli::closeOutputFile(out, path);
    }
    writeTopDown(root / "map_topdown.csv", mission);
    const fs::path mapPath = root / "final_map.bt";
    try
    {
        errt::detail::writeOcTreeFile(mapPath.string(), *mission.discovery().knownMap(), mission.start(),
                                      "known map at the end of the mission");
    }
    catch (const errt::Exception &e)
    {
        throw CliError(e.what());
    }
    {
        nlohmann::json j = summaryJson(summary);
        j.update(extra);
        const fs::path path = root / "summary.json";
        auto out = errt::cli::openOutputFile(path);
        out << j.dump(2) << '\n';
        errt::cli::closeOutputFile(out, path);
    }
}

std::string errt::cli::runPlotScript(const std::string &scriptName, const std::vector<std::string> &arguments)
{
    namespace fs = std::filesystem;
    fs::path script;
    for (const fs::path &directory : dataDirectories(ERRT_SCRIPT_DIR, "scripts"))
        if (fs::exists(directory / scriptName))
        {
            script = directory / scriptName;
            break;
        }
    if (script.empty())
        return "the plotting script " + scriptName + " was not found";
    const char *python = std::getenv("ERRT_PYTHON");
    const std::string interpreter = python != nullptr && python[0] != '\0' ? python : "/usr/bin/python3";
    // Every word single-quoted for the shell (a quote inside becomes '\'').
    const auto quote = [](const std::string &word) {
        std::string quoted = "'";
        for (const char c : word)
            quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
        return quoted + "'";
    };
    std::string command = quote(interpreter) + " " + quote(script.string());
    for (const auto &argument : arguments)
        command += " " + quote(argument);
    command += " 2>&1";
    std::string output;
    FILE *pipe = popen(command.c_str(), "r");
    if (pipe == nullptr)
        return "cannot run " + interpreter;
    char buffer[512];
    while (fgets(buffer, sizeof buffer, pipe) != nullptr)
        output += buffer;
    const int status = pclose(pipe);
    if (status != 0)
    {
        while (!output.empty() && (output.back() == '\n' || output.back() == '\r'))
            output.pop_back();
        const auto lastLine = output.rfind('\n');
        return interpreter + " " + script.filename().string() + " failed" +
               (output.empty() ? std::string()
                               : ": " + output.substr(lastLine == std::string::npos ? 0 : lastLine + 1));
    }
    return {};
}

std::string errt::cli::plotMission(const std::string &dir)
{
    return runPlotScript("plot_mission.py", {dir});
}
