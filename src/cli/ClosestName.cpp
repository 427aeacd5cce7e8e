#include "ClosestName.h"

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <limits>

namespace
{
    std::string lower(std::string s)
    {
        std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
        return s;
    }

    /** Levenshtein distance, case-insensitive. */
    std::size_t editDistance(const std::string &a0, const std::string &b0)
    {
        const std::string a = lower(a0), b = lower(b0);
        std::vector<std::size_t> row(b.size() + 1);
        for (std::size_t j = 0; j <= b.size(); ++j)
            row[j] = j;
        for (std::size_t i = 1; i <= a.size(); ++i)
        {
            std::size_t diagonal = row[0];
            row[0] = i;
            for (std::size_t j = 1; j <= b.size(); ++j)
            {
                const std::size_t up = row[j];
                row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
                diagonal = up;
            }
        }
        return row[b.size()];
    }
}  // namespace

std::string errt::cli::closestName(const std::string &name, const std::vector<std::string> &known)
{
    std::string closest;
    std::size_t best = std::numeric_limits<std::size_t>::max();
    for (const std::string &k : known)
    {
        const std::size_t d = editDistance(name, k);
        if (d < best)
        {
            best = d;
            closest = k;
        }
    }
    return best <= std::max<std::size_t>(2, name.size() / 3) ? closest : std::string();
}
