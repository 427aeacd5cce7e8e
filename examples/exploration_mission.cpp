// A short exploration mission through the library API: the built-in cave, the paper's set-up (lidar r_s = 6 m,
// discovery at r_s + 1 m, the UAV following each path at 1.2 m/s), stopped after 60 s of mission time.
#include <errt/errt.h>

#include <ompl/util/Console.h>

#include <iostream>

int main()
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);  // no OMPL line per planning call
    const errt::World world = errt::CaveGenerator(errt::CaveOptions::paperCave(1)).generate();

    errt::MissionOptions options;  // Table I planner parameters, goals sampled near the vehicle first
    options.timeLimit = 60.0;
    options.planningCharge = 0.5;  // each planning call costs 0.5 s of mission time, however fast this machine is
    options.seed = 3;
    errt::ExplorationMission mission(world, options);

    const errt::MissionSummary s = mission.run([](const errt::MissionLog &log, const errt::MissionSummary &now) {
        // The summary so far: mission time after this call's charge, coverage, distance, calls, ...
        std::cout << "after plan " << log.plans.size() << ": t = " << now.missionTime << " s, coverage "
                  << 100.0 * now.coverageFinal << " %, " << now.distance << " m flown\n";
    });
    std::cout << "outcome: " << errt::toString(s.outcome) << " (" << s.message << ")\n"
              << "coverage " << 100.0 * s.coverageFinal << " % of " << s.discoverableVoxels
              << " discoverable voxels, distance " << s.distance << " m, flight " << s.flightTime << " s, planning "
              << s.planningTime << " s in " << s.planningCalls << " calls\n";
    // A collision, or an exception during the mission (outcome "error": its log and figures are still kept).
    return s.collisions == 0 && s.outcome != errt::MissionSummary::Outcome::Error ? 0 : 1;
}
