#pragma once

// Strict conversion between the planners' OMPL parameter values and their text (internal, not installed).

#include <array>
#include <charconv>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace errt::detail
{
    /**
     * @brief The value of parameter @p name written as @p text, surrounding blanks allowed: a switch as 0, 1, true
     * or false (or t, f; letters in any case); a whole number in decimal digits; a real number in C notation; numbers
     * may carry one leading '+'
     * ("nan" and "inf" are read: the planner's own check rejects them with its message).
     * @throws std::invalid_argument naming the parameter for anything else, so that OMPL's setParam() returns false
     * and warns. (OMPL's own conversion reads "1e9" and "1.5" as the whole number 1, wraps "4294967297" to 1, takes
     * any text as a switch that is on and lets "abc" escape as an exception.)
     */
    template <typename T>
    T parseParameter(const std::string &name, const std::string &text)
    {
        const std::size_t first = text.find_first_not_of(" \t");
        const std::size_t last = text.find_last_not_of(" \t");
        const std::string t = first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
        if constexpr (std::is_same_v<T, bool>)
        {
            // In any case, as OMPL's own conversion reads false (Python's str(False) is "False").
            std::string lower = t;
            for (char &c : lower)
                c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
            if (lower == "1" || lower == "true" || lower == "t")
                return true;
            if (lower == "0" || lower == "false" || lower == "f")
                return false;
            throw std::invalid_argument("parameter '" + name + "': '" + text +
                                        "' is not 0, 1, true or false (t, f, in any case)");
        }
        else
        {
            static_assert(std::is_arithmetic_v<T>, "parseParameter reads switches and numbers");
            // One leading '+' is allowed, as C's strtod and std::stod allow it (std::from_chars does not).
            const std::size_t skip = t.size() > 1 && t[0] == '+' && t[1] != '-' && t[1] != '+' ? 1 : 0;
            T value{};
            const auto [end, ec] = std::from_chars(t.data() + skip, t.data() + t.size(), value);
            if (t.empty() || ec == std::errc::invalid_argument || end != t.data() + t.size())
                throw std::invalid_argument("parameter '" + name + "': '" + text + "' is not " +
                                            (std::is_integral_v<T> ? "a whole number" : "a number"));
            if (ec == std::errc::result_out_of_range)
                throw std::invalid_argument("parameter '" + name + "': " + t + " is out of range");
            return value;
        }
    }

    /** @brief @p value as parseParameter() reads it back exactly (the shortest such form for a real number). */
    template <typename T>
    std::string parameterText(T value)
    {
        if constexpr (std::is_same_v<T, bool>)
            return value ? "1" : "0";
        else
        {
            std::array<char, 64> buffer{};
            const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
            return std::string(buffer.data(), result.ptr);
        }
    }
}  // namespace errt::detail
