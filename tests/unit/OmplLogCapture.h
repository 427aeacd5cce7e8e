#pragma once

// Helper for tests: OMPL's warnings and errors, collected while an OmplLogCapture is alive.

#include <ompl/util/Console.h>

#include <string>

namespace errt::test
{
    /** Routes OMPL's console output to itself while alive and keeps the warnings and errors, one per line. */
    class OmplLogCapture : public ompl::msg::OutputHandler
    {
    public:
        OmplLogCapture() : previous_(ompl::msg::getOutputHandler()) { ompl::msg::useOutputHandler(this); }
        ~OmplLogCapture() override { ompl::msg::useOutputHandler(previous_); }
        OmplLogCapture(const OmplLogCapture &) = delete;
        OmplLogCapture &operator=(const OmplLogCapture &) = delete;

        void log(const std::string &text, ompl::msg::LogLevel level, const char *, int) override
        {
            if (level >= ompl::msg::LOG_WARN)
                text_ += text + "\n";
        }

        /** @brief The warnings and errors so far. */
        const std::string &text() const { return text_; }

    private:
        ompl::msg::OutputHandler *previous_;
        std::string text_;
    };
}  // namespace errt::test
