#pragma once

#include <errt/Exception.h>

#include <string>

namespace errt
{
    /**
     * @brief Thrown by NmpcSolver for an entry of NmpcOptions::ipoptOptions that it cannot apply: an option Ipopt
     * does not know, a value Ipopt refuses, or an option NmpcSolver sets itself.
     *
     * The caller that read the options from a file can name the file and the line of option().
     */
    class IpoptOptionError : public Exception
    {
    public:
        /** @brief The error @p what about the Ipopt option @p option. */
        IpoptOptionError(const std::string &option, const std::string &what) : Exception(what), option_(option) {}

        /** @brief The name of the option, as given in NmpcOptions::ipoptOptions. */
        const std::string &option() const { return option_; }

    private:
        std::string option_;
    };
}  // namespace errt
