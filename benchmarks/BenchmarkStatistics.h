#pragma once
// Order statistics of the micro-benchmarks' counters (one definition for every benchmark file).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace errt::bench
{
    /** @brief The median of @p v (the mean of the two middle values for an even count); 0 when empty. */
    inline double median(std::vector<double> v)
    {
        if (v.empty())
            return 0.0;
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }

    /** @brief The nearest-rank @p q quantile of @p v (q in (0, 1]: the ceil(q n)-th smallest); 0 when empty. */
    inline double quantile(std::vector<double> v, double q)
    {
        if (v.empty())
            return 0.0;
        std::sort(v.begin(), v.end());
        const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
        return v[std::min(v.size(), std::max<std::size_t>(rank, 1)) - 1];
    }
}  // namespace errt::bench
