#pragma once

/**
 * @file errt.h
 * @brief Umbrella header: the whole public API of the errt library.
 */

#include <errt/Exception.h>
#include <errt/exploration/GoalGenerator.h>
#include <errt/exploration/InformationGain.h>
#include <errt/map/Bounds.h>
#include <errt/map/GridIndex.h>
#include <errt/map/OctoMapValidityChecker.h>
#include <errt/map/PlanningMap.h>
#include <errt/map/RayHit.h>
#include <errt/map/StatePosition.h>
#include <errt/map/VoxelMotionValidator.h>
#include <errt/map/VoxelState.h>
#include <errt/mission/DiscoverableSpace.h>
#include <errt/mission/DiscoverySimulator.h>
#include <errt/mission/ExplorationMission.h>
#include <errt/mission/MissionLog.h>
#include <errt/mission/MissionOptions.h>
#include <errt/mission/MissionSummary.h>
#include <errt/mission/PathFollower.h>
#include <errt/mission/VehicleSimulator.h>
#include <errt/mission/WorldIndex.h>
#include <errt/nmpc/DynamicsModel.h>
#include <errt/nmpc/IpoptOptionError.h>
#include <errt/nmpc/NmpcOptions.h>
#include <errt/nmpc/NmpcSolver.h>
#include <errt/nmpc/NmpcSummary.h>
#include <errt/nmpc/UavModel.h>
#include <errt/objectives/ActuationObjective.h>
#include <errt/objectives/ExplorationObjective.h>
#include <errt/objectives/InformationGainObjective.h>
#include <errt/planners/Candidate.h>
#include <errt/planners/ERRT.h>
#include <errt/planners/ExplorationEvaluator.h>
#include <errt/planners/ExplorationParameters.h>
#include <errt/planners/ExplorationProblem.h>
#include <errt/planners/FrontierSelector.h>
#include <errt/planners/MultiGoalRegion.h>
#include <errt/planners/NBVPlanner.h>
#include <errt/planners/SeededNearestNeighborsGNAT.h>
#include <errt/planners/SeededRRTstar.h>
#include <errt/planners/SeededRealVectorSampler.h>
#include <errt/planners/TrajectoryImprover.h>
#include <errt/sensor/LidarModel.h>
#include <errt/sensor/SensorModel.h>
#include <errt/sensor/SensorVisibility.h>
#include <errt/world/CaveGenerator.h>
#include <errt/world/CaveLayout.h>
#include <errt/world/CaveOptions.h>
#include <errt/world/MeshImporter.h>
#include <errt/world/VoxelCounts.h>
#include <errt/world/VoxelGrid.h>
#include <errt/world/World.h>
