#pragma once

#include <ompl/util/Exception.h>

#include <string>

namespace errt
{
    /**
     * @brief Thrown for invalid input to the errt library: bad parameters, unreadable maps, misuse of the API.
     *
     * It derives from ompl::Exception (itself a std::runtime_error), so code that already catches OMPL's
     * exceptions catches errt's as well. The message always names the offending input.
     */
    class Exception : public ompl::Exception
    {
    public:
        /** @brief An exception with message @p what. */
        explicit Exception(const std::string &what) : ompl::Exception(what) {}
    };
}  // namespace errt
