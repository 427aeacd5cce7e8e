#include <errt/mission/MissionSummary.h>

const char *errt::toString(MissionSummary::Outcome outcome)
{
    switch (outcome)
    {
        case MissionSummary::Outcome::Complete:
            return "complete";
        case MissionSummary::Outcome::TimeLimit:
            return "time_limit";
        case MissionSummary::Outcome::Collision:
            return "collision";
        case MissionSummary::Outcome::Stalled:
            return "stalled";
        case MissionSummary::Outcome::Stopped:
            return "stopped";
        case MissionSummary::Outcome::Error:
            return "error";
    }
    return "unknown";
}
