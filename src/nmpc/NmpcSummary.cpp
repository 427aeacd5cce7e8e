#include <errt/nmpc/NmpcSummary.h>

#include <cstdio>

bool errt::NmpcSummary::succeeded() const
{
    return isSuccess(status);
}

bool errt::NmpcSummary::isSuccess(Status status)
{
    return status == Status::Success || status == Status::AcceptableLevel;
}

std::string errt::NmpcSummary::statusName(Status status)
{
    switch (status)
    {
        case Status::Success:
            return "success";
        case Status::AcceptableLevel:
            return "acceptable";
        case Status::IterationLimit:
            return "iteration_limit";
        case Status::TimeLimit:
            return "time_limit";
        case Status::RestorationFailed:
            return "restoration_failed";
        case Status::Infeasible:
            return "infeasible";
        case Status::NumericalError:
            return "numerical_error";
        case Status::InvalidInput:
            return "invalid_input";
        case Status::InternalError:
            return "internal_error";
        case Status::NotSolved:
            return "not_solved";
    }
    return "unknown";
}

std::string errt::NmpcSummary::briefReport() const
{
    char buffer[256];
    std::snprintf(buffer, sizeof(buffer), "NMPC %s (%s): %u iterations, %.3f ms, J_nmpc %.6g, J_a %.6g, n_p %zu",
                  statusName(status).c_str(), message.c_str(), iterations, solveTime * 1e3, cost, actuationCost,
                  inputs.size());
    return buffer;
}
