#include "StopSignal.h"

#include <atomic>
#include <stdexcept>
#include <utility>

namespace
{
    // The one place a handler can write to (see StopSignal): 0, or the first signal that arrived. Lock-free, so
    // the handler may touch it on any thread (the NMPC's helper threads receive signals too).
    std::atomic<int> receivedSignal{0};
    static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");
    // A StopSignal lives (handlers installed); only touched by the thread that makes and destroys it.
    bool installed = false;

    extern "C" void recordSignal(int signal)
    {
        int none = 0;
        receivedSignal.compare_exchange_strong(none, signal);  // the first one is kept
        // The next SIGINT or SIGTERM, of either kind, ends the process (signal() is async-signal-safe).
        std::signal(SIGINT, SIG_DFL);
        std::signal(SIGTERM, SIG_DFL);
    }
}  // namespace

errt::cli::StopSignal::StopSignal()
{
    if (installed)
        throw std::logic_error("StopSignal: one is already installed");
    receivedSignal = 0;
    struct sigaction action
    {
    };
    action.sa_handler = recordSignal;
    sigemptyset(&action.sa_mask);
    sigaddset(&action.sa_mask, SIGINT);  // neither interrupts the handler of the other
    sigaddset(&action.sa_mask, SIGTERM);
    action.sa_flags = SA_RESTART;
    for (const auto &[number, previous] :
         {std::make_pair(SIGINT, &previousInt_), std::make_pair(SIGTERM, &previousTerm_)})
    {
        sigaction(number, nullptr, previous);
        // A signal ignored when the process started (e.g. SIGINT of a background job of a script) stays ignored.
        if (previous->sa_handler != SIG_IGN)
            sigaction(number, &action, nullptr);
    }
    installed = true;
}

errt::cli::StopSignal::~StopSignal()
{
    sigaction(SIGINT, &previousInt_, nullptr);
    sigaction(SIGTERM, &previousTerm_, nullptr);
    installed = false;
}

bool errt::cli::StopSignal::received() const
{
    return receivedSignal != 0;
}

int errt::cli::StopSignal::signal() const
{
    return receivedSignal;
}

const char *errt::cli::StopSignal::name() const
{
    return signalName(receivedSignal);
}

const char *errt::cli::StopSignal::signalName(int signal)
{
    switch (signal)
    {
        case SIGINT:
            return "SIGINT";
        case SIGTERM:
            return "SIGTERM";
        default:
            return "";
    }
}
