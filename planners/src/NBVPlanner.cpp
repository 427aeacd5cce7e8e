#include <errt/Exception.h>
#include <errt/planners/NBVPlanner.h>

#include "common/ParameterText.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    std::string number(double v)
    {
        std::ostringstream out;
        out << std::setprecision(10) << v;
        return out.str();
    }

    void requireIn(const char *name, double v, double lo, double hi)
    {
        if (!(v >= lo && v <= hi))
            throw errt::Exception(std::string("NBVPlanner: parameter '") + name + "' = " + number(v) + " is outside [" +
                                  number(lo) + ", " + number(hi) + "]");
    }

    Eigen::Vector3d positionOf(const ob::State *s)
    {
        const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        return Eigen::Vector3d(v[0], v[1], v[2]);
    }

    void setPosition(ob::State *s, const Eigen::Vector3d &p)
    {
        double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        v[0] = p.x();
        v[1] = p.y();
        v[2] = p.z();
    }
}  // namespace

template <typename T>
void errt::NBVPlanner::declareChecked(const std::string &name, void (NBVPlanner::*setter)(T),
                                      T (NBVPlanner::*getter)() const, const std::string &range)
{
    // OMPL's setParam() reports std::invalid_argument as a failed set (returns false, logs the message). Every
    // value is read strictly here (errt::detail::parseParameter), not by OMPL's conversion.
    params_.declareParam<std::string>(
        name,
        [this, setter, name](const std::string &text) {
            const T value = detail::parseParameter<T>(name, text);
            try
            {
                (this->*setter)(value);
            }
            catch (const Exception &e)
            {
                throw std::invalid_argument(e.what());
            }
        },
        [this, getter] { return detail::parameterText((this->*getter)()); });
    params_[name].setRangeSuggestion(range);
}

errt::NBVPlanner::NBVPlanner(const ob::SpaceInformationPtr &si, std::shared_ptr<const SensorVisibility> visibility)
    : ob::Planner(si, "NBVP"), visibility_(std::move(visibility))
{
    specs_.approximateSolutions = false;
    specs_.optimizingPaths = false;
    specs_.multithreaded = false;
    specs_.directed = true;

    declareChecked<double>("range", &NBVPlanner::setRange, &NBVPlanner::getRange, "0.01:0.01:100.");
    declareChecked<double>("lambda", &NBVPlanner::setLambda, &NBVPlanner::getLambda, "0.:0.01:100.");
    declareChecked<unsigned int>("min_nodes", &NBVPlanner::setMinNodes, &NBVPlanner::getMinNodes, "1:1:1000000");
    declareChecked<unsigned int>("max_nodes", &NBVPlanner::setMaxNodes, &NBVPlanner::getMaxNodes, "1:1:1000000");
    declareChecked<double>("zero_gain", &NBVPlanner::setZeroGain, &NBVPlanner::getZeroGain, "0.:1.:1000000000000.");
    declareChecked<double>("overshoot", &NBVPlanner::setOvershoot, &NBVPlanner::getOvershoot, "0.:0.1:100.");
    declareChecked<unsigned int>("failed_sample_factor", &NBVPlanner::setFailedSampleFactor,
                                 &NBVPlanner::getFailedSampleFactor, "1:1:1000000");
    declareChecked<std::uint64_t>("seed", &NBVPlanner::setSeed, &NBVPlanner::getSeed, "1:1:4294967295");

    addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_.load()); });
    addPlannerProgressProperty("nodes INTEGER", [this] { return std::to_string(nodeCount_.load()); });
    addPlannerProgressProperty("best gain REAL", [this] { return number(bestProgress_.load()); });
}

errt::NBVPlanner::~NBVPlanner()
{
    freeStates();
}

void errt::NBVPlanner::setSensorVisibility(std::shared_ptr<const SensorVisibility> visibility)
{
    if (!visibility)
        throw Exception("NBVPlanner: the sensor visibility is null");
    visibility_ = std::move(visibility);
}

void errt::NBVPlanner::setSeedBranch(std::vector<Eigen::Vector3d> branch)
{
    for (std::size_t i = 0; i < branch.size(); ++i)
        if (!branch[i].allFinite())
            throw Exception("NBVPlanner: seed branch point " + std::to_string(i) + " is not finite");
    seed_ = std::move(branch);
}

void errt::NBVPlanner::setRange(double range)
{
    requireIn("range", range, 0.01, 100.0);
    range_ = range;
}

void errt::NBVPlanner::setLambda(double lambda)
{
    requireIn("lambda", lambda, 0.0, 100.0);
    lambda_ = lambda;
}

void errt::NBVPlanner::setMinNodes(unsigned int nodes)
{
    requireIn("min_nodes", nodes, 1.0, 1e6);
    minNodes_ = nodes;
}

void errt::NBVPlanner::setMaxNodes(unsigned int nodes)
{
    requireIn("max_nodes", nodes, 1.0, 1e6);
    maxNodes_ = nodes;
}

void errt::NBVPlanner::setZeroGain(double zeroGain)
{
    requireIn("zero_gain", zeroGain, 0.0, 1e12);
    zeroGain_ = zeroGain;
}

void errt::NBVPlanner::setOvershoot(double overshoot)
{
    requireIn("overshoot", overshoot, 0.0, 100.0);
    overshoot_ = overshoot;
}

void errt::NBVPlanner::setFailedSampleFactor(unsigned int factor)
{
    requireIn("failed_sample_factor", factor, 1.0, 1e6);
    failedFactor_ = factor;
}

void errt::NBVPlanner::setSeed(std::uint64_t seed)
{
    requireIn("seed", static_cast<double>(seed), 1.0, 4294967295.0);
    rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed));
}

void errt::NBVPlanner::setup()
{
    const auto *space = dynamic_cast<const ob::RealVectorStateSpace *>(si_->getStateSpace().get());
    if (space == nullptr || space->getDimension() != 3)
        throw Exception("NBVPlanner: the state space must be a RealVectorStateSpace of dimension 3, got '" +
                        si_->getStateSpace()->getName() + "'");
    ob::Planner::setup();
}

void errt::NBVPlanner::freeStates()
{
    for (ob::State *s : states_)
        si_->freeState(s);
    states_.clear();
}

void errt::NBVPlanner::clear()
{
    ob::Planner::clear();
    freeStates();
    nodes_.clear();
    best_ = -1;
    outcome_ = Outcome::None;
    interrupted_ = false;
    iterations_ = 0;
    nodeCount_ = 0;
    bestProgress_ = 0.0;
}

std::size_t errt::NBVPlanner::nearest(const Eigen::Vector3d &p) const
{
    std::size_t best = 0;
    double bestD = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < nodes_.size(); ++i)
    {
        const double d = (nodes_[i].position - p).squaredNorm();
        if (d < bestD)
        {
            bestD = d;
            best = i;
        }
    }
    return best;
}

bool errt::NBVPlanner::extend(const Eigen::Vector3d &target)
{
    const std::size_t parent = nearest(target);
    const Eigen::Vector3d origin = nodes_[parent].position;
    Eigen::Vector3d direction = target - origin;
    const double length = direction.norm();
    if (!(length > 0.0))
        return false;
    // A target within one step is taken as it is, so that re-inserted seed points keep their positions bit for bit
    // (a stepped node's distance to its parent may round to just above the range: hence the 1e-9 tolerance).
    const bool step = length > range_ * (1.0 + 1e-9);
    if (step)
        direction *= range_ / length;
    const Eigen::Vector3d p = step ? Eigen::Vector3d(origin + direction) : target;

    ob::State *state = si_->allocState();
    setPosition(state, p);
    bool valid = si_->satisfiesBounds(state) && si_->isValid(state) && si_->checkMotion(states_[parent], state);
    if (valid && overshoot_ > 0.0)
    {
        ob::State *beyond = si_->allocState();
        setPosition(beyond, p + direction.normalized() * overshoot_);
        valid = si_->satisfiesBounds(beyond) && si_->isValid(beyond) && si_->checkMotion(state, beyond);
        si_->freeState(beyond);
    }
    if (!valid)
    {
        si_->freeState(state);
        return false;
    }

    scratch_.clear();
    Node n;
    n.position = p;
    n.parent = static_cast<int>(parent);
    n.cost = nodes_[parent].cost + direction.norm();
    n.gain = visibility_->visibleFrom(p, scratch_);
    n.value = nodes_[parent].value + static_cast<double>(n.gain) * std::exp(-lambda_ * n.cost);
    nodes_.push_back(n);
    states_.push_back(state);
    nodeCount_ = nodes_.size() - 1;
    if (n.value > zeroGain_ && (best_ < 0 || n.value > nodes_[static_cast<std::size_t>(best_)].value))
    {
        best_ = static_cast<int>(nodes_.size() - 1);
        bestProgress_ = n.value;
    }
    return true;
}

ob::PlannerStatus errt::NBVPlanner::solve(const ob::PlannerTerminationCondition &ptc)
{
    if (!setup_)
        setup();
    if (!visibility_)
        throw Exception("NBVPlanner: no sensor visibility set (setSensorVisibility())");
    if (!pdef_)
        throw Exception("NBVPlanner: no problem definition set");
    clear();  // every call grows a fresh tree (the original clears it per call)
    // Its answer replaces the last call's: a shorter branch of an earlier call must not stay the problem's solution
    // (OMPL ranks exact solutions by length, and this planner's do not improve from call to call as RRT*'s do).
    pdef_->clearSolutionPaths();

    const ob::State *start = pdef_->getStartStateCount() > 0 ? pdef_->getStartState(0) : nullptr;
    if (start == nullptr || !si_->satisfiesBounds(start) || !si_->isValid(start))
    {
        OMPL_ERROR("%s: %s", getName().c_str(),
                   start == nullptr ? "no start state" : "the start state is invalid or out of bounds");
        outcome_ = Outcome::InvalidStart;
        return ob::PlannerStatus::INVALID_START;
    }

    Node root;
    root.position = positionOf(start);
    nodes_.push_back(root);
    states_.push_back(si_->cloneState(start));

    // The previous best branch first (the original's bestBranchMemory_), in order from the root outward.
    std::size_t iterations = 0;
    for (const Eigen::Vector3d &p : seed_)
    {
        if (ptc)
            break;
        extend(p);
        iterations_ = ++iterations;
    }

    const ob::RealVectorBounds &bounds = si_->getStateSpace()->as<ob::RealVectorStateSpace>()->getBounds();
    bool stalled = false;
    while (!ptc)
    {
        const std::size_t added = nodes_.size() - 1;
        const bool gainFound = best_ >= 0;
        if (gainFound ? added >= minNodes_ : added >= maxNodes_)
            break;
        if (iterations > static_cast<std::size_t>(failedFactor_) * (added + 1))
        {
            stalled = true;
            break;
        }
        const Eigen::Vector3d sample(rng_.uniformReal(bounds.low[0], bounds.high[0]),
                                     rng_.uniformReal(bounds.low[1], bounds.high[1]),
                                     rng_.uniformReal(bounds.low[2], bounds.high[2]));
        extend(sample);
        iterations_ = ++iterations;
    }

    const std::size_t added = nodes_.size() - 1;
    if (best_ >= 0)
    {
        outcome_ = Outcome::Selected;
        interrupted_ = added < minNodes_;
        auto path = std::make_shared<og::PathGeometric>(si_);
        std::vector<int> chain;
        for (int n = best_; n >= 0; n = nodes_[static_cast<std::size_t>(n)].parent)
            chain.push_back(n);
        for (auto it = chain.rbegin(); it != chain.rend(); ++it)
            path->append(states_[static_cast<std::size_t>(*it)]);
        pdef_->addSolutionPath(path, false, 0.0, getName());
        OMPL_DEBUG("%s: %zu nodes, %zu samples, best branch value %g over %zu nodes%s", getName().c_str(), added,
                   iterations, getBestValue(), chain.size() - 1, interrupted_ ? " (interrupted)" : "");
        return ob::PlannerStatus::EXACT_SOLUTION;
    }
    if (stalled)
    {
        outcome_ = Outcome::Stalled;
        OMPL_WARN("%s: %zu samples for %zu nodes, no gain found", getName().c_str(), iterations, added);
        return ob::PlannerStatus::ABORT;
    }
    if (added >= maxNodes_)
    {
        outcome_ = Outcome::NoGain;
        OMPL_INFORM("%s: no gain found in %zu nodes", getName().c_str(), added);
        return ob::PlannerStatus::INVALID_GOAL;
    }
    outcome_ = Outcome::Interrupted;
    return ob::PlannerStatus::TIMEOUT;
}

std::vector<Eigen::Vector3d> errt::NBVPlanner::getBestBranch() const
{
    std::vector<Eigen::Vector3d> out;
    if (outcome_ != Outcome::Selected || best_ < 0)
        return out;
    for (int n = best_; n >= 0; n = nodes_[static_cast<std::size_t>(n)].parent)
        out.push_back(nodes_[static_cast<std::size_t>(n)].position);
    return {out.rbegin(), out.rend()};
}

std::vector<Eigen::Vector3d> errt::NBVPlanner::getRemainingBranch() const
{
    std::vector<Eigen::Vector3d> branch = getBestBranch();
    if (branch.size() <= 2)
        return {};
    return {branch.begin() + 2, branch.end()};
}

void errt::NBVPlanner::getPlannerData(ob::PlannerData &data) const
{
    ob::Planner::getPlannerData(data);
    if (nodes_.empty())
        return;
    data.addStartVertex(ob::PlannerDataVertex(states_[0]));
    for (std::size_t i = 1; i < nodes_.size(); ++i)
    {
        const auto p = static_cast<std::size_t>(nodes_[i].parent);
        data.addEdge(ob::PlannerDataVertex(states_[p]), ob::PlannerDataVertex(states_[i]), ob::PlannerDataEdge(),
                     ob::Cost(nodes_[i].cost - nodes_[p].cost));
    }
    if (best_ >= 0)
        data.tagState(states_[static_cast<std::size_t>(best_)], 1);
}

const char *errt::toString(NBVPlanner::Outcome outcome)
{
    switch (outcome)
    {
        case NBVPlanner::Outcome::None:
            return "none";
        case NBVPlanner::Outcome::InvalidStart:
            return "invalid_start";
        case NBVPlanner::Outcome::Selected:
            return "selected";
        case NBVPlanner::Outcome::NoGain:
            return "no_gain";
        case NBVPlanner::Outcome::Interrupted:
            return "interrupted";
        case NBVPlanner::Outcome::Stalled:
            return "stalled";
    }
    return "unknown";
}
