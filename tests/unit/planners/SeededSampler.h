#pragma once
// A RealVectorStateSpace whose state samplers all start from one seed: a planner re-solving after clear()
// allocates a new sampler that draws the same states again.

#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cstdint>
#include <memory>

namespace errt::test
{
    /** @brief Give @p space a sampler allocator whose samplers are seeded with @p seed. */
    inline void seedStateSamplers(const ompl::base::StateSpacePtr &space, std::uint_fast32_t seed)
    {
        class Seeded : public ompl::base::RealVectorStateSampler
        {
        public:
            Seeded(const ompl::base::StateSpace *s, std::uint_fast32_t localSeed)
                : ompl::base::RealVectorStateSampler(s)
            {
                rng_.setLocalSeed(localSeed);
            }
        };
        space->setStateSamplerAllocator(
            [seed](const ompl::base::StateSpace *s) { return std::make_shared<Seeded>(s, seed); });
    }
}  // namespace errt::test
