#pragma once

#include <errt/planners/SeededNearestNeighborsGNAT.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <atomic>
#include <cstdint>
#include <limits>
#include <string>

namespace errt
{
    /**
     * @brief OMPL's RRTstar with its own seed for its random choices (goal bias, and the pivots of its
     * nearest-neighbour structure, SeededNearestNeighborsGNAT), instead of seeds drawn from OMPL's process-wide
     * sequence: with a seeded state sampler (see ExplorationProblem) a call is reproducible even while other threads
     * plan. Otherwise exactly ompl::geometric::RRTstar, apart from its progress properties ("iterations INTEGER",
     * "best cost REAL", same text as RRTstar's): they read copies refreshed on the planning thread at every
     * iteration, so that ompl::tools::Benchmark's progress thread does not read RRTstar's counters while they change.
     */
    class SeededRRTstar : public ompl::geometric::RRTstar
    {
    public:
        /** @brief RRTstar on @p si whose random choices come from @p seed. */
        SeededRRTstar(const ompl::base::SpaceInformationPtr &si, std::uint_fast32_t seed) : RRTstar(si), seed_(seed)
        {
            rng_.setLocalSeed(seed);
            addPlannerProgressProperty("iterations INTEGER",
                                       [this] { return std::to_string(progressIterations_.load()); });
            addPlannerProgressProperty("best cost REAL", [this] { return std::to_string(progressBestCost_.load()); });
        }

        /** @brief RRTstar's solve; the progress copies are refreshed at every check of @p ptc. */
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override
        {
            refreshProgress();
            const ompl::base::PlannerStatus status = RRTstar::solve(ompl::base::PlannerTerminationCondition([&] {
                refreshProgress();
                return ptc();
            }));
            refreshProgress();
            return status;
        }
        using ompl::base::Planner::solve;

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
            refreshProgress();
        }

    private:
        void refreshProgress()
        {
            progressIterations_.store(numIterations());
            progressBestCost_.store(bestCost().value());
        }

        std::uint_fast32_t seed_;
        std::atomic<unsigned int> progressIterations_{0};
        std::atomic<double> progressBestCost_{std::numeric_limits<double>::quiet_NaN()};
    };
}  // namespace errt
