#pragma once

#include <errt/Exception.h>

#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cstdint>
#include <memory>
#include <string>

namespace errt
{
    /**
     * @brief A RealVectorStateSampler with its own seed, instead of one drawn from OMPL's process-wide sequence: every
     * sampler a space allocates after seedSpace() draws the same states, so a planner re-solving after clear()
     * samples them again, and concurrent calls stay reproducible.
     */
    class SeededRealVectorSampler : public ompl::base::RealVectorStateSampler
    {
    public:
        /** @brief A sampler of @p space whose random numbers come from @p seed. */
        SeededRealVectorSampler(const ompl::base::StateSpace *space, std::uint_fast32_t seed)
            : ompl::base::RealVectorStateSampler(space)
        {
            rng_.setLocalSeed(seed);
        }

        /**
         * @brief Give @p space (a RealVectorStateSpace) an allocator of samplers seeded with @p seed.
         * @throws errt::Exception for a null or another kind of space (the sampler reads a RealVectorStateSpace).
         */
        static void seedSpace(const ompl::base::StateSpacePtr &space, std::uint_fast32_t seed)
        {
            if (dynamic_cast<const ompl::base::RealVectorStateSpace *>(space.get()) == nullptr)
                throw Exception("SeededRealVectorSampler::seedSpace: " +
                                (space ? "space '" + space->getName() + "' is not a RealVectorStateSpace"
                                       : std::string("the space is null")));
            space->setStateSamplerAllocator(
                [seed](const ompl::base::StateSpace *s) { return std::make_shared<SeededRealVectorSampler>(s, seed); });
        }
    };
}  // namespace errt
