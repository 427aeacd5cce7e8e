#include <errt/Exception.h>
#include <errt/objectives/ExplorationObjective.h>
#include <errt/planners/ERRT.h>
#include <errt/planners/MultiGoalRegion.h>
#include <errt/planners/SeededNearestNeighborsGNAT.h>
#include <errt/planners/TrajectoryImprover.h>

#include "common/ParameterText.h"

#include <ompl/base/PlannerData.h>
#include <ompl/tools/config/SelfConfig.h>
#include <ompl/util/Console.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    double secondsSince(const ompl::time::point &start)
    {
        return ompl::time::seconds(ompl::time::now() - start);
    }

    std::string realString(double v)
    {
        if (std::isnan(v))
            return "nan";
        std::ostringstream out;
        out << std::setprecision(10) << v;
        return out.str();
    }

    std::string vectorString(const Eigen::Vector3d &v)
    {
        using errt::detail::parameterText;
        return parameterText(v.x()) + " " + parameterText(v.y()) + " " + parameterText(v.z());
    }

    /** "a b c" or "a" (all three); throws std::invalid_argument (OMPL's "bad value" signal) otherwise. */
    Eigen::Vector3d parseVector(const std::string &name, const std::string &text)
    {
        std::istringstream in(text);
        std::vector<double> values;
        std::string token;
        while (in >> token)
            values.push_back(errt::detail::parseParameter<double>(name, token));
        if (values.size() == 1)
            return Eigen::Vector3d::Constant(values[0]);
        if (values.size() == 3)
            return Eigen::Vector3d(values[0], values[1], values[2]);
        throw std::invalid_argument("parameter '" + name + "' needs 3 numbers or one, got '" + text + "'");
    }

    /** The accepted interval of one of RRT*'s own parameters, and whether it is a switch or a whole number. */
    struct InheritedRange
    {
        enum class Kind
        {
            Switch,
            Whole,
            Real
        } kind;
        double low, high;        ///< the accepted interval
        bool zeroToo;            ///< 0 is accepted as well (range: RRT*'s automatic range)
        const char *suggestion;  ///< the range suggestion (null: OMPL's is kept)

        bool accepts(double v) const { return (v >= low && v <= high) || (zeroToo && v == 0.0); }

        std::string interval() const
        {
            if (low == -std::numeric_limits<double>::max())
                return "a finite number";
            if (high == std::numeric_limits<double>::max())
                return std::string(zeroToo ? "0 (automatic) or " : "") +
                       "a finite number >= " + errt::detail::parameterText(low);
            return std::string(zeroToo ? "0 (automatic) or " : "") + "in [" + errt::detail::parameterText(low) + ", " +
                   errt::detail::parameterText(high) + "]";
        }
    };

    /**
     * RRT*'s parameters as ERRT accepts them. OMPL's own conversion takes any text as a switch that is on, wraps
     * -1 to 4294967295, and lets "nan" or "abc" for a real number escape setParam() as std::runtime_error.
     */
    InheritedRange inheritedRange(const std::string &name, const std::string &suggestion)
    {
        using Kind = InheritedRange::Kind;
        constexpr double kWholeMax = 4294967295.0;
        if (name == "range")  // 0: RRT*'s automatic range (0.2 of the space's extent, whatever its size)
            return {Kind::Real, errt::ExplorationParameters::kMinRange, std::numeric_limits<double>::max(), true,
                    "0.:0.01:1000."};
        if (name == "goal_bias")
            return {Kind::Real, 0.0, 1.0, false, "0.:.05:1."};
        if (name == "prune_threshold")
            return {Kind::Real, 0.0, 1.0, false, "0.:.01:1."};
        if (name == "rewire_factor")  // below 1 RRT* loses asymptotic optimality
            return {Kind::Real, 1.0, 100.0, false, "1.:0.01:100."};
        if (name == "number_sampling_attempts" || name == "ordering_batch_size")
            return {Kind::Whole, 1.0, kWholeMax, false, "1:1:4294967295"};
        if (suggestion == "0,1")
            return {Kind::Switch, 0.0, 1.0, false, "0,1"};
        // A parameter of a later OMPL: a finite real number, its suggestion kept.
        return {Kind::Real, -std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), false, nullptr};
    }
}  // namespace

template <typename T>
void errt::ERRT::declareExplorationParam(const std::string &name, T ExplorationParameters::*member,
                                         const std::string &range, std::function<void(T)> afterSet)
{
    // OMPL's setParam() reports std::invalid_argument as a failed set (returns false, logs the message).
    const auto set = [this, member, afterSet](T value) {
        try
        {
            updateExploration([&](ExplorationParameters &p) { p.*member = value; });
        }
        catch (const Exception &e)
        {
            throw std::invalid_argument(e.what());
        }
        if (afterSet)
            afterSet(value);
    };
    // Every value is read strictly here (errt::detail::parseParameter), not by OMPL's conversion.
    params_.declareParam<std::string>(
        name, [set, name](const std::string &text) { set(detail::parseParameter<T>(name, text)); },
        [this, member] { return detail::parameterText(exploration_.*member); });
    params_[name].setRangeSuggestion(range);
}

void errt::ERRT::declareVectorParam(const std::string &name, Eigen::Vector3d ExplorationParameters::*member,
                                    const std::string &range)
{
    params_.declareParam<std::string>(
        name,
        [this, member, name](const std::string &text) {
            const Eigen::Vector3d v = parseVector(name, text);
            try
            {
                updateExploration([&](ExplorationParameters &p) { p.*member = v; });
            }
            catch (const Exception &e)
            {
                throw std::invalid_argument(e.what());
            }
        },
        [this, member] { return vectorString(exploration_.*member); });
    params_[name].setRangeSuggestion(range);
}

void errt::ERRT::readInheritedParamsStrictly()
{
    using Kind = InheritedRange::Kind;
    const std::map<std::string, ob::GenericParamPtr> inherited = params_.getParams();
    for (const auto &entry : inherited)
    {
        // Copies, not structured bindings: C++17 lambdas cannot capture those (clang refuses).
        const std::string name = entry.first;
        const ob::GenericParamPtr original = entry.second;
        const InheritedRange r = inheritedRange(name, original->getRangeSuggestion());
        const auto set = [name, original, r](const std::string &text) {
            // The value read strictly, then handed to RRT*'s own parameter in the text it reads back exactly.
            std::string value;
            double v = 0.0;
            if (r.kind == Kind::Switch)
                value = detail::parameterText(detail::parseParameter<bool>(name, text));
            else if (r.kind == Kind::Whole)
            {
                const std::uint64_t n = detail::parseParameter<std::uint64_t>(name, text);
                v = static_cast<double>(n);
                value = detail::parameterText(n);
            }
            else
            {
                v = detail::parseParameter<double>(name, text);
                value = detail::parameterText(v);
            }
            if (r.kind != Kind::Switch && !r.accepts(v))
                throw std::invalid_argument("ERRT: parameter '" + name + "' is " + detail::parameterText(v) +
                                            "; it must be " + r.interval());
            bool accepted = false;
            try
            {
                accepted = original->setValue(value);
            }
            catch (const std::exception &e)  // OMPL's conversion throws std::runtime_error for some texts
            {
                throw std::invalid_argument("parameter '" + name + "': " + e.what());
            }
            if (!accepted)
                throw std::invalid_argument("parameter '" + name + "': RRT* refused '" + value + "'");
        };
        const std::string suggestion = r.suggestion != nullptr ? r.suggestion : original->getRangeSuggestion();
        params_.remove(name);
        params_.declareParam<std::string>(name, set, [original] { return original->getValue(); });
        params_[name].setRangeSuggestion(suggestion);
    }
}

errt::ERRT::ERRT(const ob::SpaceInformationPtr &si) : og::RRTstar(si), localSeed_(rng_.getLocalSeed())
{
    setName("ERRT");
    // RRT*'s own parameters (range, goal_bias, rewire_factor, use_k_nearest, ...), read as strictly as ERRT's.
    readInheritedParamsStrictly();
    bestCostProgress_.store(std::numeric_limits<double>::quiet_NaN());
    gainProgress_.store(std::numeric_limits<double>::quiet_NaN());
    using P = ExplorationParameters;
    // Table I (paper) first, then the practical parameters; each range is the validation interval.
    declareExplorationParam<std::size_t>("n_goal", &P::nGoal, "1:1:10000");
    declareExplorationParam<double>("r_s", &P::rS, "0.1:0.1:1000.");
    declareExplorationParam<double>("theta_s", &P::thetaS, "0.01:0.01:3.14");
    declareExplorationParam<double>("l_s", &P::lS, "0.:0.01:10.");
    declareExplorationParam<double>("K_d", &P::kD, "0.:0.1:1000000.");
    declareExplorationParam<double>("K_nu", &P::kNu, "0.:0.1:1000000.");
    declareVectorParam("Q_u", &P::qU, "0.:0.1:1000000.");
    declareVectorParam("Q_du", &P::qDu, "0.:0.1:1000000.");
    declareExplorationParam<unsigned int>("iter", &P::iter, "1:1:" + std::to_string(P::kMaxIterations));
    declareExplorationParam<double>("g_res", &P::gRes, "0.:0.05:10.");
    declareExplorationParam<double>("K_a", &P::kA, "0.:0.1:1000000.");
    declareExplorationParam<unsigned int>("n_p", &P::nP, "1:1:1000");
    declareExplorationParam<unsigned int>("iterations", &P::iter, "1:1:" + std::to_string(P::kMaxIterations));
    declareExplorationParam<double>("interpolation_spacing", &P::interpolationSpacing, "0.01:0.01:100.");
    declareExplorationParam<double>("robot_radius", &P::robotRadius, "0.01:0.01:10.");
    declareExplorationParam<double>("goal_radius", &P::goalRadius, "0.01:0.01:100.");
    // `seed` is the planner's own seed (setLocalSeed): set through params() or setExplorationParameters() it seeds
    // the planner's random choices, as a user of a planner parameter named seed expects, and it reports the seed in
    // use (before any is set, the one drawn from OMPL's process-wide sequence).
    declareExplorationParam<std::uint64_t>("seed", &P::seed, "1:1:4294967295", [this](std::uint64_t value) {
        setLocalSeed(static_cast<std::uint_fast32_t>(value));
    });
    declareExplorationParam<bool>("pruning", &P::pruning, "0,1");
    declareExplorationParam<bool>("local_box", &P::localBox, "0,1");
    declareVectorParam("local_box_half_extent", &P::localBoxHalfExtent, "0.1:0.1:10000.");
    declareExplorationParam<double>("min_goal_distance", &P::minGoalDistance, "0.:0.1:1000.");
    // These replace RRT*'s properties of the same names: they read atomics only.
    reportSeedIfInInterval(localSeed_);
    addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(progressIterations_.load()); });
    addPlannerProgressProperty("best cost REAL", [this] { return realString(bestCostProgress_.load()); });
    addPlannerProgressProperty("goals reached INTEGER", [this] { return std::to_string(goalsReached_.load()); });
    addPlannerProgressProperty("information gain REAL", [this] { return realString(gainProgress_.load()); });
}

errt::ERRT::~ERRT() = default;

void errt::ERRT::updateExploration(const std::function<void(ExplorationParameters &)> &change)
{
    ExplorationParameters p = exploration_;
    change(p);
    const std::string error = p.validate();
    if (!error.empty())
        throw Exception("ERRT: " + error);
    exploration_ = p;
}

void errt::ERRT::setIterations(unsigned int iterations)
{
    updateExploration([&](ExplorationParameters &p) { p.iter = iterations; });
}

void errt::ERRT::setInterpolationSpacing(double spacing)
{
    updateExploration([&](ExplorationParameters &p) { p.interpolationSpacing = spacing; });
}

void errt::ERRT::setExplorationParameters(const ExplorationParameters &parameters)
{
    updateExploration([&](ExplorationParameters &p) { p = parameters; });
    setRange(parameters.range);
    setLocalSeed(static_cast<std::uint_fast32_t>(parameters.seed));
}

errt::ExplorationParameters errt::ERRT::getExplorationParameters() const
{
    ExplorationParameters p = exploration_;
    // RRT*'s range: 0 while it is automatic (before setup()); one that its C++ setter took but solve() refuses is
    // not reported (the struct's stays), so that the parameters returned are valid.
    if (ExplorationParameters::acceptsRange(getRange()))
        p.range = getRange();
    return p;
}

void errt::ERRT::setCandidateEvaluator(CandidateEvaluator evaluator)
{
    if (!evaluator)
    {
        evaluator_ = nullptr;
        return;
    }
    evaluator_ = [evaluator = std::move(evaluator)](std::vector<Candidate> &c,
                                                    const ob::PlannerTerminationCondition &) { evaluator(c); };
}

void errt::ERRT::setTerminableEvaluator(TerminableEvaluator evaluator)
{
    evaluator_ = std::move(evaluator);
}

bool errt::ERRT::wasInterrupted() const
{
    return std::any_of(candidates_.begin(), candidates_.end(), [](const Candidate &c) { return c.interrupted; });
}

void errt::ERRT::evaluateCandidates(std::vector<Candidate> &candidates, const ob::PlannerTerminationCondition &ptc)
{
    if (evaluator_)
    {
        evaluator_(candidates, ptc);
        return;
    }
    if (std::dynamic_pointer_cast<ExplorationObjective>(opt_))
    {
        evaluateWithObjective(candidates, ptc);
        return;
    }
    // Any other objective: the improved path's cost under it (the path length for OMPL's default objective).
    for (Candidate &c : candidates)
        if (c.reached && c.path)
            c.cost = c.path->cost(opt_).value();
}

void errt::ERRT::evaluateWithObjective(std::vector<Candidate> &candidates,
                                       const ob::PlannerTerminationCondition &ptc) const
{
    const auto &objective = static_cast<const ExplorationObjective &>(*opt_);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    // Gains and lower bounds of every improved candidate, then the NMPC in (bound, index) order: the same rule,
    // and so the same selection, as ExplorationEvaluator with pruning.
    std::vector<std::size_t> order;
    std::vector<ExplorationObjective::Terms> terms(candidates.size());
    for (std::size_t i = 0; i < candidates.size(); ++i)
    {
        Candidate &c = candidates[i];
        if (!c.reached || !c.path || !Candidate::moves(*c.path))
        {
            c.cost = nan;  // unreached, not improved (interrupted), or nothing to fly (as ExplorationEvaluator)
            continue;
        }
        terms[i] = objective.boundTerms(*c.path);
        c.informationGain = static_cast<double>(terms[i].gain);
        if (terms[i].gain == 0)
        {
            c.cost = nan;  // sees nothing new: not an exploration candidate
            continue;
        }
        c.cost = std::numeric_limits<double>::infinity();  // pruned unless solved below
        order.push_back(i);
    }
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const double la = terms[a].lowerBound(), lb = terms[b].lowerBound();
        return la < lb || (la == lb && a < b);
    });
    double best = std::numeric_limits<double>::infinity();
    bool attempted = false;  // a solve was attempted (converged or not), as ExplorationEvaluator counts its solves
    // Without pruning (the `pruning` parameter off) every candidate is solved; with it, a candidate whose bound
    // exceeds the best total so far cannot win and keeps cost +infinity.
    const auto canWin = [&](std::size_t i) { return !exploration_.pruning || terms[i].lowerBound() <= best; };
    for (std::size_t k = 0; k < order.size(); ++k)
    {
        const std::size_t i = order[k];
        if (!canWin(i))
            break;
        if (attempted && ptc())
        {
            // Interrupted: the candidates that could still have won; the others stay pruned.
            for (std::size_t r = k; r < order.size() && canWin(order[r]); ++r)
            {
                candidates[order[r]].cost = nan;
                candidates[order[r]].interrupted = true;
            }
            break;
        }
        objective.solveActuation(*candidates[i].path, terms[i]);
        attempted = true;
        if (!NmpcSummary::isSuccess(terms[i].nmpcStatus) || !std::isfinite(terms[i].actuation) ||
            terms[i].actuation < 0.0)
        {
            candidates[i].cost = nan;
            continue;
        }
        candidates[i].cost = terms[i].total;
        best = std::min(best, terms[i].total);
    }
}

void errt::ERRT::resetResults()
{
    candidates_.clear();
    candidateMotions_.clear();
    selected_ = -1;
    outcome_ = Outcome::None;
    times_ = StageTimes{};
    goalsReached_.store(0);
    gainProgress_.store(std::numeric_limits<double>::quiet_NaN());
}

void errt::ERRT::warnIfWeightsDiffer() const
{
    const auto objective = std::dynamic_pointer_cast<const ExplorationObjective>(opt_);
    if (!objective)
        return;
    const ExplorationParameters &p = exploration_;
    if (objective->getDistanceWeight() == p.kD && objective->getGainWeight() == p.kNu &&
        objective->getActuationWeight() == p.kA)
        return;
    OMPL_WARN(
        "%s: the ExplorationObjective's weights (K_d %g, K_nu %g, K_a %g) rank the candidates; the planner's "
        "parameters say K_d %g, K_nu %g, K_a %g (set both, or use errt::ExplorationProblem)",
        getName().c_str(), objective->getDistanceWeight(), objective->getGainWeight(), objective->getActuationWeight(),
        p.kD, p.kNu, p.kA);
}

void errt::ERRT::reportSeedIfInInterval(std::uint_fast32_t seed)
{
    if (seed >= 1 && seed <= 0xffffffffULL)  // the `seed` parameter's interval; others are used, not reported
        exploration_.seed = seed;
}

void errt::ERRT::setLocalSeed(std::uint_fast32_t seed)
{
    localSeed_ = seed;
    reportSeedIfInInterval(seed);
    rng_.setLocalSeed(seed);
    SeededNearestNeighborsGNAT<Motion *>::reseed(nn_, seed);
}

void errt::ERRT::setup()
{
    SeededNearestNeighborsGNAT<Motion *>::installIn(nn_, *si_->getStateSpace(), localSeed_);
    og::RRTstar::setup();
}

void errt::ERRT::clear()
{
    og::RRTstar::clear();
    rng_.setLocalSeed(localSeed_);
    SeededNearestNeighborsGNAT<Motion *>::reseed(nn_, localSeed_);
    // A cleared planner starts the goal bias at the region's first goal again, so a re-solve with the same seeds
    // replays the same tree.
    if (pdef_)
        if (const auto multi = std::dynamic_pointer_cast<MultiGoalRegion>(pdef_->getGoal()))
            multi->resetSampling();
    resetResults();
    progressIterations_.store(0);
    bestCostProgress_.store(std::numeric_limits<double>::quiet_NaN());
}

ob::PlannerStatus errt::ERRT::solve(const ob::PlannerTerminationCondition &ptc)
{
    const ompl::time::point start = ompl::time::now();
    resetResults();
    // RRT*'s C++ setters take any value; params() refuses these, and so does solve(), before setup() (RRT*'s
    // setup() would silently replace a negative range with the automatic one).
    const double range = getRange(), goalBias = getGoalBias();
    const InheritedRange rangeInterval = inheritedRange("range", ""),
                         goalBiasInterval = inheritedRange("goal_bias", "");
    if (!rangeInterval.accepts(range) || !goalBiasInterval.accepts(goalBias))
    {
        OMPL_ERROR("%s: range %g and goal bias %g: the range must be %s, the goal bias %s", getName().c_str(), range,
                   goalBias, rangeInterval.interval().c_str(), goalBiasInterval.interval().c_str());
        outcome_ = Outcome::InvalidSettings;
        times_.total = secondsSince(start);
        return ob::PlannerStatus::ABORT;
    }
    // Range 0 is RRT*'s automatic range, which RRT* fixes in setup() only: set after setup(), it would be a step of
    // length 0.
    if (range == 0.0 && setup_)
        ompl::tools::SelfConfig(si_, getName()).configurePlannerRange(maxDistance_);
    checkValidity();
    const auto multi = std::dynamic_pointer_cast<MultiGoalRegion>(pdef_->getGoal());
    if (multi && multi->getGoalCount() == 0)
    {
        OMPL_ERROR("%s: the MultiGoalRegion holds no goal (nothing left to explore)", getName().c_str());
        outcome_ = Outcome::NoGoals;
        times_.total = secondsSince(start);
        return ob::PlannerStatus::INVALID_GOAL;
    }

    if (multi)
    {
        // RRT*'s focusing options keep the tree to what can improve its best solution, the path to the nearest goal:
        // the paths to the other goals are then not grown (and informed sampling draws maxSampleCount() goal states
        // and builds one ellipsoid per state: thousands of them).
        std::string focusing;
        const std::pair<bool, const char *> options[] = {{getInformedSampling(), "informed_sampling"},
                                                         {getSampleRejection(), "sample_rejection"},
                                                         {getNewStateRejection(), "new_state_rejection"},
                                                         {getTreePruning(), "tree_pruning"}};
        for (const auto &option : options)
            if (option.first)
                focusing += (focusing.empty() ? "" : ", ") + std::string(option.second);
        if (!focusing.empty())
        {
            OMPL_ERROR(
                "%s: %s cannot be used with a MultiGoalRegion: it would focus the tree on the nearest goal and "
                "stop growing it toward the others; turn it off",
                getName().c_str(), focusing.c_str());
            outcome_ = Outcome::InvalidSettings;
            times_.total = secondsSince(start);
            return ob::PlannerStatus::ABORT;
        }
    }

    warnIfWeightsDiffer();

    // RRT* evaluates the condition once per iteration, before counting it: stop after iterationLimit_ of them.
    // The progress atomics are refreshed there, on the planning thread.
    const unsigned int first = iterations_;
    const unsigned int limit = exploration_.iter;
    const ob::PlannerTerminationCondition budget([this, first, limit] {
        progressIterations_.store(iterations_);
        if (bestGoalMotion_ != nullptr)
            bestCostProgress_.store(bestCost_.value());
        return iterations_ - first >= limit;
    });
    const ob::PlannerStatus status = og::RRTstar::solve(ob::plannerOrTerminationCondition(ptc, budget));
    progressIterations_.store(iterations_);
    if (bestGoalMotion_ != nullptr)
        bestCostProgress_.store(bestCost_.value());
    times_.tree = secondsSince(start);

    if (status == ob::PlannerStatus::INVALID_START)
    {
        outcome_ = Outcome::InvalidStart;
        times_.total = secondsSince(start);
        return status;
    }
    if (!multi)
    {
        outcome_ = status == ob::PlannerStatus::EXACT_SOLUTION ? Outcome::Selected : Outcome::NoGoalReached;
        times_.total = secondsSince(start);
        return status;
    }

    ompl::time::point stage = ompl::time::now();
    extractCandidates(*multi, ptc);
    times_.improvement = secondsSince(stage);

    stage = ompl::time::now();
    if (goalsReached_.load() > 0)
        evaluateCandidates(candidates_, ptc);
    // An evaluator's and the ExplorationObjective's costs are totals, the least wins; the default evaluation's
    // are the objective's own costs, compared as the objective compares them.
    const bool objectiveCosts = !evaluator_ && !std::dynamic_pointer_cast<ExplorationObjective>(opt_);
    const auto better = [&](double a, double b) {
        return objectiveCosts ? opt_->isCostBetterThan(ob::Cost(a), ob::Cost(b)) : a < b;
    };
    for (std::size_t i = 0; i < candidates_.size(); ++i)
    {
        const Candidate &c = candidates_[i];
        if (!c.reached || !c.path || std::isnan(c.cost))
            continue;  // unreached, unimproved (interrupted) or excluded
        if (selected_ < 0 || better(c.cost, candidates_[static_cast<std::size_t>(selected_)].cost))
            selected_ = static_cast<int>(i);
    }
    times_.evaluation = secondsSince(stage);
    times_.total = secondsSince(start);

    if (selected_ < 0)
    {
        const bool interrupted = wasInterrupted();
        OMPL_INFORM("%s: no candidate among %zu goals (%u reached%s)", getName().c_str(), multi->getGoalCount(),
                    goalsReached_.load(), interrupted ? ", evaluation interrupted by the termination condition" : "");
        outcome_ = interrupted ? Outcome::Interrupted : Outcome::NoGoalReached;
        if (status != ob::PlannerStatus::EXACT_SOLUTION)
            return status;
        // Goals were reached but the evaluator excluded them all: RRT*'s exact path is not a selection.
        pdef_->clearSolutionPaths();
        return ob::PlannerStatus::TIMEOUT;
    }

    const Candidate &best = candidates_[static_cast<std::size_t>(selected_)];
    bestCostProgress_.store(best.cost);
    gainProgress_.store(best.informationGain);
    pdef_->clearSolutionPaths();
    ob::PlannerSolution solution(std::make_shared<og::PathGeometric>(*best.path));
    solution.setPlannerName(getName());
    solution.setOptimized(opt_, ob::Cost(best.cost), opt_->isSatisfied(ob::Cost(best.cost)));
    pdef_->addSolutionPath(solution);
    outcome_ = Outcome::Selected;
    OMPL_INFORM("%s: %u of %zu goals reached; selected goal %zu (cost %g, length %g)", getName().c_str(),
                goalsReached_.load(), multi->getGoalCount(), best.goal, best.cost, best.length);
    return ob::PlannerStatus::EXACT_SOLUTION;
}

void errt::ERRT::extractCandidates(const MultiGoalRegion &goals, const ob::PlannerTerminationCondition &ptc)
{
    const std::size_t n = goals.getGoalCount();
    candidates_.assign(n, Candidate{});
    candidateMotions_.assign(n, nullptr);
    Motion probe(si_);
    std::vector<Motion *> inside;
    std::vector<std::size_t> reached;
    for (std::size_t i = 0; i < n; ++i)
    {
        Candidate &c = candidates_[i];
        c.goal = i;
        si_->copyState(probe.state, goals.getGoal(i));
        inside.clear();
        nn_->nearestR(&probe, goals.getGoalRadius(i), inside);
        if (inside.empty())
            continue;
        // The lowest-cost vertex in the ball from which the goal itself is a collision-free straight motion away,
        // else the lowest-cost vertex: with a large ball the lowest-cost one is often near the start and cannot
        // see the goal, and its improved path would stop short of it.
        std::stable_sort(inside.begin(), inside.end(),
                         [&](const Motion *a, const Motion *b) { return opt_->isCostBetterThan(a->cost, b->cost); });
        const Motion *best = inside.front();
        if (si_->isValid(probe.state))
            for (const Motion *m : inside)
                if (si_->checkMotion(m->state, probe.state))
                {
                    best = m;
                    break;
                }
        reached.push_back(i);
        c.reached = true;
        c.treeCost = best->cost.value();
        candidateMotions_[i] = best;
        c.treePath = std::make_shared<og::PathGeometric>(si_);
        for (const Motion *m = best; m != nullptr; m = m->parent)
            c.treePath->append(m->state);
        c.treePath->reverse();
    }
    si_->freeState(probe.state);
    goalsReached_.store(static_cast<unsigned int>(reached.size()));

    // Improved in order of tree cost (then goal index): when the termination condition fires here, the candidates
    // improved so far are the tree's best, not the first goals in order. Once it has fired, at least one is still
    // improved; the others keep their tree path and are marked interrupted.
    std::stable_sort(reached.begin(), reached.end(), [&](std::size_t a, std::size_t b) {
        return opt_->isCostBetterThan(candidateMotions_[a]->cost, candidateMotions_[b]->cost);
    });
    const TrajectoryImprover improver(si_, exploration_.interpolationSpacing);
    std::vector<const ob::State *> chain;
    for (std::size_t k = 0; k < reached.size(); ++k)
    {
        Candidate &c = candidates_[reached[k]];
        if (k > 0 && ptc())
        {
            c.interrupted = true;
            continue;
        }
        chain.assign(c.treePath->getStates().begin(), c.treePath->getStates().end());
        c.path = std::make_shared<og::PathGeometric>(improver.improve(chain, goals.getGoal(c.goal), &c.goalConnected));
        c.length = c.path->length();
    }
}

void errt::ERRT::getPlannerData(ob::PlannerData &data) const
{
    const bool anyCandidate =
        std::any_of(candidateMotions_.begin(), candidateMotions_.end(), [](const Motion *m) { return m != nullptr; });
    if (!anyCandidate)
    {
        og::RRTstar::getPlannerData(data);
        return;
    }
    ob::Planner::getPlannerData(data);
    // The goal vertices go in first: PlannerData (OMPL 1.5.2) keeps the goal index list sorted only when goals
    // are marked in ascending vertex order, and isGoalVertex() relies on that order.
    for (std::size_t i = 0; i < candidateMotions_.size(); ++i)
        if (candidateMotions_[i] != nullptr)
            data.addGoalVertex(ob::PlannerDataVertex(candidateMotions_[i]->state, static_cast<int>(i) + 1));
    std::vector<Motion *> motions;
    if (nn_)
        nn_->list(motions);
    for (const Motion *m : motions)
    {
        if (m->parent == nullptr)
            data.addStartVertex(ob::PlannerDataVertex(m->state));
        else
            data.addEdge(ob::PlannerDataVertex(m->parent->state), ob::PlannerDataVertex(m->state));
    }
}

const char *errt::toString(ERRT::Outcome outcome)
{
    switch (outcome)
    {
        case ERRT::Outcome::None:
            return "none";
        case ERRT::Outcome::InvalidStart:
            return "invalid_start";
        case ERRT::Outcome::NoGoals:
            return "no_goals";
        case ERRT::Outcome::NoGoalReached:
            return "no_goal_reached";
        case ERRT::Outcome::Interrupted:
            return "interrupted";
        case ERRT::Outcome::Selected:
            return "selected";
        case ERRT::Outcome::InvalidSettings:
            return "invalid_settings";
    }
    return "unknown";
}
