#pragma once

#include <string>
#include <vector>

namespace errt::cli
{
    /**
     * @brief The name among @p known nearest to @p name (Levenshtein distance, case-insensitive) when it is close
     * enough to be a misspelling (at most 2 edits, or a third of @p name's length); empty otherwise.
     */
    std::string closestName(const std::string &name, const std::vector<std::string> &known);
}  // namespace errt::cli
