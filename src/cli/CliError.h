#pragma once

#include <stdexcept>
#include <string>

namespace errt::cli
{
    /**
     * @brief A user error on the command line: printed as one line on stderr, exit code 2 (or @p exitStatus, e.g.
     * 130 for a command stopped by SIGINT after it wrote what it had).
     */
    class CliError : public std::runtime_error
    {
    public:
        explicit CliError(const std::string &what, int exitStatus = 2)
            : std::runtime_error(what), exitStatus_(exitStatus)
        {
        }
        /** @brief The process's exit status for this error. */
        int exitStatus() const { return exitStatus_; }

    private:
        int exitStatus_;
    };

    /** @brief Throw CliError(@p message) unless @p condition holds. */
    void require(bool condition, const std::string &message);
}  // namespace errt::cli
