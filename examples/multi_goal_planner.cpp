// ERRT as a drop-in OMPL planner: one RRT* tree grown towards several goals at once on an OctoMap, one candidate
// path per goal, the shortest selected (the default evaluation). The planner is set up as RRTstar would be;
// the candidates it reports (getCandidates, getSelected) are ERRT's own.
#include <errt/errt.h>

#include <octomap/OcTree.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <iostream>
#include <memory>

int main()
{
    ompl::RNG::setSeed(1);  // same seed, same plan
    ompl::msg::setLogLevel(ompl::msg::LOG_INFO);

    // A 12 x 12 x 3 m room at 0.5 m with a wall at x in [6, 6.5) open for y > 9.
    auto tree = std::make_shared<octomap::OcTree>(0.5);
    for (double x = 0.25; x < 12.0; x += 0.5)
        for (double y = 0.25; y < 12.0; y += 0.5)
            for (double z = 0.25; z < 3.0; z += 0.5)
                tree->updateNode(octomap::point3d(x, y, z), x > 6.0 && x < 6.5 && y < 9.0);

    auto space = std::make_shared<ompl::base::RealVectorStateSpace>(3);
    ompl::base::RealVectorBounds bounds(3);
    bounds.setLow(0.0);
    bounds.setHigh(12.0);
    bounds.setHigh(2, 3.0);
    space->setBounds(bounds);
    ompl::geometric::SimpleSetup ss(space);
    auto si = ss.getSpaceInformation();
    ss.setStateValidityChecker(std::make_shared<errt::OctoMapValidityChecker>(si, tree, 0.4));
    si->setMotionValidator(std::make_shared<errt::VoxelMotionValidator>(si));

    ompl::base::ScopedState<> start(space);
    start = std::vector<double>{1.0, 1.0, 1.5};
    ss.setStartState(start);

    auto goals = std::make_shared<errt::MultiGoalRegion>(si);
    for (const auto &g : {std::vector<double>{10.0, 1.0, 1.5}, {10.0, 6.0, 1.5}, {3.0, 10.0, 1.5}, {11.0, 11.0, 2.0}})
    {
        ompl::base::ScopedState<> s(space);
        s = g;
        goals->addGoal(s.get(), 0.5);
    }
    ss.setGoal(goals);

    auto planner = std::make_shared<errt::ERRT>(si);
    planner->setIterations(1500);
    ss.setPlanner(planner);
    // The 1500 iterations end the call (milliseconds on this map); the 5 s only bound it on a slower problem.
    const ompl::base::PlannerStatus status = ss.solve(5.0);

    std::cout << "status: " << status.asString() << "\n";
    for (const errt::Candidate &c : planner->getCandidates())
        if (c.reached)
            std::cout << "goal " << c.goal << ": reached, length " << c.length << " m\n";
        else
            std::cout << "goal " << c.goal << ": not reached\n";
    std::cout << "selected: goal " << planner->getSelected() << "\n";
    return status == ompl::base::PlannerStatus::EXACT_SOLUTION ? 0 : 1;
}
