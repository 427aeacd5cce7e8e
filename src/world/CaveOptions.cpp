#include <errt/world/CaveOptions.h>

#include "common/MessageText.h"

#include <errt/Exception.h>
#include <errt/world/World.h>

#include <cmath>
#include <sstream>

using errt::detail::numberText;

errt::CaveOptions errt::CaveOptions::paperCave(std::uint64_t seed)
{
    CaveOptions o;
    o.seed = seed;
    return o;
}

errt::CaveOptions errt::CaveOptions::largeBenchmark(std::uint64_t seed)
{
    CaveOptions o;
    o.size = Eigen::Vector3d(100.0, 100.0, 20.0);
    o.resolution = 0.5;
    o.seed = seed;
    o.rooms = 40;
    o.roomSizeMin = 5.0;
    o.roomSizeMax = 14.0;
    o.roomHeightMin = 3.0;
    o.roomHeightMax = 8.0;
    o.voids = 3;
    o.voidSize = 24.0;
    o.voidHeight = 12.0;
    o.voidPillars = 4;
    o.nooks = 40;
    o.nookSize = 1.0;
    o.passageWidthMin = 1.0;
    o.passageWidthMax = 2.5;
    o.passageHeightMin = 1.0;
    o.passageHeightMax = 2.5;
    o.extraPassages = 12;
    return o;
}

bool errt::CaveOptions::isValid(std::string *error) const
{
    std::string e;
    auto fail = [&](const std::string &m) {
        if (e.empty())
            e = "CaveOptions: " + m;
    };
    auto positive = [&](const char *name, double v) {
        if (!(v > 0.0) || !std::isfinite(v))
            fail(std::string(name) + " = " + numberText(v) + " must be positive and finite");
    };
    auto ordered = [&](const char *lo, double a, const char *hi, double b) {
        if (!(b >= a))
            fail(std::string(hi) + " = " + numberText(b) + " must be >= " + lo + " = " + numberText(a));
    };
    auto count = [&](const char *name, int v, int lo, int hi) {
        if (v < lo || v > hi)
            fail(std::string(name) + " = " + std::to_string(v) + " must lie in [" + std::to_string(lo) + ", " +
                 std::to_string(hi) + "]");
    };

    positive("resolution", resolution);
    for (int a = 0; a < 3 && e.empty(); ++a)
    {
        const char *axis = a == 0 ? "size.x" : (a == 1 ? "size.y" : "size.z");
        positive(axis, size[a]);
        if (!e.empty())
            break;
        const double n = size[a] / resolution;
        if (std::abs(n - std::round(n)) > 1e-6 * std::max(1.0, n))
            fail(std::string(axis) + " = " + numberText(size[a]) +
                 " m must be a multiple of resolution = " + numberText(resolution));
        else if (std::round(n) < (a < 2 ? 5.0 : 1.0))
            fail(std::string(axis) + " = " + numberText(size[a]) + " m must be at least " + (a < 2 ? "5" : "1") +
                 " voxels of " + numberText(resolution) + " m");
        else if (std::round(n) > 32768.0)
            fail(std::string(axis) + " = " + numberText(size[a]) + " m exceeds OctoMap's 32768 voxels of " +
                 numberText(resolution) + " m");
    }
    if (e.empty())
    {
        // The world the cave becomes must fit World's limit; checked here, before any grid is allocated.
        double voxels = 1.0;
        for (int a = 0; a < 3; ++a)
            voxels *= std::round(size[a] / resolution);
        if (voxels > static_cast<double>(World::kMaxVoxels))
            fail("size " + numberText(size.x()) + " x " + numberText(size.y()) + " x " + numberText(size.z()) +
                 " m at resolution " + numberText(resolution) + " m is " +
                 std::to_string(static_cast<std::uint64_t>(voxels)) + " voxels, more than the " +
                 std::to_string(World::kMaxVoxels) + " a world may hold");
    }
    count("rooms", rooms, 1, 100000);
    count("voids", voids, 0, 100000);
    count("voidPillars", voidPillars, 0, 100000);
    count("nooks", nooks, 0, 100000);
    count("extraPassages", extraPassages, 0, 100000);
    positive("roomSizeMin", roomSizeMin);
    positive("roomSizeMax", roomSizeMax);
    ordered("roomSizeMin", roomSizeMin, "roomSizeMax", roomSizeMax);
    positive("roomHeightMin", roomHeightMin);
    positive("roomHeightMax", roomHeightMax);
    ordered("roomHeightMin", roomHeightMin, "roomHeightMax", roomHeightMax);
    if (e.empty() && roomHeightMin > size.z() + 1e-9)
        fail("roomHeightMin = " + numberText(roomHeightMin) + " m exceeds size.z = " + numberText(size.z()) + " m");
    if (voids > 0)
    {
        positive("voidSize", voidSize);
        positive("voidHeight", voidHeight);
        if (e.empty() && !(voidSize > roomSizeMax))
            fail("voidSize = " + numberText(voidSize) + " m must exceed roomSizeMax = " + numberText(roomSizeMax) +
                 " m (a void is larger than any room)");
    }
    positive("nookSize", nookSize);
    positive("wallThickness", wallThickness);
    if (!(robotRadius >= 0.0) || !std::isfinite(robotRadius))
        fail("robotRadius = " + numberText(robotRadius) + " must be finite and >= 0");
    positive("passageWidthMin", passageWidthMin);
    positive("passageWidthMax", passageWidthMax);
    ordered("passageWidthMin", passageWidthMin, "passageWidthMax", passageWidthMax);
    positive("passageHeightMin", passageHeightMin);
    positive("passageHeightMax", passageHeightMax);
    ordered("passageHeightMin", passageHeightMin, "passageHeightMax", passageHeightMax);
    if (e.empty() && passageWidthMin < 2.0 * robotRadius)
        fail("passageWidthMin = " + numberText(passageWidthMin) + " m is below 2 * robotRadius = " +
             numberText(2.0 * robotRadius) + " m (the robot must fit through every passage)");
    if (e.empty() && passageHeightMin < 2.0 * robotRadius)
        fail("passageHeightMin = " + numberText(passageHeightMin) + " m is below 2 * robotRadius = " +
             numberText(2.0 * robotRadius) + " m (the robot must fit through every passage)");
    if (e.empty() && passageWidthMax > roomSizeMin)
        fail("passageWidthMax = " + numberText(passageWidthMax) +
             " m must not exceed roomSizeMin = " + numberText(roomSizeMin) + " m");
    if (e.empty() && passageHeightMax > roomHeightMin)
        fail("passageHeightMax = " + numberText(passageHeightMax) +
             " m must not exceed roomHeightMin = " + numberText(roomHeightMin) + " m");
    if (e.empty() && (!(startHeight >= 0.0) || !(startHeight < size.z())))
        fail("startHeight = " + numberText(startHeight) + " m must lie in [0, size.z = " + numberText(size.z()) + ")");

    if (error)
        *error = e;
    return e.empty();
}

void errt::CaveOptions::validate() const
{
    std::string error;
    if (!isValid(&error))
        throw Exception(error);
}
