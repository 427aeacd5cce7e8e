#include <errt/Exception.h>
#include <errt/planners/ERRT.h>
#include <errt/planners/MultiGoalRegion.h>
#include <errt/planners/TrajectoryImprover.h>

#include <ompl/base/PlannerData.h>
#include <ompl/util/Console.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>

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
}  // namespace

errt::ERRT::ERRT(const ob::SpaceInformationPtr &si) : og::RRTstar(si)
{
    setName("ERRT");
    bestCostProgress_.store(std::numeric_limits<double>::quiet_NaN());
    declareParam<unsigned int>("iterations", this, &ERRT::setIterations, &ERRT::getIterations, "1:1:100000000");
    declareParam<double>("interpolation_spacing", this, &ERRT::setInterpolationSpacing, &ERRT::getInterpolationSpacing,
                         "0.01:0.01:100.");
    // These replace RRT*'s properties of the same names: they read atomics only.
    addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(progressIterations_.load()); });
    addPlannerProgressProperty("best cost REAL", [this] { return realString(bestCostProgress_.load()); });
    addPlannerProgressProperty("goals reached INTEGER", [this] { return std::to_string(goalsReached_.load()); });
}

errt::ERRT::~ERRT() = default;

void errt::ERRT::setIterations(unsigned int iterations)
{
    if (iterations == 0)
        throw Exception("ERRT: parameter 'iterations' is 0; it must be >= 1");
    iterationLimit_ = iterations;
}

void errt::ERRT::setInterpolationSpacing(double spacing)
{
    if (!std::isfinite(spacing) || spacing <= 0.0)
        throw Exception("ERRT: parameter 'interpolation_spacing' is " + std::to_string(spacing) +
                        "; it must be finite and > 0");
    interpolationSpacing_ = spacing;
}

void errt::ERRT::setCandidateEvaluator(CandidateEvaluator evaluator)
{
    evaluator_ = std::move(evaluator);
}

void errt::ERRT::evaluateCandidates(std::vector<Candidate> &candidates)
{
    if (evaluator_)
    {
        evaluator_(candidates);
        return;
    }
    for (Candidate &c : candidates)
        if (c.reached)
            c.cost = c.length;
}

void errt::ERRT::resetResults()
{
    candidates_.clear();
    candidateMotions_.clear();
    selected_ = -1;
    outcome_ = Outcome::None;
    times_ = StageTimes{};
    goalsReached_.store(0);
}

void errt::ERRT::clear()
{
    og::RRTstar::clear();
    resetResults();
    progressIterations_.store(0);
    bestCostProgress_.store(std::numeric_limits<double>::quiet_NaN());
}

ob::PlannerStatus errt::ERRT::solve(const ob::PlannerTerminationCondition &ptc)
{
    const ompl::time::point start = ompl::time::now();
    resetResults();
    checkValidity();
    const auto multi = std::dynamic_pointer_cast<MultiGoalRegion>(pdef_->getGoal());
    if (multi && multi->getGoalCount() == 0)
    {
        OMPL_ERROR("%s: the MultiGoalRegion holds no goal (nothing left to explore)", getName().c_str());
        outcome_ = Outcome::NoGoals;
        times_.total = secondsSince(start);
        return ob::PlannerStatus::INVALID_GOAL;
    }

    // RRT* evaluates the condition once per iteration, before counting it: stop after iterationLimit_ of them.
    // The progress atomics are refreshed there, on the planning thread.
    const unsigned int first = iterations_;
    const ob::PlannerTerminationCondition budget([this, first] {
        progressIterations_.store(iterations_);
        if (bestGoalMotion_ != nullptr)
            bestCostProgress_.store(bestCost_.value());
        return iterations_ - first >= iterationLimit_;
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
    extractCandidates(*multi);
    times_.improvement = secondsSince(stage);

    stage = ompl::time::now();
    if (goalsReached_.load() > 0)
        evaluateCandidates(candidates_);
    for (std::size_t i = 0; i < candidates_.size(); ++i)
    {
        const Candidate &c = candidates_[i];
        if (!c.reached || std::isnan(c.cost))
            continue;
        if (selected_ < 0 || c.cost < candidates_[static_cast<std::size_t>(selected_)].cost)
            selected_ = static_cast<int>(i);
    }
    times_.evaluation = secondsSince(stage);
    times_.total = secondsSince(start);

    if (selected_ < 0)
    {
        OMPL_INFORM("%s: no candidate among %zu goals (%u reached)", getName().c_str(), multi->getGoalCount(),
                    goalsReached_.load());
        outcome_ = Outcome::NoGoalReached;
        if (status != ob::PlannerStatus::EXACT_SOLUTION)
            return status;
        // Goals were reached but the evaluator excluded them all: RRT*'s exact path is not a selection.
        pdef_->clearSolutionPaths();
        return ob::PlannerStatus::TIMEOUT;
    }

    const Candidate &best = candidates_[static_cast<std::size_t>(selected_)];
    bestCostProgress_.store(best.cost);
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

void errt::ERRT::extractCandidates(const MultiGoalRegion &goals)
{
    const std::size_t n = goals.getGoalCount();
    candidates_.assign(n, Candidate{});
    candidateMotions_.assign(n, nullptr);
    const TrajectoryImprover improver(si_, interpolationSpacing_);
    Motion probe(si_);
    std::vector<Motion *> inside;
    unsigned int reached = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        Candidate &c = candidates_[i];
        c.goal = i;
        si_->copyState(probe.state, goals.getGoal(i));
        inside.clear();
        nn_->nearestR(&probe, goals.getGoalRadius(i), inside);
        const Motion *best = nullptr;
        for (const Motion *m : inside)
            if (best == nullptr || opt_->isCostBetterThan(m->cost, best->cost))
                best = m;
        if (best == nullptr)
            continue;
        ++reached;
        c.reached = true;
        c.treeCost = best->cost.value();
        candidateMotions_[i] = best;
        std::vector<const ob::State *> chain;
        for (const Motion *m = best; m != nullptr; m = m->parent)
            chain.push_back(m->state);
        std::reverse(chain.begin(), chain.end());
        c.treePath = std::make_shared<og::PathGeometric>(si_);
        for (const ob::State *s : chain)
            c.treePath->append(s);
        c.path = std::make_shared<og::PathGeometric>(improver.improve(chain, goals.getGoal(i), &c.goalConnected));
        c.length = c.path->length();
    }
    si_->freeState(probe.state);
    goalsReached_.store(reached);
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
