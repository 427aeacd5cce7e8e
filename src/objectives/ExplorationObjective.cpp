#include <errt/objectives/ExplorationObjective.h>

#include <errt/Exception.h>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace
{
    double checkedWeight(const char *name, double w)
    {
        if (!errt::ExplorationObjective::isValidWeight(w))
        {
            std::ostringstream out;
            out << "ExplorationObjective: weight '" << name << "' is " << w << "; it must be within [0, "
                << errt::ExplorationObjective::kMaxWeight << "]";
            throw errt::Exception(out.str());
        }
        return w;
    }
}  // namespace

errt::ExplorationObjective::ExplorationObjective(const ompl::base::SpaceInformationPtr &si,
                                                 std::shared_ptr<const InformationGain> gain, NmpcSolverPtr solver,
                                                 const Eigen::VectorXd &state, double kD, double kNu, double kA)
    : ompl::base::MultiOptimizationObjective(si)
{
    checkedWeight("K_d", kD);
    checkedWeight("K_nu", kNu);
    checkedWeight("K_a", kA);
    // Spacing 0: the gain of the path's own states, as ExplorationEvaluator counts it for interpolated paths.
    gain_ = std::make_shared<InformationGainObjective>(si, std::move(gain), 0.0, kNu);
    actuation_ = std::make_shared<ActuationObjective>(si, std::move(solver), state);
    addObjective(std::make_shared<ompl::base::PathLengthOptimizationObjective>(si), kD);
    addObjective(gain_, kNu);
    addObjective(actuation_, kA);
    lock();
    setCostThreshold(ompl::base::Cost(-std::numeric_limits<double>::infinity()));
    description_ = "Exploration (K_d length, K_nu information gain, K_a actuation)";
}

std::size_t errt::ExplorationObjective::pathGain(const ompl::geometric::PathGeometric &path) const
{
    return gain_->pathGain(path);
}

errt::ExplorationObjective::Terms errt::ExplorationObjective::boundTerms(
    const ompl::geometric::PathGeometric &path) const
{
    Terms t;
    t.length = path.length();
    t.distanceCost = getDistanceWeight() * t.length;
    t.gain = pathGain(path);
    t.explorationCost = -getGainWeight() * static_cast<double>(t.gain);
    return t;
}

void errt::ExplorationObjective::solveActuation(const ompl::geometric::PathGeometric &path, Terms &terms) const
{
    actuation_->getSolver()->clearWarmStart();
    const NmpcSummary summary = actuation_->solvePath(path);
    terms.nmpcStatus = summary.status;
    if (!NmpcSummary::isSuccess(summary.status) || !std::isfinite(summary.actuationCost))
    {
        // An unconverged solve's J_a is not eq. 10 (it can be 0): no total, as ERRT and the evaluator exclude it.
        terms.actuation = terms.total = std::numeric_limits<double>::quiet_NaN();
        return;
    }
    terms.actuation = summary.actuationCost;
    terms.total = terms.lowerBound() + getActuationWeight() * terms.actuation;
}

errt::ExplorationObjective::Terms errt::ExplorationObjective::evaluatePath(
    const ompl::geometric::PathGeometric &path) const
{
    if (path.getStateCount() == 0)
        throw Exception("ExplorationObjective: the path is empty");
    Terms t = boundTerms(path);
    solveActuation(path, t);
    return t;
}

ompl::base::Cost errt::ExplorationObjective::pathTotal(const ompl::geometric::PathGeometric &path) const
{
    return ompl::base::Cost(evaluatePath(path).total);
}
