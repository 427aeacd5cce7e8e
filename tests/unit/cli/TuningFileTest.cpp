// The tuning file `errt explore` writes next to a mission's results (tuning.yaml) reads back to the options the
// mission ran with.

#include "CliError.h"
#include "MissionConfig.h"
#include "PlannerConfig.h"
#include "YamlFields.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>

namespace
{
    std::string writeFile(const std::string &name, const std::string &text)
    {
        const std::string path = (std::filesystem::path(testing::TempDir()) / name).string();
        std::ofstream(path) << text;
        return path;
    }

    std::string tuningText(const errt::MissionOptions &options)
    {
        std::ostringstream out;
        errt::cli::writeMissionTuning(out, options);
        return out.str();
    }

    /** Loads @p text as a tuning onto default options, with the mission seed taken from the file as `errt explore`
     *  does without --seed. */
    errt::MissionOptions loadTuning(const std::string &name, const std::string &text)
    {
        errt::MissionOptions options;
        errt::cli::loadMissionTuning(writeFile(name, text), options);
        options.seed = options.planner.seed;
        return options;
    }

    void expectSameOptions(const errt::MissionOptions &a, const errt::MissionOptions &b)
    {
        const auto &p = a.planner, &q = b.planner;
        EXPECT_EQ(p.nGoal, q.nGoal);
        EXPECT_EQ(p.rS, q.rS);
        EXPECT_EQ(p.thetaS, q.thetaS);
        EXPECT_EQ(p.lS, q.lS);
        EXPECT_EQ(p.kD, q.kD);
        EXPECT_EQ(p.kNu, q.kNu);
        EXPECT_EQ(p.kA, q.kA);
        EXPECT_EQ(p.qU, q.qU);
        EXPECT_EQ(p.qDu, q.qDu);
        EXPECT_EQ(p.iter, q.iter);
        EXPECT_EQ(p.gRes, q.gRes);
        EXPECT_EQ(p.nP, q.nP);
        EXPECT_EQ(p.robotRadius, q.robotRadius);
        EXPECT_EQ(p.range, q.range);
        EXPECT_EQ(p.goalRadius, q.goalRadius);
        EXPECT_EQ(p.interpolationSpacing, q.interpolationSpacing);
        EXPECT_EQ(p.pruning, q.pruning);
        EXPECT_EQ(p.localBox, q.localBox);
        EXPECT_EQ(p.localBoxHalfExtent, q.localBoxHalfExtent);
        EXPECT_EQ(p.minGoalDistance, q.minGoalDistance);
        EXPECT_EQ(p.planner, q.planner);
        EXPECT_EQ(a.seed, b.seed);
        EXPECT_EQ(a.follower.speed, b.follower.speed);
        EXPECT_EQ(a.replanDistance, b.replanDistance);
        EXPECT_EQ(a.timeLimit, b.timeLimit);
        EXPECT_EQ(a.discoveryMargin, b.discoveryMargin);
        EXPECT_EQ(a.initialKnownRadius, b.initialKnownRadius);
        EXPECT_EQ(a.controlPeriod, b.controlPeriod);
        EXPECT_EQ(a.sensorPeriod, b.sensorPeriod);
        EXPECT_EQ(a.maxInFlightTurn, b.maxInFlightTurn);
        EXPECT_EQ(a.maxInFlightLateralSpeed, b.maxInFlightLateralSpeed);
        EXPECT_EQ(a.maxFailedPlans, b.maxFailedPlans);
        EXPECT_EQ(a.planningCharge, b.planningCharge);
        EXPECT_EQ(a.vehicle.positionNoise, b.vehicle.positionNoise);
        EXPECT_EQ(a.vehicle.velocityNoise, b.vehicle.velocityNoise);
        EXPECT_EQ(a.vehicle.bodyRadius, b.vehicle.bodyRadius);
        EXPECT_EQ(a.vehicle.integrationStep, b.vehicle.integrationStep);
    }
}  // namespace

TEST(TuningFile, AnglesReadBackToTheSameRadians)
{
    // Degrees are written for theta_s and max_in_flight_turn. Every angle a tuning file gives (yamlRadians() of
    // its degrees) must read back exactly; the nearest double to radians * 180 / pi does not always map back.
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> degrees(0.5, 180.0);
    int productFails = 0;
    for (int i = 0; i < 20000; ++i)
    {
        const double radians = errt::cli::yamlRadians(degrees(rng));
        ASSERT_EQ(errt::cli::yamlRadians(errt::cli::yamlDegrees(radians)), radians) << radians;
        productFails += errt::cli::yamlRadians(radians * 180.0 / 3.14159265358979323846) != radians ? 1 : 0;
    }
    EXPECT_GT(productFails, 0) << "the check above cannot fail: the plain product always maps back";
    // Some radians are no double of degrees' image (two roundings): those come back within one ulp.
    std::uniform_real_distribution<double> angle(0.01, 3.14159);
    for (int i = 0; i < 20000; ++i)
    {
        const double radians = angle(rng);
        const double back = errt::cli::yamlRadians(errt::cli::yamlDegrees(radians));
        ASSERT_LE(std::abs(back - radians), std::nextafter(radians, 4.0) - radians) << radians;
    }
    // Round angles keep their short form.
    EXPECT_EQ(errt::cli::yamlNumberText(errt::cli::yamlDegrees(errt::cli::yamlRadians(60.0))), "60");
    EXPECT_EQ(errt::cli::yamlNumberText(errt::cli::yamlDegrees(errt::cli::yamlRadians(32.0))), "32");
    EXPECT_EQ(errt::cli::yamlNumberText(0.1), "0.1");
    EXPECT_EQ(errt::cli::yamlNumberText(1e-7), "1e-07");
}

TEST(TuningFile, EveryKeyReadsBackExactly)
{
    errt::MissionOptions options;
    auto &p = options.planner;
    p.nGoal = 37;
    p.rS = 5.3;
    p.thetaS = errt::cli::yamlRadians(40.8144);  // as a tuning file's theta_s: 40.8144 reads to it
    p.lS = 0.15;
    p.kD = 0.1 + 0.2;  // 0.30000000000000004
    p.kNu = 1.0 / 3.0;
    p.kA = 2.5e-3;
    p.qU = {1.1, 2.2, 3.3};
    p.qDu = {0.5, 0.25, 4.0};
    p.iter = 1234;
    p.gRes = 0.5;
    p.nP = 33;
    p.robotRadius = 0.45;
    p.range = 1.75;
    p.goalRadius = 0.6;
    p.interpolationSpacing = 0.7;
    p.pruning = false;
    p.localBox = true;
    p.localBoxHalfExtent = {9.0, 10.5, 3.25};
    p.minGoalDistance = 1.2;
    p.planner = errt::ExplorationPlanner::Frontier;
    options.seed = 4242;
    options.follower.speed = 0.9;
    options.replanDistance = 2.1;
    options.timeLimit = 345.6;
    options.discoveryMargin = 0.75;
    options.initialKnownRadius = 1.9;
    options.controlPeriod = 0.04;
    options.sensorPeriod = 0.3;
    options.maxInFlightTurn = errt::cli::yamlRadians(57.3);
    options.maxInFlightLateralSpeed = 0.65;
    options.maxFailedPlans = 5;
    options.planningCharge = 0.125;
    options.vehicle.positionNoise = 0.01;
    options.vehicle.velocityNoise = 0.03;
    options.vehicle.bodyRadius = 0.25;
    options.vehicle.integrationStep = 0.005;
    ASSERT_EQ(options.validate(), "");

    const std::string text = tuningText(options);
    const errt::MissionOptions loaded = loadTuning("every_key.yaml", text);
    expectSameOptions(options, loaded);
    EXPECT_EQ(tuningText(loaded), text);
}

namespace
{
    /** The keys the loader knows, as its unknown-key error lists them ("...; known keys: a, b, c"). */
    std::set<std::string> knownKeys(const std::string &name, const std::string &text)
    {
        try
        {
            loadTuning(name, text);
        }
        catch (const errt::cli::CliError &e)
        {
            const std::string message = e.what();
            const std::size_t at = message.find("known keys: ");
            if (at == std::string::npos)
                return {};
            std::set<std::string> keys;
            std::istringstream list(message.substr(at + 12));
            std::string key;
            while (std::getline(list, key, ','))
                keys.insert(key.substr(key.find_first_not_of(' ')));
            return keys;
        }
        return {};
    }

    /** The keys written at @p indent (0: the top level, 2: the mission section). */
    std::set<std::string> writtenKeys(const std::string &text, std::size_t indent)
    {
        std::set<std::string> keys;
        std::istringstream lines(text);
        std::string line;
        while (std::getline(lines, line))
        {
            const std::size_t first = line.find_first_not_of(' ');
            if (first != indent || line[first] == '#' || line.find(':') == std::string::npos)
                continue;
            keys.insert(line.substr(first, line.find(':') - first));
        }
        return keys;
    }
}  // namespace

TEST(TuningFile, EveryKeyTheLoaderKnowsIsWritten)
{
    // A key added to the loader (PlannerConfig.cpp, MissionConfig.cpp) but not to the writer fails here.
    const std::string text = tuningText(errt::MissionOptions());
    const std::set<std::string> top = knownKeys("unknown_top.yaml", "zz_unknown: 1\n");
    const std::set<std::string> mission = knownKeys("unknown_mission.yaml", "mission:\n  zz_unknown: 1\n");
    ASSERT_GT(top.size(), 20u);
    ASSERT_GT(mission.size(), 10u);
    EXPECT_EQ(writtenKeys(text, 0), top);
    EXPECT_EQ(writtenKeys(text, 2), mission);
}

TEST(TuningFile, ThePresetsAndTheDefaultsReadBackExactly)
{
    for (const std::string preset : {"greedy", "conservative"})
    {
        SCOPED_TRACE(preset);
        errt::MissionOptions options;
        errt::cli::loadMissionTuning(preset, options);
        options.seed = options.planner.seed;
        expectSameOptions(options, loadTuning(preset + ".yaml", tuningText(options)));
    }
    const errt::MissionOptions defaults;
    expectSameOptions(defaults, loadTuning("defaults.yaml", tuningText(defaults)));
}

TEST(TuningFile, AMissionSeedTheKeyCannotHoldIsACommentNamingTheFlag)
{
    errt::MissionOptions options;
    options.seed = 0;
    std::string text = tuningText(options);
    EXPECT_EQ(text.find("\nseed:"), std::string::npos) << text;
    EXPECT_NE(text.find("# seed: the mission seed 0 is outside the key's range [1, 4294967295]: give it with --seed 0"),
              std::string::npos)
        << text;
    EXPECT_NO_THROW(loadTuning("seed0.yaml", text));

    options.seed = 4294967296ULL;
    text = tuningText(options);
    EXPECT_NE(text.find("--seed 4294967296"), std::string::npos) << text;
    options.seed = 4294967295ULL;
    EXPECT_EQ(loadTuning("seed_max.yaml", tuningText(options)).seed, 4294967295ULL);
}
