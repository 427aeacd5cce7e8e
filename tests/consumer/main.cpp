// Uses the installed errt package through its umbrella header: plans one motion check on a small octree.
#include <errt/errt.h>

#include <octomap/OcTree.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cstdio>
#include <memory>

int main()
{
    auto tree = std::make_shared<octomap::OcTree>(0.5);
    for (double x = 0.25; x < 4.0; x += 0.5)
        for (double y = 0.25; y < 4.0; y += 0.5)
            for (double z = 0.25; z < 2.0; z += 0.5)
                tree->updateNode(octomap::point3d(x, y, z), x > 2.0 && x < 2.5 && y < 3.0);

    auto space = std::make_shared<ompl::base::RealVectorStateSpace>(3);
    ompl::base::RealVectorBounds bounds(3);
    bounds.setLow(0.0);
    bounds.setHigh(4.0);
    bounds.setHigh(2, 2.0);
    space->setBounds(bounds);
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<errt::OctoMapValidityChecker>(si, tree, 0.2));
    si->setMotionValidator(std::make_shared<errt::VoxelMotionValidator>(si));
    si->setup();

    ompl::base::ScopedState<> a(si), b(si);
    a = std::vector<double>{0.5, 0.5, 1.0};
    b = std::vector<double>{3.5, 0.5, 1.0};
    const bool blocked = !si->checkMotion(a.get(), b.get());
    std::printf("errt consumer: motion through the wall is %s\n", blocked ? "blocked" : "free");
    return blocked ? 0 : 1;
}
