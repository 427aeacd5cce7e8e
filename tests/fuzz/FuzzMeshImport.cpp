// libFuzzer target: errt::MeshImporter. The first byte chooses what the rest is: an .stl, .obj or .ply file read
// through assimp (import()), or raw little-endian floats, nine per triangle, voxelised by fromTriangles(). The grid
// is capped (Options::maxVoxels) so that each run stays fast. errt::Exception is an expected rejection; anything
// else is a finding, as is a world whose report does not add up.

#include "FuzzCommon.h"

#include <errt/Exception.h>
#include <errt/world/MeshImporter.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace
{
    void check(const errt::MeshImporter::Report &report)
    {
        const std::uint64_t cells = static_cast<std::uint64_t>(report.dims.x()) * report.dims.y() * report.dims.z();
        if (report.freeVoxels == 0 || report.freeVoxels + report.occupiedVoxels != cells ||
            report.degenerateTriangles > report.triangles)
            __builtin_trap();
    }
}  // namespace

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
    errt::fuzz::quietOmpl();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size < 2)
        return 0;
    static const char *const kExtensions[] = {".stl", ".obj", ".ply"};
    static const double kResolutions[] = {0.25, 0.5, 1.0, 2.0};
    const unsigned mode = data[0] % 4u;
    errt::MeshImporter::Options options;
    options.resolution = kResolutions[(data[0] >> 2) % 4u];
    options.padding = (data[0] >> 4) % 3;
    options.maxVoxels = 20'000;
    errt::MeshImporter::Report report;
    try
    {
        if (mode < 3)
        {
            static const errt::fuzz::TempFile files[3] = {errt::fuzz::TempFile(kExtensions[0]),
                                                          errt::fuzz::TempFile(kExtensions[1]),
                                                          errt::fuzz::TempFile(kExtensions[2])};
            if (!files[mode].write(data + 1, size - 1))
                return 0;
            errt::MeshImporter::import(files[mode].path(), options, &report);
        }
        else
        {
            std::vector<errt::MeshImporter::Triangle> triangles;
            const std::size_t n = (size - 1) / (9 * sizeof(float));
            for (std::size_t t = 0; t < n; ++t)
            {
                errt::MeshImporter::Triangle tri;
                for (int v = 0; v < 3; ++v)
                    for (int a = 0; a < 3; ++a)
                    {
                        float f;
                        std::memcpy(&f, data + 1 + (t * 9 + v * 3 + a) * sizeof(float), sizeof(float));
                        tri[v][a] = f;
                    }
                triangles.push_back(tri);
            }
            errt::MeshImporter::fromTriangles(triangles, options, "fuzz", &report);
        }
    }
    catch (const errt::Exception &)
    {
        return 0;
    }
    check(report);
    return 0;
}
