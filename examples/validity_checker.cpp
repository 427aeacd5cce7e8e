// Drop-in OMPL collision checking on an OctoMap: load (or build) a map, plug errt's validity checker and
// motion validator into a SpaceInformation, and query states and motions.
//
//   example_validity_checker [MAP.bt [X Y Z]]
//
// X Y Z is the state to check (default: 1 m inside the map's lower corner, 1.25 m up, which suits the built-in room);
// the motion goes from it along x to 1 m inside the map's far side.
#include <errt/errt.h>

#include <octomap/OcTree.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cstdlib>
#include <iostream>
#include <memory>
#include <vector>

int main(int argc, char **argv)
{
    if (argc != 1 && argc != 2 && argc != 5)
    {
        std::cerr << "usage: " << argv[0] << " [MAP.bt [X Y Z]]\n";
        return 2;
    }
    std::shared_ptr<octomap::OcTree> tree;
    if (argc > 1)
    {
        tree = std::make_shared<octomap::OcTree>(0.1);
        if (!tree->readBinary(argv[1]))
        {
            std::cerr << "cannot read " << argv[1] << "\n";
            return 1;
        }
    }
    else
    {
        // A 10 x 10 x 3 m room at 0.5 m with a wall at x in [5, 5.5) that leaves a door at y > 8.
        tree = std::make_shared<octomap::OcTree>(0.5);
        for (double x = 0.25; x < 10.0; x += 0.5)
            for (double y = 0.25; y < 10.0; y += 0.5)
                for (double z = 0.25; z < 3.0; z += 0.5)
                    tree->updateNode(octomap::point3d(x, y, z), x > 5.0 && x < 5.5 && y < 8.0);
    }

    double lo[3], hi[3];
    tree->getMetricMin(lo[0], lo[1], lo[2]);
    tree->getMetricMax(hi[0], hi[1], hi[2]);
    auto space = std::make_shared<ompl::base::RealVectorStateSpace>(3);
    ompl::base::RealVectorBounds bounds(3);
    for (int i = 0; i < 3; ++i)
    {
        bounds.setLow(i, lo[i]);
        bounds.setHigh(i, hi[i]);
    }
    space->setBounds(bounds);

    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    auto checker = std::make_shared<errt::OctoMapValidityChecker>(si, tree, 0.4);  // robot radius 0.4 m
    si->setStateValidityChecker(checker);
    si->setMotionValidator(std::make_shared<errt::VoxelMotionValidator>(si));
    si->setup();

    const auto &map = *checker->getMap();
    std::cout << "grid " << map.dims().transpose() << " at " << map.resolution()
              << " m: " << map.count(errt::VoxelState::Free) << " free, " << map.count(errt::VoxelState::Occupied)
              << " occupied, " << map.count(errt::VoxelState::Unknown) << " unknown voxels\n";

    std::vector<double> start{lo[0] + 1.0, lo[1] + 1.0, lo[2] + 1.25};
    for (int i = 0; argc == 5 && i < 3; ++i)
    {
        char *end = nullptr;
        start[static_cast<std::size_t>(i)] = std::strtod(argv[2 + i], &end);
        if (end == argv[2 + i] || *end != '\0')
        {
            std::cerr << "not a number: " << argv[2 + i] << "\n";
            return 2;
        }
    }
    ompl::base::ScopedState<> a(si), b(si);
    a = start;
    b = std::vector<double>{hi[0] - 1.0, start[1], start[2]};
    std::cout << "start valid: " << si->isValid(a.get()) << ", clearance "
              << si->getStateValidityChecker()->clearance(a.get()) << " m\n";
    std::cout << "straight motion valid: " << si->checkMotion(a.get(), b.get()) << "\n";
    return 0;
}
