#pragma once

#include <errt/world/CaveLayout.h>
#include <errt/world/CaveOptions.h>
#include <errt/world/VoxelGrid.h>
#include <errt/world/World.h>

namespace errt
{
    /**
     * @brief Procedural cave worlds like the paper's evaluation environment (Section IV): rooms, larger voids,
     * narrow passages and small hard-to-see nooks, all free space 6-connected to a documented start.
     *
     * The world box is [0, size]; every voxel inside is free or occupied. The layout is drawn from a
     * std::mt19937_64 seeded with CaveOptions::seed through portable integer arithmetic, so the same options
     * give a bit-identical world on every platform. See docs/worlds.md for the layout rules.
     */
    class CaveGenerator
    {
    public:
        /** @brief A generator for @p options. @throws errt::Exception when the options are invalid. */
        explicit CaveGenerator(const CaveOptions &options);

        /** @brief The options. */
        const CaveOptions &options() const { return options_; }

        /**
         * @brief Generate the cave as a dense grid (free/occupied) and optionally its @p layout.
         * @throws errt::Exception when the rooms, voids or nooks asked for do not fit in the box.
         */
        VoxelGrid generateGrid(CaveLayout *layout = nullptr) const;

        /** @brief Generate the cave world (with its start and a description naming the seed). */
        World generate(CaveLayout *layout = nullptr) const;

        /** @brief One-line description of the options, e.g. "cave seed=1 size=27x27x4 resolution=1 ...". */
        std::string describe() const;

    private:
        CaveOptions options_;
    };
}  // namespace errt
