#pragma once
// Order statistics of the micro-benchmarks' counters: the library's own (src/common/OrderStatistics.h), with 0 for
// no values, as a counter needs a number.

#include "common/OrderStatistics.h"

#include <vector>

namespace errt::bench
{
    /** @brief The median of @p v (the mean of the two middle values for an even count); 0 when empty. */
    inline double median(const std::vector<double> &v)
    {
        return v.empty() ? 0.0 : errt::detail::median(v);
    }

    /** @brief The nearest-rank @p q quantile of @p v (q in (0, 1]: the ceil(q n)-th smallest); 0 when empty. */
    inline double quantile(const std::vector<double> &v, double q)
    {
        return v.empty() ? 0.0 : errt::detail::nearestRank(v, q);
    }
}  // namespace errt::bench
