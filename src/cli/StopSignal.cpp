#include "StopSignal.h"

#include <atomic>
#include <stdexcept>
#include <tuple>

namespace
{
    // The one place a handler can write to (see StopSignal): 0, or the first signal that arrived. Lock-free, so
    // the handler may touch it on any thread (the NMPC's helper threads receive signals too).
    std::atomic<int> receivedSignal{0};
    static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");
    // The signals whose handler is ours (kIntBit, kTermBit): the handler resets those only, so that a signal that
    // was ignored stays ignored.
    constexpr int kIntBit = 1, kTermBit = 2;
    std::atomic<int> handled{0};
    // A StopSignal lives (handlers installed); only touched by the thread that makes and destroys it.
    bool installed = false;

    extern "C" void recordSignal(int signal)
    {
        int none = 0;
        receivedSignal.compare_exchange_strong(none, signal);  // the first one is kept
        // The next SIGINT or SIGTERM that we handle, of either kind, ends the process (sigaction is
        // async-signal-safe).
        struct sigaction fallback
        {
        };
        fallback.sa_handler = SIG_DFL;
        sigemptyset(&fallback.sa_mask);
        const int ours = handled.load();
        if ((ours & kIntBit) != 0)
            sigaction(SIGINT, &fallback, nullptr);
        if ((ours & kTermBit) != 0)
            sigaction(SIGTERM, &fallback, nullptr);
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
    const std::tuple<int, struct sigaction *, int> signals[] = {{SIGINT, &previousInt_, kIntBit},
                                                                {SIGTERM, &previousTerm_, kTermBit}};
    int ours = 0;
    for (const auto &[number, previous, bit] : signals)
    {
        sigaction(number, nullptr, previous);
        // A signal ignored when the process started (e.g. SIGINT of a background job of a script) stays ignored.
        if (previous->sa_handler != SIG_IGN)
            ours |= bit;
    }
    handled = ours;  // before the handlers: the first signal resets exactly these
    for (const auto &[number, previous, bit] : signals)
        if ((ours & bit) != 0)
            sigaction(number, &action, nullptr);
    installed = true;
}

errt::cli::StopSignal::~StopSignal()
{
    handled = 0;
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
