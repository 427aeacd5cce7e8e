#include "StopSignal.h"

#include <stdexcept>
#include <utility>

namespace
{
    // The one place a handler can write to (see StopSignal): 0, or the signal that arrived.
    volatile std::sig_atomic_t receivedSignal = 0;
    // A StopSignal lives (handlers installed); only touched by the main thread.
    bool installed = false;

    extern "C" void recordSignal(int signal)
    {
        receivedSignal = signal;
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
    action.sa_flags = SA_RESETHAND | SA_RESTART;  // a second signal takes the default action: the process ends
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
    switch (receivedSignal)
    {
        case SIGINT:
            return "SIGINT";
        case SIGTERM:
            return "SIGTERM";
        default:
            return "";
    }
}

int errt::cli::StopSignal::exitStatus() const
{
    return 128 + receivedSignal;
}
