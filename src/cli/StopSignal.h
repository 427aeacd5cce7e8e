#pragma once

#include <csignal>

namespace errt::cli
{
    /**
     * @brief While it lives, SIGINT (Ctrl-C) and SIGTERM do not end the process: the first one is recorded, so that
     * a long command can stop at its next check and write what it has. The next SIGINT or SIGTERM, of either kind,
     * ends the process as usual (the handler sets both back to their default). A signal that was ignored before
     * (as SIGINT is for a script's background job) stays ignored. The destructor restores the previous handlers.
     *
     * A signal handler has no context to write to: the record is one process-wide flag, so at most one StopSignal
     * may live at a time (a second one throws std::logic_error).
     */
    class StopSignal
    {
    public:
        StopSignal();
        ~StopSignal();
        StopSignal(const StopSignal &) = delete;
        StopSignal &operator=(const StopSignal &) = delete;

        /** @brief True once SIGINT or SIGTERM arrived. */
        bool received() const;
        /** @brief The first signal that arrived (SIGINT or SIGTERM), 0 before. */
        int signal() const;
        /** @brief "SIGINT", "SIGTERM", or "" before a signal arrived. */
        const char *name() const;
        /** @brief "SIGINT" or "SIGTERM" for those signals, "" for any other. */
        static const char *signalName(int signal);

    private:
        struct sigaction previousInt_
        {
        };
        struct sigaction previousTerm_
        {
        };
    };
}  // namespace errt::cli
