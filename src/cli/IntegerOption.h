#pragma once
// A CLI11 check for integer options that says what is wrong with a value: "Value abc is not an integer", or
// "Value -1 not in range 1 to 10000". CLI11's own Range says "not in range" for both, and an unsigned option
// without a check takes "-1" as its largest value.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <sstream>
#include <string>
#include <type_traits>

namespace errt::cli
{
    /**
     * @brief A CLI11 validator: the value is a decimal integer (optional sign, digits only) within [min, max].
     *
     * Use it with `Option::transform`: it rewrites the value without leading zeros before CLI11 converts it (CLI11
     * would read "010" as octal 8). @p showRange false leaves the range out of the help (when the full range of
     * the type is only a check that the value is an integer).
     */
    template <typename T>
    CLI::Validator integerIn(T min, T max, bool showRange = true)
    {
        static_assert(std::is_integral_v<T>, "integerIn is for integer options");
        std::ostringstream description;
        if (showRange)
            description << CLI::detail::type_name<T>() << " in [" << min << " - " << max << "]";
        return CLI::Validator(
            [min, max](std::string &input) -> std::string {
                const bool negative = !input.empty() && input[0] == '-';
                const std::size_t first = (negative || (!input.empty() && input[0] == '+')) ? 1 : 0;
                const auto isDigit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
                if (input.size() == first ||
                    !std::all_of(input.begin() + static_cast<std::ptrdiff_t>(first), input.end(), isDigit))
                    return "Value " + input + " is not an integer";
                const std::size_t nonZero = input.find_first_not_of('0', first);
                const std::string digits = nonZero == std::string::npos ? "0" : input.substr(nonZero);
                const std::string outOfRange =
                    "Value " + input + " not in range " + std::to_string(min) + " to " + std::to_string(max);
                const bool belowZero = negative && digits != "0";  // "-0" is 0
                T value{};
                if ((belowZero && std::is_unsigned_v<T>) ||
                    !CLI::detail::integral_conversion((belowZero ? "-" : "") + digits, value))
                    return outOfRange;  // negative for an unsigned option, or beyond the type
                if (value < min || value > max)
                    return outOfRange;
                input = std::to_string(value);
                return std::string{};
            },
            description.str());
    }
}  // namespace errt::cli
