#pragma once

#include <stdexcept>
#include <string>

namespace errt::cli
{
    /**
     * @brief A user error on the command line: printed as one line on stderr, exit code 2 (or @p exitStatus). A
     * command stopped by a signal after it wrote what it had throws stoppedBy(): main() then prints the line and
     * ends the process by that signal, as a shell expects of an interrupted command (a script's loop stops too).
     */
    class CliError : public std::runtime_error
    {
    public:
        explicit CliError(const std::string &what, int exitStatus = 2)
            : std::runtime_error(what), exitStatus_(exitStatus)
        {
        }
        /** @brief The error of a command that @p signal stopped: exit status 128 + signal, and the signal raised. */
        static CliError stoppedBy(int signal, const std::string &what)
        {
            CliError e(what, 128 + signal);
            e.signal_ = signal;
            return e;
        }
        /** @brief The process's exit status for this error. */
        int exitStatus() const { return exitStatus_; }
        /** @brief The signal main() raises after printing (0: none). */
        int signal() const { return signal_; }

    private:
        int exitStatus_;
        int signal_{0};
    };

    /** @brief Throw CliError(@p message) unless @p condition holds. */
    void require(bool condition, const std::string &message);
}  // namespace errt::cli
