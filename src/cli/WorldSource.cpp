#include "WorldSource.h"

#include "CliError.h"

#include <errt/Exception.h>
#include <errt/world/CaveGenerator.h>
#include <errt/world/CaveOptions.h>
#include <errt/world/MeshImporter.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

namespace
{
    std::string extension(const std::string &path)
    {
        std::string ext = std::filesystem::path(path).extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
        return ext;
    }
}  // namespace

errt::World errt::cli::loadWorld(const std::string &source, double resolution,
                                 const std::optional<Eigen::Vector3d> &start, const std::string &flag)
{
    try
    {
        if (source == "cave")
        {
            CaveOptions options = CaveOptions::paperCave(1);
            if (resolution > 0.0)
                options.resolution = resolution;
            return CaveGenerator(options).generate();
        }
        const std::string ext = extension(source);
        if (ext == ".bt" || ext == ".ot")
        {
            World world = World::load(source);
            if (resolution > 0.0 && std::abs(resolution - world.resolution()) > 1e-9 * resolution)
                world = world.pooled(resolution);
            return world;
        }
        if (ext == ".stl" || ext == ".obj" || ext == ".dae" || ext == ".ply")
        {
            MeshImporter::Options options;
            options.resolution = resolution > 0.0 ? resolution : 1.0;
            options.start = start;
            return MeshImporter::import(source, options);
        }
        throw CliError(flag + " '" + source +
                       "': expected 'cave', an OctoMap file (.bt, .ot) or a mesh (.stl, .obj, .dae, .ply)");
    }
    catch (const errt::Exception &e)
    {
        throw CliError(e.what());
    }
}
