#pragma once

// Medians and percentiles of measured figures (internal, not installed): one definition for the mission summary,
// the command line's reports and the benchmark programs.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace errt::detail
{
    /** @brief The median of @p v (the mean of the two middle values for an even count); NaN when empty. */
    inline double median(std::vector<double> v)
    {
        if (v.empty())
            return std::numeric_limits<double>::quiet_NaN();
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }

    /** @brief The nearest-rank @p q quantile of @p v (q in (0, 1]: the ceil(q n)-th smallest); NaN when empty. */
    inline double nearestRank(std::vector<double> v, double q)
    {
        if (v.empty())
            return std::numeric_limits<double>::quiet_NaN();
        std::sort(v.begin(), v.end());
        const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
        return v[std::min(v.size(), std::max<std::size_t>(rank, 1)) - 1];
    }
}  // namespace errt::detail
