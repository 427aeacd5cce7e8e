#pragma once

/**
 * @file errt.h
 * @brief Umbrella header: the whole public API of the errt library.
 */

#include <errt/Exception.h>
#include <errt/map/Bounds.h>
#include <errt/map/OctoMapValidityChecker.h>
#include <errt/map/PlanningMap.h>
#include <errt/map/RayHit.h>
#include <errt/map/StatePosition.h>
#include <errt/map/VoxelMotionValidator.h>
#include <errt/map/VoxelState.h>
