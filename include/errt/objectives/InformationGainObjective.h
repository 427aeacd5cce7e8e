#pragma once

#include <errt/exploration/InformationGain.h>
#include <errt/map/StatePosition.h>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>

#include <Eigen/Core>

#include <cstddef>
#include <memory>
#include <vector>

namespace errt
{
    /**
     * @brief The exploration term of ERRT as an OMPL objective: path-level information gain nu (paper,
     * Algorithm 2) and J_e = -K_nu * nu, with a zero per-motion cost for the tree.
     *
     * Why the tree sees zero: nu counts @e distinct voxels over a whole path, so it is not a sum of per-motion
     * terms (PathGeometric::cost() sums motionCost() over segments and cannot express it). A per-motion reward
     * would have to be negative, and negative costs make OMPL's RRT* rewire into a cycle and recurse forever in
     * updateChildCosts. Any non-negative proxy (e.g. a penalty on motions that see little) would bend the tree
     * away from the shortest paths that ERRT extracts to each goal (paper, Section III-C-2) and so change what is
     * ranked. Hence stateCost() and motionCost() return identityCost() (0, non-negative, admissible heuristics),
     * so the objective can sit in an ompl::base::MultiOptimizationObjective beside the path length without
     * changing the tree, and the ranking of candidate paths uses pathGain() / explorationCost().
     *
     * Paths are turned into points by pathPoints(): each segment from state a to state b is split into
     * n = max(1, ceil(|b - a| / spacing)) equal pieces (positions only, via StatePosition), emitting
     * a + (k / n) (b - a) for k = 0 .. n - 1, then the last state. Segments shared by candidate paths give
     * bit-identical points, which InformationGain's cache reuses.
     *
     * Thread-safe like InformationGain.
     */
    class InformationGainObjective : public ompl::base::OptimizationObjective
    {
    public:
        /** @brief The paper's interpolation spacing (metres). */
        static constexpr double kDefaultSpacing = 0.75;

        /**
         * @brief Gain of paths in @p si's space (RealVectorStateSpace(3) or SE3StateSpace) evaluated by @p gain,
         * interpolated every @p spacing metres (0: use the path's states as they are), weighted by @p weight
         * (K_nu).
         * @throws errt::Exception for a null gain, another kind of space, a negative or non-finite spacing, or
         * a weight outside [0, ExplorationObjective::kMaxWeight].
         */
        InformationGainObjective(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const InformationGain> gain,
                                 double spacing = kDefaultSpacing, double weight = 1.0);

        /** @brief identityCost(): the gain is not a property of a single state. */
        ompl::base::Cost stateCost(const ompl::base::State *s) const override;
        /** @brief identityCost(): non-negative; see the class description. */
        ompl::base::Cost motionCost(const ompl::base::State *s1, const ompl::base::State *s2) const override;

        /** @brief The interpolated positions of @p path (see the class description). */
        std::vector<Eigen::Vector3d> pathPoints(const ompl::geometric::PathGeometric &path) const;
        /** @brief nu, per-point counts and voxel set of @p path. */
        InformationGain::Result evaluatePath(const ompl::geometric::PathGeometric &path) const;
        /** @brief nu of @p path. */
        std::size_t pathGain(const ompl::geometric::PathGeometric &path) const;
        /** @brief nu of each path (candidate paths of one tree share the cache). */
        std::vector<std::size_t> pathGains(const std::vector<ompl::geometric::PathGeometric> &paths) const;
        /** @brief J_e = -K_nu * nu of @p path: a path-level value for ranking, never a tree cost. */
        ompl::base::Cost explorationCost(const ompl::geometric::PathGeometric &path) const;

        /** @brief Interpolation spacing in metres (0: none). */
        double spacing() const { return spacing_; }
        /** @brief K_nu. */
        double weight() const { return weight_; }
        /** @brief The gain evaluator. */
        const InformationGain &informationGain() const { return *gain_; }

    private:
        std::shared_ptr<const InformationGain> gain_;
        StatePosition position_;
        double spacing_;
        double weight_;
    };
}  // namespace errt
