#pragma once

#include <errt/planners/SeededNearestNeighborsGNAT.h>

#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <cstdint>

namespace errt
{
    /**
     * @brief OMPL's RRTstar with its own seed for its random choices (goal bias, and the pivots of its
     * nearest-neighbour structure, SeededNearestNeighborsGNAT), instead of seeds drawn from OMPL's process-wide
     * sequence: with a seeded state sampler (see ExplorationProblem) a call is reproducible even while other threads
     * plan. Otherwise exactly ompl::geometric::RRTstar.
     */
    class SeededRRTstar : public ompl::geometric::RRTstar
    {
    public:
        /** @brief RRTstar on @p si whose random choices come from @p seed. */
        SeededRRTstar(const ompl::base::SpaceInformationPtr &si, std::uint_fast32_t seed) : RRTstar(si), seed_(seed)
        {
            rng_.setLocalSeed(seed);
        }

        /** @brief Seed the random choices again (e.g. for the next run of a benchmark). */
        void setLocalSeed(std::uint_fast32_t seed)
        {
            seed_ = seed;
            rng_.setLocalSeed(seed);
            SeededNearestNeighborsGNAT<Motion *>::reseed(nn_, seed_);
        }

        /** @brief RRTstar's setup, with a seeded GNAT on a metric space unless a structure was set before. */
        void setup() override
        {
            SeededNearestNeighborsGNAT<Motion *>::installIn(nn_, *si_->getStateSpace(), seed_);
            RRTstar::setup();
        }

        /** @brief RRTstar's clear; the nearest-neighbour structure's pivots restart from the seed. */
        void clear() override
        {
            RRTstar::clear();
            SeededNearestNeighborsGNAT<Motion *>::reseed(nn_, seed_);
        }

    private:
        std::uint_fast32_t seed_;
    };
}  // namespace errt
