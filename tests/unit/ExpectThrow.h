#pragma once

// Helper for tests: an errt::Exception whose message names what it should.

#include <errt/Exception.h>

#include <gtest/gtest.h>

#include <string>

namespace errt::test
{
    /** Expects @p f to throw an errt::Exception whose message contains @p word. */
    template <typename F>
    void expectThrowMentioning(F &&f, const std::string &word)
    {
        try
        {
            f();
            ADD_FAILURE() << "no exception; expected one mentioning '" << word << "'";
        }
        catch (const errt::Exception &e)
        {
            EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
        }
    }
}  // namespace errt::test
