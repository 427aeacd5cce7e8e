// ERRT's declared parameters: every Table I and practical parameter, ranges equal to the validation bounds.

#include "OmplLogCapture.h"

#include <errt/Exception.h>
#include <errt/planners/ERRT.h>
#include <errt/planners/ExplorationParameters.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>
#include <stdexcept>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace ob = ompl::base;

namespace
{
    ob::SpaceInformationPtr space3()
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(3);
        space->setBounds(0.0, 10.0);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([](const ob::State *) { return true; });
        si->setup();
        return si;
    }

    const std::vector<std::string> kTableI{"n_goal", "r_s", "theta_s", "l_s",  "K_d",
                                           "K_nu",   "Q_u", "Q_du",    "iter", "g_res"};
    const std::vector<std::string> kPractical{
        "K_a",  "n_p",     "range",     "goal_radius",           "interpolation_spacing", "robot_radius",
        "seed", "pruning", "local_box", "local_box_half_extent", "min_goal_distance",     "iterations"};

    std::string format(double v)
    {
        std::ostringstream out;
        out.precision(17);
        out << v;
        return out.str();
    }
}  // namespace

TEST(ERRTParameters, EveryTableIAndPracticalParameterIsDeclaredWithARange)
{
    errt::ERRT planner(space3());
    std::map<std::string, std::string> values;
    planner.params().getParams(values);
    for (const auto *names : {&kTableI, &kPractical})
        for (const std::string &name : *names)
        {
            ASSERT_TRUE(planner.params().hasParam(name)) << name;
            EXPECT_FALSE(planner.params()[name].getRangeSuggestion().empty()) << name;
            EXPECT_EQ(values.count(name), 1u) << name;
        }
    EXPECT_EQ(values.at("n_goal"), "40");
    EXPECT_EQ(values.at("Q_u"), "2 2 2");
    EXPECT_EQ(values.at("iter"), "1500");
    EXPECT_TRUE(planner.getPlannerProgressProperties().count("information gain REAL"));
    EXPECT_EQ(planner.getPlannerProgressProperties().at("information gain REAL")(), "nan");
}

TEST(ERRTParameters, WholeNumbersAndSwitchesAreReadStrictly)
{
    // OMPL's own conversion read each of these as 1 and returned true (setParam("iter", "1e9") gave iter = 1), and
    // took any text as a switch that is on.
    errt::ERRT planner(space3());
    errt::test::OmplLogCapture capture;
    for (const std::string name : {"iter", "iterations", "n_goal", "n_p", "seed"})
        for (const std::string bad :
             {"1e9", "1.5", "1 2", "4294967297", "18446744073709551617", "-1", "+-3", "++3", "+", "", "x"})
        {
            const std::string before = planner.params()[name].getValue();
            EXPECT_FALSE(planner.params().setParam(name, bad)) << name << " = '" << bad << "'";
            EXPECT_EQ(planner.params()[name].getValue(), before) << name << " = '" << bad << "'";
        }
    EXPECT_NE(capture.text().find("parameter 'iter': '1e9' is not a whole number"), std::string::npos)
        << capture.text();
    EXPECT_EQ(planner.getExplorationParameters().iter, 1500u);
    EXPECT_TRUE(planner.params().setParam("iter", " 2000 "));
    EXPECT_EQ(planner.getExplorationParameters().iter, 2000u);
    EXPECT_TRUE(planner.params().setParam("iter", "+2500"));  // a leading '+', as std::stod reads it
    EXPECT_EQ(planner.getExplorationParameters().iter, 2500u);
    EXPECT_TRUE(planner.params().setParam("r_s", "+7.5"));
    EXPECT_EQ(planner.getExplorationParameters().rS, 7.5);
    EXPECT_TRUE(planner.params().setParam("Q_u", "+1 2 +3"));
    EXPECT_EQ(planner.getExplorationParameters().qU, Eigen::Vector3d(1, 2, 3));
    for (const std::string name : {"pruning", "local_box"})
    {
        for (const std::string bad : {"off", "on", "abc", "-1", "2", "yes", ""})
            EXPECT_FALSE(planner.params().setParam(name, bad)) << name << " = '" << bad << "'";
        EXPECT_TRUE(planner.params().setParam(name, "true"));
        EXPECT_EQ(planner.params()[name].getValue(), "1");
        EXPECT_TRUE(planner.params().setParam(name, "false"));
        EXPECT_EQ(planner.params()[name].getValue(), "0");
    }
    // Real numbers are reported exactly (OMPL's std::to_string kept 6 decimals: 0.785398).
    ASSERT_TRUE(planner.params().setParam("theta_s", "0.78539816339744828"));
    EXPECT_EQ(planner.params()["theta_s"].getValue(), "0.7853981633974483");
    EXPECT_TRUE(planner.params().setParam("theta_s", planner.params()["theta_s"].getValue()));
    EXPECT_EQ(planner.getExplorationParameters().thetaS, 0.78539816339744828);
}

TEST(ERRTParameters, DeclaredRangesAreExactlyTheAcceptedIntervals)
{
    const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);  // the rejected sets below warn
    errt::ERRT planner(space3());
    std::size_t checked = 0;
    std::vector<std::string> names;
    planner.params().getParamNames(names);  // ERRT's and RRT*'s own
    for (const std::string &name : names)
    {
        const std::string range = planner.params()[name].getRangeSuggestion();
        if (range == "0,1")
            continue;  // booleans
        double lo = 0.0, step = 0.0, hi = 0.0;
        char c1 = 0, c2 = 0;
        std::istringstream in(range);
        ASSERT_TRUE(in >> lo >> c1 >> step >> c2 >> hi) << name << ": " << range;
        const std::string before = planner.params()[name].getValue();
        EXPECT_TRUE(planner.params().setParam(name, format(lo))) << name << " = " << lo;
        EXPECT_TRUE(planner.params().setParam(name, format(hi))) << name << " = " << hi;
        // range has no upper bound (any finite positive value, as RRT*'s automatic one may be): its suggestion is
        // the span of usual maps.
        EXPECT_EQ(planner.params().setParam(name, format(hi + step)), name == "range") << name << " = " << hi + step;
        EXPECT_FALSE(planner.params().setParam(name, format(lo - step))) << name << " = " << lo - step;
        EXPECT_TRUE(planner.params().setParam(name, before)) << name;
        EXPECT_EQ(planner.params()[name].getValue(), before) << name;
        ++checked;
    }
    ompl::msg::setLogLevel(level);
    // Every Table I and practical parameter but the switches pruning and local_box, and RRT*'s range, goal_bias,
    // rewire_factor, prune_threshold, number_sampling_attempts and ordering_batch_size.
    EXPECT_EQ(checked, kTableI.size() + kPractical.size() - 2 + 5);
}

TEST(ERRTParameters, RRTstarsOwnParametersAreReadStrictly)
{
    // OMPL's conversion took any text as a switch that is on, wrapped -1 to 4294967295, accepted a goal bias of 5,
    // and let "nan" or "abc" for a real number escape setParam() as std::runtime_error (a crash when uncaught).
    errt::ERRT planner(space3());
    errt::test::OmplLogCapture capture;
    const std::map<std::string, std::vector<std::string>> bad{
        {"use_k_nearest", {"off", "on", "2", "-1", "nan", "abc", ""}},
        {"delay_collision_checking", {"off", "2", ""}},
        {"goal_bias", {"nan", "inf", "-0.1", "1.5", "abc", "0.5x", "1e400"}},
        {"range", {"nan", "-1", "inf", "-0.005", "1e-12", "abc"}},
        {"rewire_factor", {"0.5", "nan", "101"}},
        {"prune_threshold", {"-3", "nan", "1.01"}},
        {"number_sampling_attempts", {"-1", "0", "1.5", "4294967296", "abc"}},
        {"ordering_batch_size", {"0", "-1"}}};
    for (const auto &[name, values] : bad)
    {
        ASSERT_TRUE(planner.params().hasParam(name)) << name;
        const std::string before = planner.params()[name].getValue();
        for (const std::string &value : values)
        {
            bool set = true;
            EXPECT_NO_THROW(set = planner.params().setParam(name, value)) << name << " = '" << value << "'";
            EXPECT_FALSE(set) << name << " = '" << value << "'";
            EXPECT_EQ(planner.params()[name].getValue(), before) << name << " = '" << value << "'";
        }
    }
    EXPECT_NE(capture.text().find("ERRT: parameter 'goal_bias' is 1.5; it must be in [0, 1]"), std::string::npos)
        << capture.text();
    EXPECT_NE(capture.text().find("parameter 'range' is -1; it must be 0 (automatic) or a finite number >= 1e-09"),
              std::string::npos)
        << capture.text();
    EXPECT_NE(capture.text().find("parameter 'use_k_nearest': 'off' is not 0, 1, true or false (t, f, in any case)"),
              std::string::npos)
        << capture.text();

    // Good values reach RRT*.
    EXPECT_TRUE(planner.params().setParam("goal_bias", "0.2"));
    EXPECT_EQ(planner.getGoalBias(), 0.2);
    EXPECT_TRUE(planner.params().setParam("use_k_nearest", "false"));
    EXPECT_FALSE(planner.getKNearest());
    EXPECT_EQ(planner.params()["use_k_nearest"].getValue(), "0");
    EXPECT_TRUE(planner.params().setParam("range", "2.5"));
    EXPECT_EQ(planner.getRange(), 2.5);
    // Any positive range, as RRT*'s automatic one may be (0.2 of a 10 km space's diagonal, or of a 1 cm one).
    for (const char *range : {"2828.4271247461902", "0.005", "1e9"})
    {
        EXPECT_TRUE(planner.params().setParam("range", range)) << range;
        EXPECT_EQ(planner.getRange(), std::stod(range));
    }
    ASSERT_TRUE(planner.params().setParam("range", "2.5"));
    // Switches in the spellings OMPL reads (Python's str() of a bool included).
    for (const auto &[text, value] : std::map<std::string, bool>{
             {"False", false}, {"TRUE", true}, {"f", false}, {"T", true}, {" 0 ", false}, {"true", true}})
    {
        EXPECT_TRUE(planner.params().setParam("use_k_nearest", text)) << text;
        EXPECT_EQ(planner.getKNearest(), value) << text;
    }
    EXPECT_EQ(planner.getExplorationParameters().range, 2.5);
    EXPECT_TRUE(planner.params().setParam("range", "0"));  // RRT*'s automatic range
    EXPECT_EQ(planner.getRange(), 0.0);
    EXPECT_TRUE(planner.params().setParam("rewire_factor", " +1.5 "));
    EXPECT_EQ(planner.getRewireFactor(), 1.5);
    EXPECT_TRUE(planner.params().setParam("number_sampling_attempts", "1"));
    EXPECT_EQ(planner.getNumSamplingAttempts(), 1u);
}

TEST(ERRTParameters, OutOfRangeIsRejectedWithAMessageNamingTheParameter)
{
    errt::ERRT planner(space3());
    errt::test::OmplLogCapture capture;
    EXPECT_FALSE(planner.params().setParam("K_d", "-1"));
    EXPECT_NE(capture.text().find("parameter 'K_d' is -1; it must be in [0, 1e+06]"), std::string::npos)
        << capture.text();
    EXPECT_EQ(planner.getExplorationParameters().kD, 1.0);  // unchanged
    EXPECT_FALSE(planner.params().setParam("theta_s", "4"));
    EXPECT_NE(capture.text().find("'theta_s'"), std::string::npos) << capture.text();
    EXPECT_FALSE(planner.params().setParam("Q_u", "1 2"));
    EXPECT_NE(capture.text().find("'Q_u' needs 3 numbers or one"), std::string::npos) << capture.text();
    EXPECT_TRUE(planner.params().setParam("Q_du", "0"));      // Q_u = 2 keeps Q_u + Q_du > 0
    EXPECT_FALSE(planner.params().setParam("Q_u", "0 1 1"));  // entry 0 would be 0 + 0
    EXPECT_NE(capture.text().find("'Q_u + Q_du'"), std::string::npos) << capture.text();
    EXPECT_EQ(planner.getExplorationParameters().qU, Eigen::Vector3d(2, 2, 2));
    EXPECT_FALSE(planner.params().setParam("n_goal", "0"));
    EXPECT_FALSE(planner.params().setParam("seed", "0"));
    EXPECT_FALSE(planner.params().setParam("r_s", "abc"));
    EXPECT_NE(capture.text().find("parameter 'r_s': 'abc' is not a number"), std::string::npos) << capture.text();
    EXPECT_EQ(planner.getExplorationParameters().rS, 6.0);
    EXPECT_TRUE(planner.params().setParam("Q_u", "1 2 3"));
    EXPECT_EQ(planner.getExplorationParameters().qU, Eigen::Vector3d(1, 2, 3));
    EXPECT_TRUE(planner.params().setParam("local_box", "1"));
    EXPECT_TRUE(planner.getExplorationParameters().localBox);

    // The C++ setters throw errt::Exception with the same message.
    try
    {
        planner.setIterations(0);
        ADD_FAILURE() << "iter = 0 accepted";
    }
    catch (const errt::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("parameter 'iter' is 0; it must be in [1, 100000000]"), std::string::npos)
            << e.what();
    }
    errt::ExplorationParameters bad;
    bad.kNu = std::nan("");
    try
    {
        planner.setExplorationParameters(bad);
        ADD_FAILURE() << "K_nu = NaN accepted";
    }
    catch (const errt::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("'K_nu'"), std::string::npos) << e.what();
    }
}

TEST(ERRTParameters, ExplorationParametersRoundTripAndDriveTheTreeSettings)
{
    errt::ERRT planner(space3());
    errt::ExplorationParameters p;
    p.nGoal = 12;
    p.rS = 8.0;
    p.kNu = 0.25;
    p.iter = 321;
    p.range = 2.5;
    p.interpolationSpacing = 0.5;
    p.localBox = true;
    p.localBoxHalfExtent = Eigen::Vector3d(4, 5, 6);
    p.minGoalDistance = 1.5;
    planner.setExplorationParameters(p);
    const errt::ExplorationParameters q = planner.getExplorationParameters();
    EXPECT_EQ(q.nGoal, 12u);
    EXPECT_EQ(q.rS, 8.0);
    EXPECT_EQ(q.kNu, 0.25);
    EXPECT_EQ(q.localBoxHalfExtent, Eigen::Vector3d(4, 5, 6));
    EXPECT_EQ(q.minGoalDistance, 1.5);
    EXPECT_EQ(planner.getIterations(), 321u);
    EXPECT_EQ(planner.getRange(), 2.5);
    EXPECT_EQ(planner.getInterpolationSpacing(), 0.5);
    EXPECT_EQ(planner.params()["iter"].getValue(), "321");
    EXPECT_EQ(planner.params()["iterations"].getValue(), "321");
    EXPECT_EQ(planner.params()["local_box_half_extent"].getValue(), "4 5 6");
    EXPECT_TRUE(planner.params().setParam("range", "3"));
    EXPECT_EQ(planner.getExplorationParameters().range, 3.0);
}

TEST(ERRTParameters, AnAutomaticRangeSurvivesARoundTripOfTheParameters)
{
    // A fresh ERRT has RRT*'s automatic range; reading the parameters, changing one and setting them back kept
    // 1.5 m (the struct's default) instead, which is not RRT*'s behaviour on any but a 7.5 m space.
    const auto si = space3();
    errt::ERRT planner(si);
    EXPECT_EQ(planner.getRange(), 0.0);
    errt::ExplorationParameters p = planner.getExplorationParameters();
    EXPECT_EQ(p.range, 0.0);
    EXPECT_EQ(p.validate(), "");
    p.nGoal = 7;
    planner.setExplorationParameters(p);
    EXPECT_EQ(planner.getRange(), 0.0);
    planner.setProblemDefinition(std::make_shared<ob::ProblemDefinition>(si));
    planner.setup();
    const double automatic = 0.2 * si->getMaximumExtent();  // RRT*'s own choice at setup()
    EXPECT_DOUBLE_EQ(planner.getRange(), automatic);
    EXPECT_DOUBLE_EQ(planner.getExplorationParameters().range, automatic);
    // A set range is reported as set.
    p.range = 2.5;
    planner.setExplorationParameters(p);
    EXPECT_EQ(planner.getExplorationParameters().range, 2.5);
    // Range 0 set after setup() is the automatic range again at the next solve() (RRT* fixes it in setup() only;
    // it was a step of length 0).
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(si), goal(si);
    start = std::vector<double>{1, 1, 1};
    goal = std::vector<double>{9, 9, 9};
    pdef->setStartAndGoalStates(start, goal, 0.5);
    planner.setProblemDefinition(pdef);
    p.range = 0.0;
    p.iter = 200;
    planner.setExplorationParameters(p);
    ASSERT_TRUE(planner.isSetup());
    EXPECT_TRUE(planner.ob::Planner::solve(5.0));
    EXPECT_DOUBLE_EQ(planner.getRange(), automatic);
    // A range that RRT*'s setter took but solve() refuses is not reported: the parameters stay valid.
    planner.setRange(-3.0);
    EXPECT_EQ(planner.getExplorationParameters().validate(), "");
}

namespace
{
    /** ERRT with its random generator's seed visible. */
    class SeedVisibleERRT : public errt::ERRT
    {
    public:
        using errt::ERRT::ERRT;
        std::uint_fast32_t localSeed() const { return rng_.getLocalSeed(); }
    };
}  // namespace

TEST(ERRTParameters, SeedSetThroughParamsSeedsThePlannersOwnRandomChoices)
{
    SeedVisibleERRT planner(space3());
    ASSERT_TRUE(planner.params().setParam("seed", "7"));
    EXPECT_EQ(planner.getExplorationParameters().seed, 7u);
    EXPECT_EQ(planner.localSeed(), 7u);
    EXPECT_FALSE(planner.params().setParam("seed", "0"));
    EXPECT_EQ(planner.localSeed(), 7u);  // a rejected value changes nothing
}

TEST(ERRTParameters, TheSeedParameterIsThePlannersOwnSeed)
{
    // It reported 1 while the planner drew from a seed of OMPL's sequence, and a copy of the parameters into another
    // planner then seeded that one differently.
    SeedVisibleERRT planner(space3());
    EXPECT_EQ(std::to_string(planner.localSeed()), planner.params()["seed"].getValue());
    EXPECT_EQ(planner.getExplorationParameters().seed, planner.localSeed());
    planner.setLocalSeed(42);
    EXPECT_EQ(planner.params()["seed"].getValue(), "42");
    EXPECT_EQ(planner.getExplorationParameters().seed, 42u);

    // setExplorationParameters() seeds the planner as params() does: a copy of one planner's parameters has its seed.
    SeedVisibleERRT copy(space3());
    ASSERT_NE(copy.localSeed(), 42u);
    copy.setExplorationParameters(planner.getExplorationParameters());
    EXPECT_EQ(copy.localSeed(), 42u);
    EXPECT_EQ(copy.params()["seed"].getValue(), "42");
    std::map<std::string, std::string> values;
    planner.params().getParams(values);
    SeedVisibleERRT viaParams(space3());
    EXPECT_TRUE(viaParams.params().setParams(values));
    EXPECT_EQ(viaParams.localSeed(), 42u);
    // A seed outside the parameter's interval is used, and the parameter keeps the last one it could report.
    viaParams.setLocalSeed(5000000000u);
    EXPECT_EQ(viaParams.params()["seed"].getValue(), "42");
    EXPECT_NO_THROW(viaParams.setExplorationParameters(viaParams.getExplorationParameters()));
}
