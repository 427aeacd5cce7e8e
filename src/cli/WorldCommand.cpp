// `errt world generate cave`, `errt world import` and `errt world info`: ground-truth worlds as OctoMap files.

#include "common/MessageText.h"
#include "CliError.h"
#include "Commands.h"
#include "IntegerOption.h"

#include <errt/Exception.h>
#include <errt/world/CaveGenerator.h>
#include <errt/world/CaveOptions.h>
#include <errt/world/MeshImporter.h>
#include <errt/world/World.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

using errt::detail::pointText;

namespace
{
    struct GenerateCaveArgs
    {
        std::string preset{"paper"};
        std::uint64_t seed{1};
        std::string out;
        std::vector<double> size;
        double resolution{0.0};
        int rooms{0};
        int nooks{0};
        CLI::Option *resolutionOption{nullptr};
        CLI::Option *roomsOption{nullptr};
        CLI::Option *nooksOption{nullptr};
    };

    struct InfoArgs
    {
        std::string file;
        bool json{false};
    };

    struct ImportArgs
    {
        std::string mesh;
        std::string out;
        double resolution{0.0};
        std::vector<double> start;
        double scale{1.0};
        int padding{1};
        std::uint64_t maxVoxels{errt::MeshImporter::Options().maxVoxels};
        bool json{false};
    };

    void generateCave(const GenerateCaveArgs &args)
    {
        errt::CaveOptions options = args.preset == "large" ? errt::CaveOptions::largeBenchmark(args.seed)
                                                           : errt::CaveOptions::paperCave(args.seed);
        if (!args.size.empty())
            options.size = Eigen::Vector3d(args.size[0], args.size[1], args.size[2]);
        if (args.resolutionOption->count() > 0)
            options.resolution = args.resolution;
        if (args.roomsOption->count() > 0)
            options.rooms = args.rooms;
        if (args.nooksOption->count() > 0)
            options.nooks = args.nooks;
        try
        {
            const errt::CaveGenerator generator(options);
            const errt::World world = generator.generate();
            world.save(args.out);
            const errt::VoxelCounts &c = world.counts();
            std::cout << "wrote " << args.out << ": " << world.description() << "; " << world.dims().x() << " x "
                      << world.dims().y() << " x " << world.dims().z() << " voxels, " << c.free << " free, "
                      << c.occupied << " occupied; start " << pointText(*world.start()) << std::endl;
        }
        catch (const errt::Exception &e)
        {
            throw errt::cli::CliError(e.what());
        }
    }

    // The summary `errt world info` prints; @p mesh adds what a mesh import read.
    void printWorld(const std::string &file, const errt::World &world, bool json,
                    const errt::MeshImporter::Report *mesh = nullptr)
    {
        // Report the file as it is: voxels unknown in it are counted as unknown (the world treats them as solid).
        const errt::VoxelCounts &c = world.counts();
        const std::uint64_t unknown = world.filledUnknownVoxels();
        const std::uint64_t occupied = c.occupied - unknown;
        const errt::Bounds &b = world.bounds();
        const Eigen::Vector3d size = b.size();
        if (json)
        {
            nlohmann::json j;
            j["file"] = file;
            j["description"] = world.description();
            j["bounds"] = {{"min", {b.min.x(), b.min.y(), b.min.z()}}, {"max", {b.max.x(), b.max.y(), b.max.z()}}};
            j["size"] = {size.x(), size.y(), size.z()};
            j["dims"] = {world.dims().x(), world.dims().y(), world.dims().z()};
            j["resolution"] = world.resolution();
            j["voxels"] = {{"total", c.total()}, {"free", c.free}, {"occupied", occupied}, {"unknown", unknown}};
            if (world.start())
                j["start"] = {world.start()->x(), world.start()->y(), world.start()->z()};
            else
                j["start"] = nullptr;
            if (mesh)
                j["mesh"] = {{"source", mesh->source},
                             {"meshes", mesh->meshes},
                             {"triangles", mesh->triangles},
                             {"degenerate_triangles", mesh->degenerateTriangles},
                             {"other_primitives", mesh->otherPrimitives},
                             {"surface_voxels", mesh->surfaceVoxels},
                             {"blocked_faces", mesh->blockedFaces},
                             {"reaches_border", mesh->reachesBorder}};
            std::cout << j.dump(2) << std::endl;
            return;
        }
        std::cout << "file:        " << file << "\n";
        if (!world.description().empty())
            std::cout << "description: " << world.description() << "\n";
        std::cout << "bounds:      [" << b.min.x() << ", " << b.max.x() << "] x [" << b.min.y() << ", " << b.max.y()
                  << "] x [" << b.min.z() << ", " << b.max.z() << "] m\n";
        std::cout << "size:        " << size.x() << " x " << size.y() << " x " << size.z() << " m, " << world.dims().x()
                  << " x " << world.dims().y() << " x " << world.dims().z() << " voxels\n";
        std::cout << "resolution:  " << world.resolution() << " m\n";
        std::cout << "voxels:      " << c.total() << " in bounds: " << c.free << " free, " << occupied << " occupied, "
                  << unknown << " unknown" << (unknown > 0 ? " (treated as solid)" : "") << "\n";
        std::cout << "start:       " << (world.start() ? pointText(*world.start()) : std::string("not recorded"))
                  << std::endl;
        if (mesh)
            std::cout << "mesh:        " << mesh->source << ": " << mesh->triangles << " triangles ("
                      << mesh->degenerateTriangles << " degenerate dropped), " << mesh->surfaceVoxels
                      << " surface voxels, free space "
                      << (mesh->reachesBorder ? "reaches the box border (open mesh or start outside it)"
                                              : "enclosed by the mesh")
                      << std::endl;
    }

    void info(const InfoArgs &args)
    {
        std::optional<errt::World> loaded;
        try
        {
            loaded.emplace(errt::World::load(args.file));
        }
        catch (const errt::Exception &e)
        {
            throw errt::cli::CliError(e.what());
        }
        printWorld(args.file, *loaded, args.json);
    }

    void importMesh(const ImportArgs &args)
    {
        errt::MeshImporter::Options options;
        options.resolution = args.resolution;
        options.scale = args.scale;
        options.padding = args.padding;
        options.maxVoxels = args.maxVoxels;
        if (!args.start.empty())
            options.start = Eigen::Vector3d(args.start[0], args.start[1], args.start[2]);
        errt::MeshImporter::Report report;
        std::optional<errt::World> imported;
        try
        {
            imported.emplace(errt::MeshImporter::import(args.mesh, options, &report));
            imported->save(args.out);
        }
        catch (const errt::Exception &e)
        {
            throw errt::cli::CliError(e.what());
        }
        if (!args.json)
            std::cout << "wrote " << args.out << "\n";
        printWorld(args.out, *imported, args.json, &report);
    }
}  // namespace

void errt::cli::registerWorldCommand(CLI::App &app)
{
    CLI::App *world =
        app.add_subcommand("world", "Generate, import and inspect ground-truth worlds (OctoMap .bt/.ot files)");
    world->require_subcommand(1);

    CLI::App *generate = world->add_subcommand("generate", "Generate a ground-truth world");
    generate->require_subcommand(1);
    auto caveArgs = std::make_shared<GenerateCaveArgs>();
    CLI::App *cave = generate->add_subcommand(
        "cave",
        "Procedural cave like the paper's evaluation environment: rooms, a larger void, narrow passages "
        "and hard-to-see nooks, all free space connected to the start (see docs/worlds.md)");
    // The counts' ranges are CaveOptions'; here only "an integer".
    const CLI::Validator anyInt =
        errt::cli::integerIn(std::numeric_limits<int>::min(), std::numeric_limits<int>::max(), false);
    cave->add_option("--seed", caveArgs->seed, "Random seed; the same seed gives the same file")
        ->transform(errt::cli::integerIn(std::uint64_t{0}, std::numeric_limits<std::uint64_t>::max(), false))
        ->capture_default_str();
    cave->add_option("--out", caveArgs->out, "Output file: .bt (OctoMap binary, opens in octovis) or .ot")->required();
    cave->add_option("--preset", caveArgs->preset,
                     "paper: 27 x 27 x 4 m at 1 m (the paper's cave); large: 100 x 100 x 20 m at 0.5 m")
        ->check(CLI::IsMember({"paper", "large"}))
        ->capture_default_str();
    cave->add_option("--size", caveArgs->size, "World box X Y Z in metres (multiples of the resolution)")->expected(3);
    caveArgs->resolutionOption = cave->add_option("--resolution", caveArgs->resolution, "Voxel edge in metres");
    caveArgs->roomsOption =
        cave->add_option("--rooms", caveArgs->rooms, "Number of rooms (default: the preset's)")->transform(anyInt);
    caveArgs->nooksOption =
        cave->add_option("--nooks", caveArgs->nooks, "Number of nooks (default: the preset's)")->transform(anyInt);
    cave->callback([caveArgs] { generateCave(*caveArgs); });

    auto infoArgs = std::make_shared<InfoArgs>();
    CLI::App *infoCmd = world->add_subcommand(
        "info", "Print a world file's bounds, resolution, voxel counts (free/occupied/unknown) and start");
    infoCmd->add_option("file", infoArgs->file, "World file (.bt or .ot)")->required();
    infoCmd->add_flag("--json", infoArgs->json, "Print machine-readable JSON");
    infoCmd->callback([infoArgs] { info(*infoArgs); });

    auto importArgs = std::make_shared<ImportArgs>();
    CLI::App *importCmd = world->add_subcommand(
        "import",
        "Voxelise a triangle mesh (.stl, .obj, .dae, .ply, ... as assimp reads them) into a world file: free space "
        "is what a flood fill from the start reaches without crossing the surface (see docs/worlds.md)");
    importCmd->add_option("mesh", importArgs->mesh, "Mesh file")->required();
    importCmd->add_option("--resolution", importArgs->resolution, "Voxel edge in metres")->required();
    importCmd
        ->add_option("--start", importArgs->start,
                     "Free point X Y Z (metres) to fill from (default: the largest region the mesh encloses)")
        ->expected(3);
    importCmd->add_option("--scale", importArgs->scale, "Factor from the file's units to metres, e.g. 0.001 for mm")
        ->capture_default_str();
    importCmd->add_option("--padding", importArgs->padding, "Voxels added around the mesh's bounding box")
        ->transform(anyInt)
        ->capture_default_str();
    importCmd
        ->add_option("--max-voxels", importArgs->maxVoxels,
                     "Largest grid the import may allocate (a world holds at most 2^26 voxels in any case)")
        ->transform(errt::cli::integerIn(std::uint64_t{1}, std::numeric_limits<std::uint64_t>::max(), false))
        ->capture_default_str();
    importCmd->add_option("--out", importArgs->out, "Output file: .bt (OctoMap binary, opens in octovis) or .ot")
        ->required();
    importCmd->add_flag("--json", importArgs->json, "Print the summary as JSON");
    importCmd->callback([importArgs] { importMesh(*importArgs); });
}
