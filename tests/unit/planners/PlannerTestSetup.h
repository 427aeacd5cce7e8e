#pragma once

// Shared set-up of the planner tests: a map snapshot, its visibility index and a SpaceInformation as
// errt::ExplorationProblem builds them (the octree's resolution, robot radius 0.4, unknown is an obstacle, the default
// lidar), the shipped cave snapshot, the paper cave and small exploration parameters.

#include <errt/map/Bounds.h>
#include <errt/map/OctoMapValidityChecker.h>
#include <errt/map/PlanningMap.h>
#include <errt/map/VoxelMotionValidator.h>
#include <errt/planners/ExplorationProblem.h>
#include <errt/sensor/LidarModel.h>
#include <errt/sensor/SensorVisibility.h>
#include <errt/world/CaveGenerator.h>
#include <errt/world/CaveOptions.h>
#include <errt/world/World.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <octomap/OcTree.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace errt::test
{
    /** A SpaceInformation over @p bounds (RealVectorStateSpace(3)) checking states and motions on @p map; set up. */
    inline ompl::base::SpaceInformationPtr spaceInformation(const std::shared_ptr<const PlanningMap> &map,
                                                            const Bounds &bounds)
    {
        namespace ob = ompl::base;
        auto space = std::make_shared<ob::RealVectorStateSpace>(3);
        ob::RealVectorBounds b(3);
        for (unsigned int i = 0; i < 3; ++i)
        {
            b.setLow(i, bounds.min[i]);
            b.setHigh(i, bounds.max[i]);
        }
        space->setBounds(b);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker(std::make_shared<OctoMapValidityChecker>(si, map));
        si->setMotionValidator(std::make_shared<VoxelMotionValidator>(si, map));
        si->setup();
        return si;
    }

    /** A map snapshot, its visibility index and a SpaceInformation as errt::ExplorationProblem builds them. */
    struct Scene
    {
        std::shared_ptr<const octomap::OcTree> tree;
        std::shared_ptr<const PlanningMap> map;
        std::shared_ptr<const SensorVisibility> visibility;
        ompl::base::SpaceInformationPtr si;
    };

    /** The scene of @p tree inside @p bounds (the octree's resolution, robot radius 0.4, the default lidar). */
    inline Scene makeScene(const std::shared_ptr<const octomap::OcTree> &tree, const Bounds &bounds)
    {
        Scene s;
        s.tree = tree;
        PlanningMap::Options o;
        o.robotRadius = 0.4;
        o.unknownIsObstacle = true;
        s.map = std::make_shared<const PlanningMap>(tree, bounds, o);
        s.visibility = std::make_shared<const SensorVisibility>(s.map, std::make_shared<const LidarModel>());
        s.si = spaceInformation(s.map, bounds);
        return s;
    }

    /** The scene of the octree file @p file (e.g. tests/data/cave1_known30.bt) inside the octree's metric bounds. */
    inline Scene loadScene(const std::string &file)
    {
        const auto tree = std::make_shared<const octomap::OcTree>(file);
        double x0, y0, z0, x1, y1, z1;
        tree->getMetricMin(x0, y0, z0);
        tree->getMetricMax(x1, y1, z1);
        Bounds bounds;
        bounds.min = Eigen::Vector3d(x0, y0, z0);
        bounds.max = Eigen::Vector3d(x1, y1, z1);
        return makeScene(tree, bounds);
    }

    /** The paper cave of @p seed, 30 % explored from its start. */
    struct PaperCave
    {
        std::shared_ptr<World> world;
        std::shared_ptr<const octomap::OcTree> known;
        Eigen::Vector3d start;

        explicit PaperCave(std::uint64_t seed)
        {
            world = std::make_shared<World>(CaveGenerator(CaveOptions::paperCave(seed)).generate());
            known = world->partiallyKnown(0.3);
            start = *world->start();
        }
    };

    /** Small exploration parameters: @p iter iterations, @p nGoal goals, an NMPC horizon of 20, @p seed. */
    inline ExplorationProblem::Parameters testParameters(std::uint64_t seed, unsigned int iter = 1000,
                                                         std::size_t nGoal = 20)
    {
        ExplorationProblem::Parameters p;
        p.iter = iter;
        p.nGoal = nGoal;
        p.nP = 20;
        p.seed = seed;
        return p;
    }
}  // namespace errt::test
