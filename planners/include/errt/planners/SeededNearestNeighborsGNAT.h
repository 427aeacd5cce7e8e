#pragma once

// OMPL 1.5's NearestNeighborsGNATNoThreadSafety.h uses std::cout without including <iostream>.
#include <iostream>

#include <ompl/datastructures/GreedyKCenters.h>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <ompl/datastructures/Permutation.h>
#include <ompl/base/StateSpace.h>

#include <cstdint>
#include <memory>

namespace errt
{
    /**
     * @brief OMPL's GNAT, the nearest-neighbour structure RRT* picks for a metric space, with its pivot choices drawn
     * from a seed instead of OMPL's process-wide sequence.
     *
     * GNAT's queries are exact, so the pivots change only the structure's shape, and with it which of several points
     * at exactly the same distance a k-nearest query keeps (e.g. duplicate vertices at a goal centre). With the
     * seed, the shape follows from the planner's seed. (Among points at exactly the same distance GNAT also orders
     * by address; that follows from the order of allocations, the same in every run of a program.) ERRT and
     * SeededRRTstar use it unless a structure was set with setNearestNeighbors() before setup().
     */
    template <typename T>
    class SeededNearestNeighborsGNAT : public ompl::NearestNeighborsGNATNoThreadSafety<T>
    {
    public:
        /** @brief An empty structure whose pivots come from @p seed. */
        explicit SeededNearestNeighborsGNAT(std::uint_fast32_t seed) { setSeed(seed); }

        /**
         * @brief Draw the next pivots from @p seed's stream, and restart the shuffle of the children a query visits
         * (its own fixed-seed generator), so that after clear() the same points and queries give the same shape and
         * the same answers as a fresh structure.
         */
        void setSeed(std::uint_fast32_t seed)
        {
            SeededCenters centers(seed);
            centers.setDistanceFunction(this->pivotSelector_.getDistanceFunction());
            this->pivotSelector_ = centers;  // the base part: GNAT holds a GreedyKCenters by value
            this->permutation_ = ompl::Permutation(this->maxDegree_);
        }

        /**
         * @brief For a planner's setup(): @p nn becomes a structure seeded from @p plannerSeed, unless it is set
         * already (setNearestNeighbors()) or @p space is not a metric space (RRT* then picks another structure).
         */
        static void installIn(std::shared_ptr<ompl::NearestNeighbors<T>> &nn, const ompl::base::StateSpace &space,
                              std::uint_fast32_t plannerSeed)
        {
            if (!nn && space.isMetricSpace())
                nn = std::make_shared<SeededNearestNeighborsGNAT>(seedFor(plannerSeed));
        }

        /** @brief For a planner's clear() and setLocalSeed(): reseed @p nn from @p plannerSeed if it is one of these.
         */
        static void reseed(const std::shared_ptr<ompl::NearestNeighbors<T>> &nn, std::uint_fast32_t plannerSeed)
        {
            if (const auto gnat = std::dynamic_pointer_cast<SeededNearestNeighborsGNAT>(nn))
                gnat->setSeed(seedFor(plannerSeed));
        }

    private:
        /** The structure's seed from the planner's (a stream apart from the planner's own). */
        static std::uint_fast32_t seedFor(std::uint_fast32_t plannerSeed)
        {
            return static_cast<std::uint_fast32_t>((plannerSeed + 0x9E3779B9u) & 0xFFFFFFFFu);
        }

        /** GreedyKCenters with a seeded generator (its generator is protected). */
        class SeededCenters : public ompl::GreedyKCenters<T>
        {
        public:
            explicit SeededCenters(std::uint_fast32_t seed) { this->rng_.setLocalSeed(seed); }
        };
    };
}  // namespace errt
