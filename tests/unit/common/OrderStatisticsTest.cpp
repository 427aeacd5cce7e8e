#include "common/OrderStatistics.h"

#include <gtest/gtest.h>

#include <cmath>

TEST(OrderStatistics, MedianOfOddAndEvenCountsInAnyOrder)
{
    EXPECT_DOUBLE_EQ(errt::detail::median({3.0, 1.0, 2.0}), 2.0);
    EXPECT_DOUBLE_EQ(errt::detail::median({4.0, 1.0, 3.0, 2.0}), 2.5);
    EXPECT_DOUBLE_EQ(errt::detail::median({7.0}), 7.0);
    EXPECT_TRUE(std::isnan(errt::detail::median({})));
}

TEST(OrderStatistics, NearestRankIsTheCeilOfQNthSmallest)
{
    const std::vector<double> v{50.0, 10.0, 40.0, 20.0, 30.0};
    EXPECT_DOUBLE_EQ(errt::detail::nearestRank(v, 0.5), 30.0);   // ceil(2.5) = 3rd
    EXPECT_DOUBLE_EQ(errt::detail::nearestRank(v, 0.95), 50.0);  // ceil(4.75) = 5th
    EXPECT_DOUBLE_EQ(errt::detail::nearestRank(v, 0.2), 10.0);   // ceil(1) = 1st
    EXPECT_DOUBLE_EQ(errt::detail::nearestRank(v, 0.21), 20.0);  // ceil(1.05) = 2nd
    EXPECT_DOUBLE_EQ(errt::detail::nearestRank(v, 1e-9), 10.0);  // never below the 1st
    EXPECT_DOUBLE_EQ(errt::detail::nearestRank({1.0, 2.0, 3.0, 4.0}, 0.5), 2.0);
    EXPECT_TRUE(std::isnan(errt::detail::nearestRank({}, 0.5)));
}
