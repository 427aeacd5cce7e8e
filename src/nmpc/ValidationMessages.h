#pragma once

// Helpers for the isValid(std::string *error) checks of the NMPC options and models (internal).

#include "common/MessageText.h"

#include <string>

namespace errt::detail
{
    /** @brief Store @p message in @p error (when given) and return false. */
    inline bool fail(std::string *error, const std::string &message)
    {
        if (error != nullptr)
            *error = message;
        return false;
    }
}  // namespace errt::detail
