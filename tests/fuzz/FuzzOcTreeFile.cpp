// libFuzzer target: the validated OctoMap reader (.bt / .ot) and World::load on what it accepts.
// Every errt::Exception is an expected rejection; anything else (a crash, a leak, UB, another exception) is a
// finding.

#include "FuzzCommon.h"

#include "world/OcTreeFile.h"

#include <errt/Exception.h>
#include <errt/world/World.h>

#include <octomap/OcTree.h>

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
    errt::fuzz::quietOmpl();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string bytes(reinterpret_cast<const char *>(data), size);
    // The first line decides the format, so one input exercises the .bt or the .ot path.
    try
    {
        const auto contents = errt::detail::parseOcTreeFile(bytes, "fuzz.bt");
        if (!contents.tree || contents.tree->size() < 2)
            __builtin_trap();  // documented: never null, never empty
    }
    catch (const errt::Exception &)
    {
        return 0;
    }
    // Accepted: the whole World::load path (bounds, unknown filling) on the same bytes.
    static const errt::fuzz::TempFile file(".bt");
    if (!file.write(data, size))
        return 0;
    try
    {
        const errt::World world = errt::World::load(file.path());
        (void)world.bounds();
    }
    catch (const errt::Exception &)
    {
    }
    return 0;
}
