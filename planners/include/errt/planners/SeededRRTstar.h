#pragma once

#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <cstdint>

namespace errt
{
    /**
     * @brief OMPL's RRTstar with its own seed for its random choices (goal bias), instead of a seed drawn from OMPL's
     * process-wide sequence: with a seeded state sampler (see ExplorationProblem) a call is reproducible even while
     * other threads plan. Otherwise exactly ompl::geometric::RRTstar.
     */
    class SeededRRTstar : public ompl::geometric::RRTstar
    {
    public:
        /** @brief RRTstar on @p si whose random choices come from @p seed. */
        SeededRRTstar(const ompl::base::SpaceInformationPtr &si, std::uint_fast32_t seed) : RRTstar(si)
        {
            rng_.setLocalSeed(seed);
        }

        /** @brief Seed the random choices again (e.g. for the next run of a benchmark). */
        void setLocalSeed(std::uint_fast32_t seed) { rng_.setLocalSeed(seed); }
    };
}  // namespace errt
