#include <errt/planners/ERRT.h>
#include <errt/planners/SeededNearestNeighborsGNAT.h>
#include <errt/planners/SeededRRTstar.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

namespace
{
    using Structure = errt::SeededNearestNeighborsGNAT<int>;

    /** The order in which a structure over 400 points (several splits) lists them: it follows the pivots. */
    std::vector<int> listing(Structure &nn)
    {
        for (int i = 0; i < 400; ++i)
            nn.add(i);
        std::vector<int> out;
        nn.list(out);
        return out;
    }

    std::shared_ptr<Structure> structure(std::uint_fast32_t seed)
    {
        auto nn = std::make_shared<Structure>(seed);
        // Points on a curve in the plane: distances between indices, no two alike in general.
        nn->setDistanceFunction([](const int &a, const int &b) {
            return std::hypot(std::cos(0.37 * a) * a - std::cos(0.37 * b) * b,
                              std::sin(0.37 * a) * a - std::sin(0.37 * b) * b);
        });
        return nn;
    }

    ompl::base::SpaceInformationPtr plane()
    {
        auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
        space->setBounds(0.0, 1.0);
        auto si = std::make_shared<ompl::base::SpaceInformation>(space);
        si->setStateValidityChecker([](const ompl::base::State *) { return true; });
        si->setup();
        return si;
    }

    /** True when @p planner's nearest-neighbour structure is a seeded GNAT (a planner class derived for the test,
     *  so that it sees RRT*'s protected parts). */
    template <typename Planner>
    struct Exposed : Planner
    {
        using Planner::Planner;
        bool seededStructure() const
        {
            using Motion = typename Planner::Motion;
            return std::dynamic_pointer_cast<errt::SeededNearestNeighborsGNAT<Motion *>>(this->nn_) != nullptr;
        }
    };
}  // namespace

TEST(SeededNearestNeighborsGNAT, ThePivotsFollowTheSeed)
{
    // Without its own seed, GNAT drew its pivots from OMPL's process-wide sequence: two structures over the same
    // points were shaped differently.
    const auto a = structure(7), b = structure(7), c = structure(8);
    const std::vector<int> la = listing(*a), lb = listing(*b), lc = listing(*c);
    ASSERT_EQ(la.size(), 400u);
    EXPECT_EQ(la, lb) << "the same seed must give the same structure";
    EXPECT_NE(la, lc) << "another seed should give other pivots";
    // clear() and the seed again: the same shape once more.
    a->clear();
    a->setSeed(7);
    EXPECT_EQ(listing(*a), la);
    // The queries are GNAT's (exact): the nearest of a point is itself.
    EXPECT_EQ(b->nearest(123), 123);
}

TEST(SeededNearestNeighborsGNAT, ERRTAndSeededRRTstarUseIt)
{
    const auto si = plane();
    Exposed<errt::ERRT> errt(si);
    errt.setup();
    EXPECT_TRUE(errt.seededStructure());
    Exposed<errt::SeededRRTstar> rrt(si, 3);
    rrt.setup();
    EXPECT_TRUE(rrt.seededStructure());
    // A structure set before setup() is kept.
    Exposed<errt::SeededRRTstar> linear(si, 3);
    linear.setNearestNeighbors<ompl::NearestNeighborsLinear>();
    linear.setup();
    EXPECT_FALSE(linear.seededStructure());
}
