#include <errt/planners/ExplorationParameters.h>

#include <errt/objectives/ExplorationObjective.h>

#include <cmath>
#include <sstream>

namespace
{
    /** Empty when @p value is finite and in [lo, hi]. */
    std::string inRange(const char *name, double value, double lo, double hi, const char *unit = "")
    {
        if (std::isfinite(value) && value >= lo && value <= hi)
            return {};
        std::ostringstream out;
        out << "parameter '" << name << "' is " << value << "; it must be in [" << lo << ", " << hi << "]" << unit;
        return out.str();
    }

    /** Empty for a valid `range` (ExplorationParameters::acceptsRange()). */
    std::string rangeCheck(double range)
    {
        if (errt::ExplorationParameters::acceptsRange(range))
            return {};
        std::ostringstream out;
        out << "parameter 'range' is " << range
            << "; it must be 0 (automatic) or a finite number >= " << errt::ExplorationParameters::kMinRange << " [m]";
        return out.str();
    }

    std::string vectorInRange(const char *name, const Eigen::Vector3d &v, double lo, double hi)
    {
        for (int i = 0; i < 3; ++i)
        {
            std::string e = inRange(name, v[i], lo, hi);
            if (!e.empty())
                return e + " on each entry";
        }
        return {};
    }

    template <typename T>
    std::string countInRange(const char *name, T value, T lo, T hi)
    {
        if (value >= lo && value <= hi)
            return {};
        return "parameter '" + std::string(name) + "' is " + std::to_string(value) + "; it must be in [" +
               std::to_string(lo) + ", " + std::to_string(hi) + "]";
    }
}  // namespace

std::string errt::ExplorationParameters::validate() const
{
    const std::string checks[] = {
        countInRange<std::size_t>("n_goal", nGoal, 1, 10000),
        inRange("r_s", rS, 0.1, 1000.0, " m"),
        inRange("theta_s", thetaS, 0.01, 3.14, " rad"),
        inRange("l_s", lS, 0.0, 10.0, " m"),
        inRange("K_d", kD, 0.0, ExplorationObjective::kMaxWeight),
        inRange("K_nu", kNu, 0.0, ExplorationObjective::kMaxWeight),
        inRange("K_a", kA, 0.0, ExplorationObjective::kMaxWeight),
        vectorInRange("Q_u", qU, 0.0, 1e6),
        vectorInRange("Q_du", qDu, 0.0, 1e6),
        countInRange<unsigned int>("iter", iter, 1, kMaxIterations),
        inRange("g_res", gRes, 0.0, 10.0, " m (0 = the octree's resolution)"),
        countInRange<unsigned int>("n_p", nP, 1, 1000),
        inRange("robot_radius", robotRadius, 0.01, 10.0, " m"),
        rangeCheck(range),
        inRange("goal_radius", goalRadius, 0.01, 100.0, " m"),
        inRange("interpolation_spacing", interpolationSpacing, 0.01, 100.0, " m"),
        countInRange<std::uint64_t>("seed", seed, 1, 0xffffffffULL),
        vectorInRange("local_box_half_extent", localBoxHalfExtent, 0.1, 10000.0),
        inRange("min_goal_distance", minGoalDistance, 0.0, 1000.0, " m"),
    };
    for (const std::string &e : checks)
        if (!e.empty())
            return e;
    for (int i = 0; i < 3; ++i)
        if (qU[i] + qDu[i] <= 0.0)
        {
            std::ostringstream out;
            out << "parameter 'Q_u + Q_du' is " << qU[i] + qDu[i] << " on entry " << i
                << "; it must be > 0 on each diagonal entry";
            return out.str();
        }
    return {};
}

const char *errt::toString(ExplorationPlanner planner)
{
    switch (planner)
    {
        case ExplorationPlanner::ERRT:
            return "errt";
        case ExplorationPlanner::RRTstar:
            return "rrtstar";
        case ExplorationPlanner::NBVP:
            return "nbvp";
        case ExplorationPlanner::Frontier:
            return "frontier";
    }
    return "unknown";
}

bool errt::plannerFromString(const std::string &name, ExplorationPlanner &planner)
{
    for (const ExplorationPlanner p : {ExplorationPlanner::ERRT, ExplorationPlanner::RRTstar, ExplorationPlanner::NBVP,
                                       ExplorationPlanner::Frontier})
        if (name == toString(p))
        {
            planner = p;
            return true;
        }
    return false;
}
