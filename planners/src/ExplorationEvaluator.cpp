#include "common/MessageText.h"

#include <errt/Exception.h>
#include <errt/objectives/ExplorationObjective.h>
#include <errt/map/StatePosition.h>
#include <errt/planners/ExplorationEvaluator.h>

#include <ompl/util/Time.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace
{
    double secondsSince(const ompl::time::point &start)
    {
        return ompl::time::seconds(ompl::time::now() - start);
    }

    std::string checkWeight(const char *name, double v)
    {
        if (!errt::ExplorationObjective::isValidWeight(v))
            return std::string("ExplorationEvaluator: parameter '") + name + "' is " + errt::detail::numberText(v) +
                   "; it must be within [0, " + errt::detail::numberText(errt::ExplorationObjective::kMaxWeight) + "]";
        return {};
    }
}  // namespace

errt::ExplorationEvaluator::ExplorationEvaluator(std::shared_ptr<const InformationGain> gain, NmpcSolverPtr solver,
                                                 const Eigen::VectorXd &state, const Options &options)
    : gain_(std::move(gain)), solver_(std::move(solver))
{
    if (!gain_)
        throw Exception("ExplorationEvaluator: the information gain is null");
    if (!solver_)
        throw Exception("ExplorationEvaluator: the NMPC solver is null");
    setOptions(options);
    setState(state);
}

errt::ExplorationEvaluator::ExplorationEvaluator(std::shared_ptr<const InformationGain> gain, NmpcSolverPtr solver,
                                                 const Eigen::VectorXd &state)
    : ExplorationEvaluator(std::move(gain), std::move(solver), state, Options())
{
}

std::string errt::ExplorationEvaluator::validate(const Options &options)
{
    for (const std::string &e : {checkWeight("K_d", options.distanceWeight), checkWeight("K_nu", options.gainWeight),
                                 checkWeight("K_a", options.actuationWeight)})
        if (!e.empty())
            return e;
    return {};
}

void errt::ExplorationEvaluator::setOptions(const Options &options)
{
    const std::string error = validate(options);
    if (!error.empty())
        throw Exception(error);
    options_ = options;
}

void errt::ExplorationEvaluator::setState(const Eigen::VectorXd &state)
{
    const unsigned int n = solver_->getModel()->getStateDimension();
    if (state.size() != static_cast<Eigen::Index>(n))
        throw Exception("ExplorationEvaluator: the measured state has " + std::to_string(state.size()) +
                        " entries; the model '" + solver_->getModel()->getName() + "' needs " + std::to_string(n));
    if (!state.allFinite())
        throw Exception("ExplorationEvaluator: the measured state is not finite");
    state_ = state;
}

std::function<void(std::vector<errt::Candidate> &)> errt::ExplorationEvaluator::candidateEvaluator()
{
    return [this](std::vector<Candidate> &candidates) { evaluate(candidates); };
}

void errt::ExplorationEvaluator::evaluate(std::vector<Candidate> &candidates)
{
    evaluate(candidates, ompl::base::plannerNonTerminatingCondition());
}

void errt::ExplorationEvaluator::evaluate(std::vector<Candidate> &candidates,
                                          const ompl::base::PlannerTerminationCondition &ptc)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    evaluations_.assign(candidates.size(), Evaluation{});
    selected_ = -1;
    times_ = StageTimes{};
    solves_ = 0;
    interrupted_ = false;

    // Stage 1: the path points and the gains of every reached candidate (one batch: shared per-point cache).
    ompl::time::point stage = ompl::time::now();
    std::vector<std::size_t> reached;
    std::vector<std::vector<Eigen::Vector3d>> points;
    for (std::size_t i = 0; i < candidates.size(); ++i)
    {
        Candidate &c = candidates[i];
        evaluations_[i].goal = c.goal;
        if (!c.reached || !c.path || c.path->getStateCount() == 0)
        {
            // Reached but not improved: the termination condition fired during the improvement.
            if (c.reached && c.interrupted)
            {
                evaluations_[i].state = State::Interrupted;
                interrupted_ = true;
            }
            c.cost = nan;
            continue;
        }
        // From the path itself: a caller's candidate may leave `length` at its default (infinity, and with K_d = 0 a
        // NaN bound that would break the sort below).
        evaluations_[i].length = c.path->length();
        c.length = evaluations_[i].length;
        if (!Candidate::moves(c.path->getStateCount(), c.length))
        {
            evaluations_[i].state = State::NoMotion;
            c.cost = nan;
            continue;
        }
        const StatePosition position(*c.path->getSpaceInformation()->getStateSpace());
        std::vector<Eigen::Vector3d> p;
        p.reserve(c.path->getStateCount());
        for (const ompl::base::State *s : c.path->getStates())
            p.push_back(position.position(s));
        points.push_back(std::move(p));
        reached.push_back(i);
    }
    const std::vector<std::size_t> gains = gain_->gains(points);
    times_.gain = secondsSince(stage);

    // Stage 2 (part of selection): the bounds and the order of the NMPC solves.
    stage = ompl::time::now();
    std::vector<std::size_t> order;  // positions into reached / points
    for (std::size_t k = 0; k < reached.size(); ++k)
    {
        const std::size_t i = reached[k];
        Evaluation &e = evaluations_[i];
        e.distanceCost = options_.distanceWeight * e.length;
        e.gain = gains[k];
        e.gainComputed = true;
        candidates[i].informationGain = static_cast<double>(e.gain);
        e.explorationCost = -options_.gainWeight * static_cast<double>(e.gain);
        e.lowerBound = e.distanceCost + e.explorationCost;
        if (e.gain == 0)
        {
            e.state = State::NoGain;
            candidates[i].cost = nan;
            continue;
        }
        e.state = State::Pruned;
        candidates[i].cost = std::numeric_limits<double>::infinity();
        order.push_back(k);
    }
    // Sorting by (lowerBound, index) makes the order, and so the set of solves, independent of std::sort.
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const double la = evaluations_[reached[a]].lowerBound, lb = evaluations_[reached[b]].lowerBound;
        return la < lb || (la == lb && reached[a] < reached[b]);
    });
    times_.selection += secondsSince(stage);

    // Stage 3: NMPC in bound order; with pruning, stop once the next bound is strictly above the best total. The
    // solver's parallelism p (NmpcSolver::getParallelism) sets the rounds: the next p candidates whose bounds do not
    // exceed the best total of the earlier rounds are solved at once. Every solve is from the default start, so a
    // candidate's J_a does not depend on the rounds, and which candidates are solved depends only on p.
    stage = ompl::time::now();
    double best = std::numeric_limits<double>::infinity();
    const std::size_t width = std::max(1u, solver_->getParallelism());
    std::size_t next = 0;
    std::vector<std::size_t> round;
    std::vector<const std::vector<Eigen::Vector3d> *> paths;
    while (next < order.size())
    {
        round.clear();
        paths.clear();
        while (round.size() < width && next < order.size())
        {
            if (options_.pruning && evaluations_[reached[order[next]]].lowerBound > best)
            {
                next = order.size();  // the bounds are sorted: every later candidate is above the best too
                break;
            }
            round.push_back(order[next]);
            paths.push_back(&points[order[next]]);
            ++next;
        }
        if (round.empty())
            break;
        if (solves_ > 0 && ptc())
        {
            // Out of time: this round and every later candidate are left unsolved.
            interrupted_ = true;
            for (std::size_t k = 0; k < order.size(); ++k)
            {
                const std::size_t i = reached[order[k]];
                const bool unsolved = std::find(round.begin(), round.end(), order[k]) != round.end() || k >= next;
                const bool prunable = options_.pruning && evaluations_[i].lowerBound > best;
                if (evaluations_[i].state == State::Pruned && unsolved && !prunable)
                {
                    evaluations_[i].state = State::Interrupted;
                    candidates[i].cost = nan;
                    candidates[i].interrupted = true;
                }
            }
            break;
        }
        const std::vector<NmpcSummary> summaries = solver_->solveAll(paths, state_);
        solves_ += summaries.size();
        for (std::size_t r = 0; r < round.size(); ++r)
        {
            const std::size_t i = reached[round[r]];
            const NmpcSummary &summary = summaries[r];
            Evaluation &e = evaluations_[i];
            e.nmpcStatus = summary.status;
            // A solve that did not converge has no optimal inputs, so no J_a (its fallback inputs may even be u_ref,
            // J_a = 0, which would win): excluded, as a non-finite or negative J_a is.
            if (!summary.succeeded() || !std::isfinite(summary.actuationCost) || summary.actuationCost < 0.0)
            {
                e.state = State::Failed;
                candidates[i].cost = nan;
                continue;
            }
            e.state = State::Solved;
            e.actuation = summary.actuationCost;
            e.total = e.lowerBound + options_.actuationWeight * e.actuation;
            candidates[i].cost = e.total;
            best = std::min(best, e.total);
        }
    }
    times_.nmpc = secondsSince(stage);

    // Stage 4: the least total, ties to the least index (as ERRT's own selection).
    stage = ompl::time::now();
    for (std::size_t i = 0; i < evaluations_.size(); ++i)
        if (evaluations_[i].solved() &&
            (selected_ < 0 || evaluations_[i].total < evaluations_[static_cast<std::size_t>(selected_)].total))
            selected_ = static_cast<int>(i);
    times_.selection += secondsSince(stage);
}

const char *errt::toString(ExplorationEvaluator::State state)
{
    switch (state)
    {
        case ExplorationEvaluator::State::NotReached:
            return "not_reached";
        case ExplorationEvaluator::State::NoMotion:
            return "no_motion";
        case ExplorationEvaluator::State::NoGain:
            return "no_gain";
        case ExplorationEvaluator::State::Pruned:
            return "pruned";
        case ExplorationEvaluator::State::Solved:
            return "solved";
        case ExplorationEvaluator::State::Failed:
            return "failed";
        case ExplorationEvaluator::State::Interrupted:
            return "interrupted";
    }
    return "unknown";
}
