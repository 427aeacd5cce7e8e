// One exploration plan (the paper's Algorithm 3): on the built-in cave, about 30 % explored, plan from the start
// with the paper's Table I parameters and print every evaluated candidate (reached, with a path that leaves the
// start) and the selected path.
#include <errt/errt.h>

#include <octomap/OcTree.h>

#include <iostream>
#include <memory>

int main()
{
    const errt::World world = errt::CaveGenerator(errt::CaveOptions::paperCave(1)).generate();  // ground truth
    const std::shared_ptr<const octomap::OcTree> known = world.partiallyKnown(0.3);             // what is mapped

    errt::ExplorationProblem::Parameters params;  // Table I: n_goal = 40, r_s = 6 m, iter = 1500, ...
    params.seed = 7;
    errt::ExplorationProblem problem;
    const auto result =
        problem.solve(known, world.bounds(), errt::ExplorationProblem::uavState(*world.start()), params);

    std::cout << "outcome: " << errt::toString(result.outcome) << " (" << result.message << ")\n";
    for (const auto &e : result.evaluations)
        if (e.gainComputed)  // reached, with a path that leaves the start
            std::cout << "  goal " << e.goal << " (" << errt::toString(e.state) << "): length " << e.length
                      << " m, gain " << e.gain << " voxels, J_a " << e.actuation << ", total " << e.total
                      << (static_cast<int>(e.goal) == result.selected ? "  <- selected" : "") << "\n";
    std::cout << "selected path (" << result.path.size() << " points):";
    for (const auto &p : result.path)
        std::cout << " (" << p.transpose() << ")";
    std::cout << "\nstage times [s]: goals " << result.times.goals << ", tree " << result.times.tree << ", improve "
              << result.times.improve << ", gain " << result.times.gain << ", nmpc " << result.times.nmpc << ", total "
              << result.times.total << "\n";
    return result.outcome == errt::ExplorationProblem::Outcome::Selected ? 0 : 1;
}
