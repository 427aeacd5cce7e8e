// `errt bench exploration`: exploration missions over planners x tunings x worlds x seeds, with a per-run table,
// coverage samples, a Markdown summary and figures; `errt bench merge`: join the folders of sharded sweeps.
//
// Files of an output folder:
//   bench.json    the sweep (lists, runs, seed base, overrides) and which part of it the folder holds
//   runs.csv      one row per run, in the canonical run order (column `run` = the run's index in the sweep)
//   coverage.csv  every run's coverage samples
//   summary.md    tables per planner x tuning x world (the wall-clock section last)
//   *.png         figures drawn by plot_bench.py
//   runs/         each run's mission folder (--keep-runs)

#include "BenchCommand.h"
#include "CliError.h"
#include "IntegerOption.h"
#include "MissionConfig.h"
#include "MissionOutputs.h"
#include "OutputFiles.h"
#include "StopSignal.h"
#include "TextFile.h"
#include "WorldSource.h"
#include "YamlFields.h"
#include "common/OrderStatistics.h"

#include <errt/Exception.h>
#include <errt/mission/ExplorationMission.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
    namespace fs = std::filesystem;
    using errt::cli::CliError;
    using errt::cli::require;

    // ---------------------------------------------------------------------------------------------------------
    // Planners

    /** The planners a mission can fly. A new one is one entry here (and its setting in applyPlanner). */
    const std::vector<std::string> &missionPlanners()
    {
        static const std::vector<std::string> planners{"errt", "nbvp", "frontier"};
        return planners;
    }

    /** Select @p planner in @p options. */
    void applyPlanner(const std::string &planner, errt::MissionOptions &options)
    {
        const auto &known = missionPlanners();
        std::string list;
        for (const auto &p : known)
            list += (list.empty() ? "" : ", ") + p;
        require(std::find(known.begin(), known.end(), planner) != known.end() &&
                    errt::plannerFromString(planner, options.planner.planner),
                "--planners: unknown planner '" + planner + "'; the missions support: " + list);
    }

    // ---------------------------------------------------------------------------------------------------------
    // CSV

    std::string csvField(const std::string &value)
    {
        if (value.find_first_of(",\"\n\r") == std::string::npos)
            return value;
        std::string quoted = "\"";
        for (const char c : value)
        {
            if (c == '"')
                quoted += "\"\"";
            else
                quoted += (c == '\n' || c == '\r') ? ' ' : c;
        }
        return quoted + "\"";
    }

    std::string csvLine(const std::vector<std::string> &fields)
    {
        std::string line;
        for (std::size_t i = 0; i < fields.size(); ++i)
            line += (i == 0 ? "" : ",") + csvField(fields[i]);
        return line;
    }

    std::vector<std::string> parseCsvLine(const std::string &line, const std::string &where)
    {
        std::vector<std::string> fields(1);
        bool quoted = false;
        for (std::size_t i = 0; i < line.size(); ++i)
        {
            const char c = line[i];
            if (quoted)
            {
                if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
                {
                    fields.back() += '"';
                    ++i;
                }
                else if (c == '"')
                    quoted = false;
                else
                    fields.back() += c;
            }
            else if (c == '"')
                quoted = true;
            else if (c == ',')
                fields.emplace_back();
            else
                fields.back() += c;
        }
        if (quoted)
            throw CliError(where + ": unterminated quoted field");
        return fields;
    }

    /** A CSV file: the header and the rows' fields. */
    struct CsvTable
    {
        std::vector<std::string> header;
        std::vector<std::vector<std::string>> rows;

        std::size_t column(const std::string &name, const std::string &source) const
        {
            const auto it = std::find(header.begin(), header.end(), name);
            if (it == header.end())
                throw CliError(source + ": no column '" + name + "'");
            return static_cast<std::size_t>(it - header.begin());
        }
    };

    CsvTable readCsv(const fs::path &path)
    {
        // Streamed, without readTextFile()'s cap: a shard's coverage.csv grows with its runs (about 75 KB each).
        errt::cli::rejectFolder(path.string());
        std::ifstream in(path);
        if (!in)
            throw CliError("cannot read '" + path.string() + "'");
        CsvTable table;
        std::string line;
        std::size_t lineNo = 0;
        while (std::getline(in, line))
        {
            ++lineNo;
            if (!line.empty() && line.back() == '\r')
                line.pop_back();
            if (line.empty())
                continue;
            const std::string where = path.string() + ":" + std::to_string(lineNo);
            auto fields = parseCsvLine(line, where);
            if (table.header.empty())
            {
                table.header = std::move(fields);
                continue;
            }
            if (fields.size() != table.header.size())
                throw CliError(where + ": " + std::to_string(fields.size()) + " fields, the header has " +
                               std::to_string(table.header.size()));
            table.rows.push_back(std::move(fields));
        }
        if (table.header.empty())
            throw CliError(path.string() + ": empty file (no header)");
        return table;
    }

    std::string number(double v)
    {
        if (!std::isfinite(v))
            return {};
        std::ostringstream out;
        out << std::setprecision(9) << v;
        return out.str();
    }

    double parseNumber(const std::string &s)
    {
        if (s.empty())
            return std::numeric_limits<double>::quiet_NaN();
        try
        {
            std::size_t used = 0;
            const double v = std::stod(s, &used);
            return used == s.size() ? v : std::numeric_limits<double>::quiet_NaN();
        }
        catch (const std::exception &)
        {
            return std::numeric_limits<double>::quiet_NaN();
        }
    }

    /** runs.csv's columns: deterministic ones first (with a fixed planning charge), the wall-clock ones last. */
    const std::vector<std::string> &runsHeader()
    {
        static const std::vector<std::string> header{
            "run", "planner", "tuning", "world", "seed", "outcome", "coverage_final", "time_to_90_s", "time_to_100_s",
            "distance_to_90_m", "distance_to_100_m", "distance_m", "mission_time_s", "flight_time_s",
            "charged_planning_time_s", "planning_calls", "in_flight_replans", "goal_fallbacks", "failed_plans",
            "collisions", "discoverable_voxels", "discovered_voxels", "message",
            // wall clock
            "planning_time_s", "planning_time_p50_s", "planning_time_p95_s", "planning_time_max_s", "wall_time_s"};
        return header;
    }

    const std::vector<std::string> &coverageHeader()
    {
        static const std::vector<std::string> header{"run",  "planner", "tuning",     "world",
                                                     "seed", "time_s",  "distance_m", "coverage"};
        return header;
    }

    // ---------------------------------------------------------------------------------------------------------
    // The sweep

    /** Letters, digits, '_', '-' and '.' kept, anything else '_' (file names; plot_bench.py does the same). */
    std::string fileLabel(const std::string &label)
    {
        std::string s = label;
        for (char &c : s)
            if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
                c = '_';
        return s;
    }

    /** "greedy" and "conservative" name themselves; a file is named by its stem. */
    std::string sourceLabel(const std::string &source, const std::vector<std::string> &builtIn)
    {
        if (std::find(builtIn.begin(), builtIn.end(), source) != builtIn.end())
            return source;
        return fs::path(source).stem().string();
    }

    /** 64-bit FNV-1a of @p bytes, as 16 hex digits: a name for content, not a cryptographic hash. */
    std::string digest(const std::string &bytes)
    {
        std::uint64_t h = 14695981039346656037ULL;
        for (const unsigned char c : bytes)
            h = (h ^ c) * 1099511628211ULL;
        std::ostringstream out;
        out << std::hex << std::setw(16) << std::setfill('0') << h;
        return out.str();
    }

    /** One run of the sweep. */
    struct Run
    {
        std::size_t index{0};
        std::size_t planner{0}, tuning{0}, world{0};
        std::uint64_t seed{0};
    };

    /** Every (planner, tuning, world, seed) in the canonical order: planners, then tunings, worlds and seeds. */
    struct Sweep
    {
        std::vector<std::string> planners;
        std::vector<std::string> tunings, tuningLabels;  // sources as given, and their names
        std::vector<std::string> worlds, worldLabels;
        unsigned int runs{10};
        std::uint64_t seedBase{1};
        std::optional<double> timeLimit, planningCharge;
        // What each tuning and world holds (digest()): of the tuning's options as tuning.yaml writes them, of the
        // world file's bytes. Empty when unknown (a bench.json written before they were recorded).
        std::vector<std::string> tuningDigests, worldDigests;

        std::size_t size() const { return planners.size() * tunings.size() * worlds.size() * runs; }

        Run run(std::size_t index) const
        {
            Run r;
            r.index = index;
            std::size_t rest = index;
            r.seed = seedBase + rest % runs;
            rest /= runs;
            r.world = rest % worlds.size();
            rest /= worlds.size();
            r.tuning = rest % tunings.size();
            r.planner = rest / tunings.size();
            return r;
        }

        std::string describe(const Run &r) const
        {
            return planners[r.planner] + " " + tuningLabels[r.tuning] + " " + worldLabels[r.world] + " seed " +
                   std::to_string(r.seed);
        }

        /** Names computed, lists checked (non-empty, no duplicate names, names fit in a CSV cell). */
        void finish()
        {
            require(!planners.empty(), "--planners: empty list");
            require(!tunings.empty(), "--tunings: empty list");
            require(!worlds.empty(), "--worlds: empty list");
            require(runs >= 1, "--runs: must be >= 1");
            require(seedBase <= std::numeric_limits<std::uint64_t>::max() - (runs - 1),
                    "--seed-base: " + std::to_string(seedBase) + " + " + std::to_string(runs) +
                        " runs passes the largest seed " + std::to_string(std::numeric_limits<std::uint64_t>::max()));
            tuningLabels.clear();
            worldLabels.clear();
            for (const auto &t : tunings)
                tuningLabels.push_back(sourceLabel(t, {"greedy", "conservative"}));
            for (const auto &w : worlds)
                worldLabels.push_back(sourceLabel(w, {"cave"}));
            const auto unique = [](const std::vector<std::string> &names, const std::string &option) {
                std::set<std::string> seen;
                std::map<std::string, std::string> folders;  // --keep-runs folder label -> name
                for (const auto &n : names)
                {
                    require(!n.empty() && n.find_first_of(",\"\n\r") == std::string::npos,
                            option + ": the name '" + n + "' is empty or holds a comma or a quote");
                    require(seen.insert(n).second,
                            option + ": the name '" + n + "' appears twice (files are named by their stem)");
                    const auto [it, fresh] = folders.emplace(fileLabel(n), n);
                    require(fresh, option + ": the names '" + it->second + "' and '" + n +
                                       "' give the same file name '" + it->first + "' (run folders, figures)");
                }
            };
            unique(planners, "--planners");
            unique(tuningLabels, "--tunings");
            unique(worldLabels, "--worlds");
        }

        nlohmann::json toJson() const
        {
            nlohmann::json j;
            j["planners"] = planners;
            j["tunings"] = tunings;
            j["worlds"] = worlds;
            j["runs"] = runs;
            j["seed_base"] = seedBase;
            j["time_limit_s"] = timeLimit ? nlohmann::json(*timeLimit) : nlohmann::json(nullptr);
            j["planning_charge_s"] = planningCharge ? nlohmann::json(*planningCharge) : nlohmann::json(nullptr);
            if (!tuningDigests.empty())
                j["tuning_digests"] = tuningDigests;
            if (!worldDigests.empty())
                j["world_digests"] = worldDigests;
            return j;
        }

        /** What makes two folders parts of the same sweep: the names (not the paths), the figures and, with
         *  @p contents, what the tunings and worlds hold (two tunings of one name that differ are two sweeps). */
        nlohmann::json identity(bool contents = true) const
        {
            nlohmann::json j = toJson();
            j["tunings"] = tuningLabels;
            j["worlds"] = worldLabels;
            if (!contents)
            {
                j.erase("tuning_digests");
                j.erase("world_digests");
            }
            return j;
        }

        static Sweep fromJson(const nlohmann::json &j, const std::string &source)
        {
            // nlohmann converts any number: -1 became 4294967295 runs, 2.9 became 2.
            const auto whole = [&](const char *key, std::uint64_t low, std::uint64_t high) {
                const nlohmann::json &v = j.at(key);
                if (!v.is_number_unsigned() || v.get<std::uint64_t>() < low || v.get<std::uint64_t>() > high)
                    throw CliError(std::string("'") + key + "' is " + v.dump() + ", not a whole number in [" +
                                   std::to_string(low) + ", " + std::to_string(high) + "]");
                return v.get<std::uint64_t>();
            };
            const auto real = [&](const char *key) -> std::optional<double> {
                const nlohmann::json &v = j.at(key);
                if (v.is_null())
                    return std::nullopt;
                if (!v.is_number() || !std::isfinite(v.get<double>()))
                    throw CliError(std::string("'") + key + "' is " + v.dump() + ", not a finite number or null");
                return v.get<double>();
            };
            try
            {
                Sweep s;
                s.planners = j.at("planners").get<std::vector<std::string>>();
                s.tunings = j.at("tunings").get<std::vector<std::string>>();
                s.worlds = j.at("worlds").get<std::vector<std::string>>();
                s.runs = static_cast<unsigned int>(whole("runs", 1, 1000000));
                s.seedBase = whole("seed_base", 0, std::numeric_limits<std::uint64_t>::max());
                s.timeLimit = real("time_limit_s");
                s.planningCharge = real("planning_charge_s");
                if (j.contains("tuning_digests"))
                    s.tuningDigests = j.at("tuning_digests").get<std::vector<std::string>>();
                if (j.contains("world_digests"))
                    s.worldDigests = j.at("world_digests").get<std::vector<std::string>>();
                s.finish();
                return s;
            }
            catch (const nlohmann::json::exception &e)
            {
                throw CliError(source + ": not a bench.json sweep (" + e.what() + ")");
            }
            catch (const CliError &e)
            {
                throw CliError(source + ": " + e.what());
            }
        }
    };

    /** "I/N" with 1 <= I <= N. */
    std::pair<std::size_t, std::size_t> parseShard(const std::string &text)
    {
        static const std::regex pattern("^([0-9]{1,9})/([0-9]{1,9})$");
        std::smatch m;
        const std::string bad = "--shard '" + text + "': expected I/N with 1 <= I <= N (e.g. 2/4)";
        require(std::regex_match(text, m, pattern), bad);
        const std::size_t i = std::stoul(m[1]), n = std::stoul(m[2]);
        require(n >= 1 && i >= 1 && i <= n, bad);
        return {i, n};
    }

    // ---------------------------------------------------------------------------------------------------------
    // summary.md

    struct Stats
    {
        std::size_t n{0};
        double mean{0.0}, min{0.0}, max{0.0}, sum{0.0};
    };

    Stats stats(const std::vector<double> &values)
    {
        Stats s;
        for (const double v : values)
        {
            if (!std::isfinite(v))
                continue;
            s.min = s.n == 0 ? v : std::min(s.min, v);
            s.max = s.n == 0 ? v : std::max(s.max, v);
            s.sum += v;
            ++s.n;
        }
        s.mean = s.n > 0 ? s.sum / static_cast<double>(s.n) : 0.0;
        return s;
    }

    double median(std::vector<double> values)
    {
        values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
                     values.end());
        return errt::detail::median(std::move(values));
    }

    std::string fixed(double v, int digits = 1)
    {
        if (!std::isfinite(v))
            return "-";
        std::ostringstream out;
        out << std::fixed << std::setprecision(digits) << v;
        return out.str();
    }

    /** The rows of one planner x tuning x world, in run order. */
    struct Group
    {
        std::string planner, tuning, world;
        std::vector<const std::vector<std::string> *> rows;
    };

    std::string summaryMarkdown(const Sweep &sweep, const CsvTable &runs)
    {
        const std::string src = "runs.csv";
        const auto col = [&](const char *name) { return runs.column(name, src); };
        const std::size_t cRun = col("run");
        std::vector<Group> groups;
        std::map<std::size_t, std::size_t> groupOf;  // (planner, tuning, world) index -> group
        for (const auto &row : runs.rows)
        {
            const Run r = sweep.run(std::stoul(row[cRun]));
            const std::size_t key = (r.planner * sweep.tunings.size() + r.tuning) * sweep.worlds.size() + r.world;
            auto it = groupOf.find(key);
            if (it == groupOf.end())
            {
                it = groupOf.emplace(key, groups.size()).first;
                groups.push_back(
                    {sweep.planners[r.planner], sweep.tuningLabels[r.tuning], sweep.worldLabels[r.world], {}});
            }
            groups[it->second].rows.push_back(&row);
        }
        const auto values = [&](const Group &g, const char *name) {
            const std::size_t c = col(name);
            std::vector<double> v;
            for (const auto *row : g.rows)
                v.push_back(parseNumber((*row)[c]));
            return v;
        };
        const auto count = [&](const Group &g, const char *name, const std::string &value) {
            const std::size_t c = col(name);
            return std::count_if(g.rows.begin(), g.rows.end(), [&](const auto *row) { return (*row)[c] == value; });
        };
        const auto lead = [](const Group &g) { return "| " + g.planner + " | " + g.tuning + " | " + g.world + " | "; };

        std::ostringstream md;
        const auto list = [](const std::vector<std::string> &v) {
            std::string s;
            for (std::size_t i = 0; i < v.size(); ++i)
                s += (i == 0 ? "" : ", ") + v[i];
            return s;
        };
        md << "# Exploration benchmark\n\n";
        md << "Planners " << list(sweep.planners) << "; tunings " << list(sweep.tuningLabels) << "; worlds "
           << list(sweep.worldLabels) << "; seeds " << sweep.seedBase << " to " << sweep.seedBase + sweep.runs - 1
           << "; time limit "
           << (sweep.timeLimit ? fixed(*sweep.timeLimit, 0) + " s" : std::string("from the tunings (default 1200 s)"))
           << "; planning charge "
           << (!sweep.planningCharge
                   ? std::string("from the tunings (default: the measured wall-clock time of each call)")
               : *sweep.planningCharge >= 0.0 ? fixed(*sweep.planningCharge, 3) + " s per call"
                                              : std::string("the measured wall-clock time of each call"))
           << ". " << runs.rows.size() << " of " << sweep.size() << " runs.\n\n";
        md << "Times are mission times (flight plus charged planning time). The figures at 90 % and 100 % coverage "
              "are over the runs that reached that coverage (n).\n\n";

        md << "## Outcomes\n\n";
        md << "| planner | tuning | world | runs | complete | time limit | stalled | collision | coverage mean [%] | "
              "coverage min [%] |\n";
        md << "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
        for (const auto &g : groups)
        {
            const Stats c = stats(values(g, "coverage_final"));
            const auto collided = std::count_if(g.rows.begin(), g.rows.end(), [&](const auto *row) {
                return parseNumber((*row)[col("collisions")]) > 0.0;
            });
            md << lead(g) << g.rows.size() << " | " << count(g, "outcome", "complete") << " | "
               << count(g, "outcome", "time_limit") << " | " << count(g, "outcome", "stalled") << " | " << collided
               << " | " << fixed(100.0 * c.mean) << " | " << fixed(100.0 * c.min) << " |\n";
        }

        const auto thresholdTable = [&](const char *title, const char *at90, const char *at100, const char *unit) {
            md << "\n## " << title << " at 90 % and 100 % coverage [" << unit << "]\n\n";
            md << "| planner | tuning | world | n 90 % | mean | min | max | n 100 % | mean | min | max |\n";
            md << "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
            for (const auto &g : groups)
            {
                const Stats a = stats(values(g, at90)), b = stats(values(g, at100));
                md << lead(g) << a.n << " | " << fixed(a.n ? a.mean : NAN) << " | " << fixed(a.n ? a.min : NAN) << " | "
                   << fixed(a.n ? a.max : NAN) << " | " << b.n << " | " << fixed(b.n ? b.mean : NAN) << " | "
                   << fixed(b.n ? b.min : NAN) << " | " << fixed(b.n ? b.max : NAN) << " |\n";
            }
        };
        thresholdTable("Time", "time_to_90_s", "time_to_100_s", "s");
        thresholdTable("Distance", "distance_to_90_m", "distance_to_100_m", "m");

        md << "\n## Clean-up: from 90 % to 100 % coverage\n\n";
        md << "Over the runs that reached 100 %: the time and distance spent on the last 10 % of the discoverable "
              "voxels, and their share of the time and distance to 100 %.\n\n";
        md << "| planner | tuning | world | n | time 90-100 % mean [s] | min | max | share of time [%] | distance "
              "90-100 % mean [m] | share of distance [%] |\n";
        md << "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
        for (const auto &g : groups)
        {
            const auto t90 = values(g, "time_to_90_s"), t100 = values(g, "time_to_100_s");
            const auto d90 = values(g, "distance_to_90_m"), d100 = values(g, "distance_to_100_m");
            std::vector<double> dt, dd, st, sd;
            for (std::size_t i = 0; i < t90.size(); ++i)
            {
                if (!std::isfinite(t100[i]) || !std::isfinite(t90[i]))
                    continue;
                dt.push_back(t100[i] - t90[i]);
                dd.push_back(d100[i] - d90[i]);
                st.push_back(t100[i] > 0.0 ? (t100[i] - t90[i]) / t100[i] : NAN);
                sd.push_back(d100[i] > 0.0 ? (d100[i] - d90[i]) / d100[i] : NAN);
            }
            const Stats a = stats(dt), b = stats(dd), c = stats(st), d = stats(sd);
            md << lead(g) << a.n << " | " << fixed(a.n ? a.mean : NAN) << " | " << fixed(a.n ? a.min : NAN) << " | "
               << fixed(a.n ? a.max : NAN) << " | " << fixed(c.n ? 100.0 * c.mean : NAN) << " | "
               << fixed(b.n ? b.mean : NAN) << " | " << fixed(d.n ? 100.0 * d.mean : NAN) << " |\n";
        }

        md << "\n## Mission totals (means over the runs)\n\n";
        md << "| planner | tuning | world | mission time [s] | flight time [s] | distance [m] | planning calls | "
              "in-flight replans | goal fallbacks | failed plans |\n";
        md << "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
        for (const auto &g : groups)
            md << lead(g) << fixed(stats(values(g, "mission_time_s")).mean) << " | "
               << fixed(stats(values(g, "flight_time_s")).mean) << " | " << fixed(stats(values(g, "distance_m")).mean)
               << " | " << fixed(stats(values(g, "planning_calls")).mean) << " | "
               << fixed(stats(values(g, "in_flight_replans")).mean) << " | "
               << fixed(stats(values(g, "goal_fallbacks")).mean) << " | "
               << fixed(stats(values(g, "failed_plans")).mean) << " |\n";

        // Wall-clock figures last: everything above is reproducible with a fixed planning charge.
        md << "\n## Planning time per call (wall clock)\n\n";
        md << "Mean = all the runs' planning time over all their calls; p50 and p95 are the medians of the runs' "
              "own percentiles; max is the slowest call of all.\n\n";
        md << "| planner | tuning | world | calls | mean [s] | p50 [s] | p95 [s] | max [s] | planning per run "
              "[s] | wall time per run [s] |\n";
        md << "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
        for (const auto &g : groups)
        {
            const Stats calls = stats(values(g, "planning_calls")), total = stats(values(g, "planning_time_s"));
            const Stats slowest = stats(values(g, "planning_time_max_s"));
            md << lead(g) << fixed(calls.sum, 0) << " | " << fixed(calls.sum > 0 ? total.sum / calls.sum : NAN, 3)
               << " | " << fixed(median(values(g, "planning_time_p50_s")), 3) << " | "
               << fixed(median(values(g, "planning_time_p95_s")), 3) << " | " << fixed(slowest.n ? slowest.max : NAN, 3)
               << " | " << fixed(total.mean) << " | " << fixed(stats(values(g, "wall_time_s")).mean) << " |\n";
        }
        return md.str();
    }

    // ---------------------------------------------------------------------------------------------------------
    // Output folder

    /**
     * Removes what an earlier sweep wrote into @p dir and this one may not write again: summary.md and the figures
     * (a failed or figure-less sweep must not leave another sweep's report next to its runs.csv), and with
     * @p runsFolder the per-run folders of --keep-runs. Only in a sweep's folder (one with a bench.json): other
     * folders keep what they hold.
     */
    void removeEarlierReport(const std::string &dir, bool runsFolder)
    {
        std::error_code ignored;
        if (!fs::exists(fs::path(dir) / "bench.json", ignored))
            return;
        fs::remove(fs::path(dir) / "summary.md", ignored);
        if (runsFolder)
            fs::remove_all(fs::path(dir) / "runs", ignored);
        std::vector<fs::path> figures;
        for (const auto &entry : fs::directory_iterator(dir, ignored))
        {
            const std::string name = entry.path().filename().string();
            if (entry.path().extension() == ".png" &&
                (name.rfind("boxplots_", 0) == 0 || name.rfind("coverage_", 0) == 0))
                figures.push_back(entry.path());
        }
        for (const auto &figure : figures)
            fs::remove(figure, ignored);
    }

    /** summary.md and the figures from the rows; returns a line naming what was written. */
    std::string writeReport(const std::string &dir, const Sweep &sweep, const CsvTable &runs, bool plots)
    {
        errt::cli::writeTextFile(fs::path(dir) / "summary.md", summaryMarkdown(sweep, runs));
        std::string written = "runs.csv, coverage.csv, summary.md";
        if (!plots)
            return written;
        if (runs.rows.empty())
            return written + " (no runs: no figures)";
        const std::string error = errt::cli::runPlotScript("plot_bench.py", {dir});
        if (!error.empty())
        {
            std::cerr << "errt bench: warning: no figures: " << error << std::endl;
            return written;
        }
        for (const auto &entry : fs::directory_iterator(dir))
            if (entry.path().extension() == ".png")
                written += ", " + entry.path().filename().string();
        return written;
    }

    /** bench.json of a `bench exploration` folder: the sweep, the shard, the runs planned for it and the runs it
     *  holds (@p stoppedBy: the signal that cut the sweep short, or empty; @p runError: the message of the mission
     *  that ended it in an error, or empty). */
    void writeBenchJson(const fs::path &path, const Sweep &sweep, const std::string &shard, std::size_t runsPlanned,
                        std::size_t runsHere, const std::string &stoppedBy, const std::string &runError = "")
    {
        nlohmann::json bench;
        bench["sweep"] = sweep.toJson();
        bench["shard"] = shard;
        bench["runs_total"] = sweep.size();
        bench["runs_planned"] = runsPlanned;
        bench["runs_here"] = runsHere;
        if (!stoppedBy.empty())
            bench["stopped_by"] = stoppedBy;
        if (!runError.empty())
            bench["error"] = runError;
        errt::cli::writeTextFile(path, bench.dump(2) + "\n");
    }

    /** The rows of one finished run for runs.csv. */
    std::vector<std::string> runRow(const Sweep &sweep, const Run &r, const errt::MissionSummary &s, double wall)
    {
        return {std::to_string(r.index),
                sweep.planners[r.planner],
                sweep.tuningLabels[r.tuning],
                sweep.worldLabels[r.world],
                std::to_string(r.seed),
                errt::toString(s.outcome),
                number(s.coverageFinal),
                number(s.timeTo90),
                number(s.timeTo100),
                number(s.distanceTo90),
                number(s.distanceTo100),
                number(s.distance),
                number(s.missionTime),
                number(s.flightTime),
                number(s.chargedPlanningTime),
                std::to_string(s.planningCalls),
                std::to_string(s.inFlightReplans),
                std::to_string(s.goalFallbacks),
                std::to_string(s.failedPlans),
                std::to_string(s.collisions),
                std::to_string(s.discoverableVoxels),
                std::to_string(s.discoveredVoxels),
                s.message,
                number(s.planningTime),
                number(s.planningTimeP50),
                number(s.planningTimeP95),
                number(s.planningTimeMax),
                number(wall)};
    }

    // ---------------------------------------------------------------------------------------------------------
    // errt bench exploration

    struct ExplorationArgs
    {
        unsigned int runs{10};
        std::vector<std::string> planners{"errt"};
        std::vector<std::string> tunings{"greedy", "conservative"};
        std::vector<std::string> worlds{"cave"};
        std::uint64_t seedBase{1};
        std::string shard{"1/1"};
        double timeLimit{1200.0};
        double planningCharge{-1.0};
        std::string out{"results/bench-exploration"};
        bool keepRuns{false};
        bool noPlots{false};
        bool quiet{false};
        CLI::Option *timeLimitOption{nullptr};
        CLI::Option *planningChargeOption{nullptr};
    };

    void benchExploration(const ExplorationArgs &args)
    {
        Sweep sweep;
        sweep.planners = args.planners;
        sweep.tunings = args.tunings;
        sweep.worlds = args.worlds;
        sweep.runs = args.runs;
        sweep.seedBase = args.seedBase;
        if (args.timeLimitOption->count() > 0)
            sweep.timeLimit = args.timeLimit;
        if (args.planningChargeOption->count() > 0)
            sweep.planningCharge = args.planningCharge;
        sweep.finish();
        const auto [shardIndex, shardCount] = parseShard(args.shard);

        // Everything checked before the first run: planners, tunings (with the overrides), worlds.
        std::vector<errt::MissionOptions> tuned;
        for (const auto &planner : sweep.planners)
        {
            errt::MissionOptions o;
            applyPlanner(planner, o);
        }
        {
            // The flags on their own, so that a bad value is blamed on its flag, not on a tuning file.
            errt::MissionOptions o;
            if (sweep.timeLimit)
                o.timeLimit = *sweep.timeLimit;
            const std::string timeError = o.validate();
            require(timeError.empty(), "--time-limit: " + timeError);
            if (sweep.planningCharge)
                o.planningCharge = *sweep.planningCharge;
            const std::string chargeError = o.validate();
            require(chargeError.empty(), "--planning-charge: " + chargeError);
        }
        for (const auto &tuning : sweep.tunings)
        {
            errt::MissionOptions o;
            try
            {
                errt::cli::loadMissionTuning(tuning, o);
            }
            catch (const CliError &e)
            {
                throw CliError(std::string("--tunings: ") + e.what());
            }
            // A sweep's planners are its --planners; a tuning that names another would be silently overridden.
            require(o.planner.planner == errt::MissionOptions().planner.planner,
                    "--tunings " + tuning + ": sets planner '" + errt::toString(o.planner.planner) +
                        "'; a sweep takes its planners from --planners, so leave 'planner' out of its tunings");
            if (sweep.timeLimit)
                o.timeLimit = *sweep.timeLimit;
            if (sweep.planningCharge)
                o.planningCharge = *sweep.planningCharge;
            const std::string error = o.validate();
            require(error.empty(), "--tunings " + tuning + ": " + error);
            tuned.push_back(o);
        }
        std::vector<errt::World> worlds;
        for (const auto &world : sweep.worlds)
            worlds.push_back(errt::cli::loadWorld(world, 0.0, std::nullopt, "--worlds"));
        for (const auto &o : tuned)
        {
            std::ostringstream text;
            errt::cli::writeMissionTuning(text, o);
            sweep.tuningDigests.push_back(digest(text.str()));
        }
        for (const auto &world : sweep.worlds)
        {
            // The built-in cave is named by its name (it is generated, the same in every build of this version).
            if (world == "cave")
            {
                sweep.worldDigests.push_back(digest("built-in cave"));
                continue;
            }
            std::ifstream in(world, std::ios::binary);
            std::ostringstream bytes;
            bytes << in.rdbuf();
            sweep.worldDigests.push_back(digest(bytes.str()));
        }
        // What each mission's constructor checks (start, g_res against the world, ...), for every tuning and world,
        // so that a bad pair fails now and not hours into the sweep.
        for (std::size_t t = 0; t < tuned.size(); ++t)
            for (std::size_t w = 0; w < worlds.size(); ++w)
            {
                const std::string error = errt::ExplorationMission::check(worlds[w], tuned[t]);
                require(error.empty(),
                        "--tunings " + sweep.tunings[t] + " on --worlds " + sweep.worlds[w] + ": " + error);
            }

        std::vector<Run> selected;
        for (std::size_t i = 0; i < sweep.size(); ++i)
            if (i % shardCount == shardIndex - 1)
                selected.push_back(sweep.run(i));
        if (selected.empty() && !args.quiet)
            std::cerr << "errt bench exploration: warning: shard " << args.shard << " holds no run of this "
                      << sweep.size() << "-run sweep (more shards than runs)" << std::endl;

        errt::cli::createOutputFolder(args.out);
        removeEarlierReport(args.out, true);
        const fs::path root(args.out);
        // Rewritten after every run: runs_here is what runs.csv holds, also when the sweep ends early.
        writeBenchJson(root / "bench.json", sweep, args.shard, selected.size(), 0, "");
        std::ofstream runsOut = errt::cli::openOutputFile(root / "runs.csv");
        std::ofstream coverageOut = errt::cli::openOutputFile(root / "coverage.csv");
        runsOut << csvLine(runsHeader()) << '\n' << std::flush;
        coverageOut << csvLine(coverageHeader()) << '\n' << std::flush;
        if (!runsOut || !coverageOut)
            throw CliError("error while writing runs.csv or coverage.csv in " + args.out);

        CsvTable table;
        table.header = runsHeader();
        const bool tty = isatty(fileno(stderr)) != 0;
        // Ctrl-C (or SIGTERM) stops the mission under way; the runs finished before it are kept and reported. During
        // the report (after the runs) it ends the process as usual.
        std::optional<errt::cli::StopSignal> stop;
        stop.emplace();
        int stoppedBy = 0;
        std::string runError;  // the message of a mission that ended in an error (the sweep ends there)
        if (!args.quiet)
            std::cerr << "errt bench exploration: " << selected.size() << " of " << sweep.size() << " runs (shard "
                      << args.shard << ") into " << args.out << std::endl;
        for (std::size_t k = 0; k < selected.size(); ++k)
        {
            const Run &r = selected[k];
            errt::MissionOptions options = tuned[r.tuning];
            applyPlanner(sweep.planners[r.planner], options);
            options.seed = r.seed;
            std::ostringstream head;
            head << "run " << k + 1 << " of " << selected.size() << " (" << sweep.describe(r) << ")";
            const auto wall0 = std::chrono::steady_clock::now();
            std::optional<errt::ExplorationMission> mission;
            errt::MissionSummary summary;
            try
            {
                mission.emplace(worlds[r.world], options);
                const auto progress = [&](const errt::MissionLog &, const errt::MissionSummary &s) {
                    if (args.quiet || !tty)
                        return;
                    std::cerr << "\r" << head.str() << std::fixed << std::setprecision(1) << ": t " << std::setw(6)
                              << s.missionTime << " s  coverage " << std::setw(5) << 100.0 * s.coverageFinal << " %   "
                              << std::flush;
                };
                summary = mission->run(progress, [&stop] { return stop->received(); });
            }
            catch (const errt::Exception &e)
            {
                throw CliError(head.str() + ": " + e.what());
            }
            if (summary.outcome == errt::MissionSummary::Outcome::Stopped)
            {
                stoppedBy = stop->signal();
                break;  // a mission cut short is not a run of the sweep: not in runs.csv
            }
            if (summary.outcome == errt::MissionSummary::Outcome::Error)
            {
                // Not a run of the sweep either; the sweep ends there, with the runs before it and its report.
                runError = head.str() + ": " + summary.message;
                break;
            }
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

            auto row = runRow(sweep, r, summary, wall);
            runsOut << csvLine(row) << '\n' << std::flush;
            for (const auto &c : mission->log().coverage)
                coverageOut << csvLine({row[0], row[1], row[2], row[3], row[4], number(c.time), number(c.distance),
                                        number(c.coverage)})
                            << '\n';
            coverageOut << std::flush;
            if (!runsOut || !coverageOut)
                throw CliError("error while writing runs.csv or coverage.csv in " + args.out);
            table.rows.push_back(std::move(row));
            writeBenchJson(root / "bench.json", sweep, args.shard, selected.size(), table.rows.size(), "");

            if (args.keepRuns)
            {
                nlohmann::json extra;
                extra["world"] = sweep.worlds[r.world];
                extra["world_description"] = worlds[r.world].description();
                extra["resolution_m"] = worlds[r.world].resolution();
                extra["start"] = {mission->start().x(), mission->start().y(), mission->start().z()};
                extra["planner"] = sweep.planners[r.planner];
                extra["tuning"] = sweep.tunings[r.tuning];
                extra["seed"] = r.seed;
                extra["time_limit_s"] = options.timeLimit;
                extra["run"] = r.index;
                const std::string dir = (root / "runs" /
                                         fileLabel(sweep.planners[r.planner] + "-" + sweep.tuningLabels[r.tuning] +
                                                   "-" + sweep.worldLabels[r.world] + "-seed" + std::to_string(r.seed)))
                                            .string();
                errt::cli::writeMissionOutputs(dir, *mission, summary, extra);
                if (!args.noPlots)
                {
                    const std::string error = errt::cli::plotMission(dir);
                    if (!error.empty())
                        std::cerr << "errt bench: warning: no pictures for " << dir << ": " << error << std::endl;
                }
            }
            if (!args.quiet)
            {
                const auto at = [](double t, double d) {
                    std::ostringstream s;
                    if (std::isfinite(t))
                        s << std::fixed << std::setprecision(1) << t << " s, " << d << " m";
                    else
                        s << "not reached";
                    return s.str();
                };
                std::cerr << (tty ? "\r" : "") << head.str() << ": " << errt::toString(summary.outcome) << std::fixed
                          << std::setprecision(1) << ", coverage " << 100.0 * summary.coverageFinal
                          << " %, 90 %: " << at(summary.timeTo90, summary.distanceTo90)
                          << ", 100 %: " << at(summary.timeTo100, summary.distanceTo100) << " (" << wall << " s wall)"
                          << (tty ? "          " : "") << std::endl;
            }
        }
        errt::cli::closeOutputFile(runsOut, root / "runs.csv");
        errt::cli::closeOutputFile(coverageOut, root / "coverage.csv");
        if (stoppedBy != 0 || !runError.empty())
        {
            if (tty && !args.quiet)
                std::cerr << std::endl;
            // The folder holds the finished runs only; `bench merge` names the missing ones.
            writeBenchJson(root / "bench.json", sweep, args.shard, selected.size(), table.rows.size(),
                           stoppedBy != 0 ? errt::cli::StopSignal::signalName(stoppedBy) : "", runError);
        }
        // A signal after the last mission ended (while its run folder was written) stops nothing: the sweep is
        // complete, and the process ends by that signal after the report.
        const int lateSignal = stoppedBy == 0 && runError.empty() ? stop->signal() : 0;
        stop.reset();
        const std::string written = writeReport(args.out, sweep, table, !args.noPlots);
        std::cout << "errt bench exploration: " << table.rows.size() << " runs; " << written << " in " << args.out
                  << "/" << std::endl;
        if (stoppedBy != 0)
            throw CliError::stoppedBy(
                stoppedBy, std::string("stopped by ") + errt::cli::StopSignal::signalName(stoppedBy) + " after " +
                               std::to_string(table.rows.size()) + " of " + std::to_string(selected.size()) +
                               " runs; they are in " + args.out + "/");
        if (!runError.empty())
            throw CliError(runError + "; the sweep ends there: " + std::to_string(table.rows.size()) + " of " +
                               std::to_string(selected.size()) + " runs are in " + args.out + "/",
                           1);
        if (lateSignal != 0)
            throw CliError::stoppedBy(
                lateSignal, std::string("stopped by ") + errt::cli::StopSignal::signalName(lateSignal) +
                                " after the last run: the sweep is complete (" + std::to_string(table.rows.size()) +
                                " of " + std::to_string(selected.size()) + " runs) in " + args.out + "/");
    }

    // ---------------------------------------------------------------------------------------------------------
    // errt bench merge

    struct MergeArgs
    {
        std::vector<std::string> inputs;
        std::string out;
        bool noPlots{false};
    };

    void benchMerge(const MergeArgs &args)
    {
        require(!args.inputs.empty(), "bench merge: no input folder");
        std::optional<Sweep> sweep;
        nlohmann::json sweepJson;
        std::string firstSource;
        std::map<std::size_t, std::pair<std::vector<std::string>, std::string>> runs;  // index -> row, folder
        std::map<std::size_t, std::vector<std::vector<std::string>>> coverage;         // index -> samples
        for (const auto &dir : args.inputs)
        {
            const fs::path root(dir);
            const fs::path benchPath = root / "bench.json";
            const std::string text = errt::cli::readTextFile(benchPath.string(), "a sweep's bench.json",
                                                             " (is " + dir + " an `errt bench exploration` folder?)");
            nlohmann::json bench;
            try
            {
                bench = nlohmann::json::parse(text);
            }
            catch (const nlohmann::json::exception &e)
            {
                throw CliError(benchPath.string() + ": " + e.what());
            }
            require(bench.contains("sweep"), benchPath.string() + ": no 'sweep'");
            const Sweep here = Sweep::fromJson(bench["sweep"], benchPath.string());
            if (!sweep)
            {
                sweep = here;
                sweepJson = bench["sweep"];
                firstSource = dir;
            }
            else
            {
                // Contents are compared when both folders recorded them (a bench.json of an earlier version did not).
                const bool contents = !here.tuningDigests.empty() && !sweep->tuningDigests.empty();
                require(here.identity(contents) == sweep->identity(contents),
                        dir + " and " + firstSource +
                            " hold different sweeps (planners, tunings, worlds or their contents, runs, seed base or "
                            "overrides differ): " +
                            here.identity(contents).dump() + " vs " + sweep->identity(contents).dump());
            }

            const fs::path runsPath = root / "runs.csv", coveragePath = root / "coverage.csv";
            const CsvTable r = readCsv(runsPath);
            require(r.header == runsHeader(),
                    runsPath.string() + ": the header differs from this version's (" + csvLine(runsHeader()) + ")");
            const CsvTable c = readCsv(coveragePath);
            require(c.header == coverageHeader(), coveragePath.string() + ": the header differs from this version's (" +
                                                      csvLine(coverageHeader()) + ")");
            std::set<std::size_t> inFolder;
            for (const auto &row : r.rows)
            {
                const double index = parseNumber(row[0]);
                require(std::isfinite(index) && index >= 0 && index < static_cast<double>(sweep->size()) &&
                            std::floor(index) == index,
                        runsPath.string() + ": run '" + row[0] + "' is not a run of the sweep (0 to " +
                            std::to_string(sweep->size() - 1) + ")");
                const Run expected = sweep->run(static_cast<std::size_t>(index));
                require(row[1] == sweep->planners[expected.planner] && row[2] == sweep->tuningLabels[expected.tuning] &&
                            row[3] == sweep->worldLabels[expected.world] && row[4] == std::to_string(expected.seed),
                        runsPath.string() + ": run " + row[0] + " is '" + row[1] + " " + row[2] + " " + row[3] +
                            " seed " + row[4] + "', the sweep says '" + sweep->describe(expected) + "'");
                const auto [it, fresh] = runs.emplace(expected.index, std::make_pair(row, dir));
                require(fresh, "run " + row[0] + " (" + sweep->describe(expected) + ") is in both " +
                                   it->second.second + " and " + dir);
                inFolder.insert(expected.index);
            }
            for (const auto &row : c.rows)
            {
                const double index = parseNumber(row[0]);
                require(
                    std::isfinite(index) && index >= 0 && inFolder.count(static_cast<std::size_t>(index)) > 0,
                    coveragePath.string() + ": samples of run '" + row[0] + "', which is not in " + runsPath.string());
                coverage[static_cast<std::size_t>(index)].push_back(row);
            }
        }

        errt::cli::createOutputFolder(args.out);
        removeEarlierReport(args.out, false);  // the runs/ of an input folder stay
        const fs::path root(args.out);
        CsvTable table;
        table.header = runsHeader();
        std::ostringstream runsText, coverageText;
        runsText << csvLine(runsHeader()) << '\n';
        coverageText << csvLine(coverageHeader()) << '\n';
        for (const auto &[index, entry] : runs)
        {
            runsText << csvLine(entry.first) << '\n';
            table.rows.push_back(entry.first);
            for (const auto &sample : coverage[index])
                coverageText << csvLine(sample) << '\n';
        }
        // An earlier bench.json goes first and the new one comes after the rows: a write that fails midway leaves a
        // folder that `bench merge` refuses, not one that looks merged.
        std::error_code ignored;
        fs::remove(root / "bench.json", ignored);
        errt::cli::writeTextFile(root / "runs.csv", runsText.str());
        errt::cli::writeTextFile(root / "coverage.csv", coverageText.str());
        {
            nlohmann::json bench;
            bench["sweep"] = sweepJson;
            bench["merged_from"] = args.inputs;
            bench["runs_total"] = sweep->size();
            bench["runs_planned"] = sweep->size();
            bench["runs_here"] = runs.size();
            errt::cli::writeTextFile(root / "bench.json", bench.dump(2) + "\n");
        }
        if (runs.size() < sweep->size())
        {
            std::string missing;
            std::size_t shown = 0;
            for (std::size_t i = 0; i < sweep->size() && shown < 5; ++i)
                if (runs.count(i) == 0)
                {
                    missing +=
                        (shown == 0 ? "" : ", ") + std::to_string(i) + " (" + sweep->describe(sweep->run(i)) + ")";
                    ++shown;
                }
            std::cerr << "errt bench merge: warning: " << sweep->size() - runs.size() << " of " << sweep->size()
                      << " runs are missing: " << missing << (sweep->size() - runs.size() > shown ? ", ..." : "")
                      << std::endl;
        }
        const std::string written = writeReport(args.out, *sweep, table, !args.noPlots);
        std::cout << "errt bench merge: " << runs.size() << " of " << sweep->size() << " runs from "
                  << args.inputs.size() << " folders; " << written << " in " << args.out << "/" << std::endl;
    }
}  // namespace

void errt::cli::registerBenchExplorationCommand(CLI::App &bench)
{
    auto args = std::make_shared<ExplorationArgs>();
    CLI::App *cmd =
        bench.add_subcommand("exploration",
                             "Exploration missions for every planner x tuning x world x seed: runs.csv, coverage.csv, "
                             "summary.md and figures");
    cmd->add_option("--runs", args->runs, "Runs (seeds) per planner, tuning and world")
        ->transform(errt::cli::integerIn(1u, 1000000u))
        ->capture_default_str();
    cmd->add_option("--planners", args->planners, "Comma-separated planners: errt, nbvp, frontier")
        ->delimiter(',')
        ->capture_default_str();
    cmd->add_option("--tunings", args->tunings, "Comma-separated tunings: greedy, conservative or YAML files")
        ->delimiter(',')
        ->capture_default_str();
    cmd->add_option("--worlds", args->worlds, "Comma-separated worlds: cave (built-in) or OctoMap / mesh files")
        ->delimiter(',')
        ->capture_default_str();
    cmd->add_option("--seed-base", args->seedBase,
                    "Seed of the first run (seeds S .. S + runs - 1; a tuning file's seed key is not used)")
        ->transform(errt::cli::integerIn(std::uint64_t{0}, std::numeric_limits<std::uint64_t>::max(), false))
        ->capture_default_str();
    cmd->add_option("--shard", args->shard,
                    "Run only shard I of N: the runs whose index modulo N is I - 1 (join with `errt bench merge`)")
        ->capture_default_str();
    args->timeLimitOption =
        cmd->add_option("--time-limit", args->timeLimit, "Mission time limit [s] (default: the tuning's, 1200 s)");
    args->planningChargeOption = cmd->add_option(
        "--planning-charge", args->planningCharge,
        "Planning seconds charged to the mission clock per call (default: the tuning's, measured); fixed, it makes "
        "every mission time reproducible");
    cmd->add_option("--out", args->out, "Output folder")->capture_default_str();
    cmd->add_flag("--keep-runs", args->keepRuns, "Also write each run's mission folder under OUT/runs/");
    cmd->add_flag("--no-plots", args->noPlots, "Do not draw the figures");
    cmd->add_flag("--quiet", args->quiet, "No progress lines");
    cmd->callback([args] { benchExploration(*args); });
}

void errt::cli::registerBenchMergeCommand(CLI::App &bench)
{
    auto args = std::make_shared<MergeArgs>();
    CLI::App *cmd = bench.add_subcommand(
        "merge", "Join the folders of sharded `bench exploration` runs: runs.csv, coverage.csv, summary.md, figures");
    cmd->add_option("dirs", args->inputs, "Shard folders")->required()->check(CLI::ExistingDirectory);
    cmd->add_option("--out", args->out, "Output folder")->required();
    cmd->add_flag("--no-plots", args->noPlots, "Do not draw the figures");
    cmd->callback([args] { benchMerge(*args); });
}
