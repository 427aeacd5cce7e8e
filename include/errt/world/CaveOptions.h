#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <string>

namespace errt
{
    /**
     * @brief Parameters of the procedural cave (CaveGenerator). Lengths in metres; they are rounded to whole
     * voxels of @c resolution (at least one voxel).
     *
     * The defaults are the paper's evaluation environment (paperCave()): 27 x 27 x 4 m at 1 m with five
     * rooms, one larger void, six nooks and narrow passages. See docs/worlds.md for the layout rules.
     */
    struct CaveOptions
    {
        Eigen::Vector3d size{27.0, 27.0, 4.0};  ///< world box [0, size]; each edge a multiple of resolution
        double resolution{1.0};                 ///< voxel edge (m), > 0
        std::uint64_t seed{1};                  ///< random seed: same options and seed, same world

        int rooms{5};               ///< number of rooms (>= 1); room 0 holds the start
        double roomSizeMin{4.0};    ///< smallest horizontal room edge (m)
        double roomSizeMax{7.0};    ///< largest horizontal room edge (m)
        double roomHeightMin{2.0};  ///< lowest room (m)
        double roomHeightMax{4.0};  ///< tallest room (m)

        int voids{1};            ///< number of large voids (>= 0)
        double voidSize{10.0};   ///< horizontal edge of a void (m), > roomSizeMax
        double voidHeight{4.0};  ///< height of a void (m)
        int voidPillars{2};      ///< rock pillars inside each void (>= 0)

        int nooks{6};          ///< number of small pockets high up in room walls (>= 0)
        double nookSize{1.0};  ///< edge of a nook block (m)

        double passageWidthMin{1.0};   ///< narrowest passage (m), >= 2 * robotRadius
        double passageWidthMax{2.0};   ///< widest passage (m)
        double passageHeightMin{1.0};  ///< lowest passage (m), >= 2 * robotRadius
        double passageHeightMax{2.0};  ///< highest passage (m)
        int extraPassages{2};          ///< passages added to the spanning tree of rooms, forming loops (>= 0)

        double wallThickness{1.0};  ///< least rock between two rooms or voids (m)
        double startHeight{1.5};    ///< height of the start above the floor of room 0 (m)
        double robotRadius{0.4};    ///< radius the start's clearance and the passages are sized for (m)

        /** @brief The paper's evaluation cave (Section IV): 27 x 27 x 4 m at 1 m. */
        static CaveOptions paperCave(std::uint64_t seed = 1);
        /** @brief A large benchmark cave: 100 x 100 x 20 m at 0.5 m, more and larger rooms on several levels. */
        static CaveOptions largeBenchmark(std::uint64_t seed = 1);

        /**
         * @brief True when the options are consistent and the cave fits a World (at most World::kMaxVoxels voxels);
         * otherwise false with a message naming the option and the bound it breaks in @p error (if not null).
         */
        bool isValid(std::string *error = nullptr) const;
        /** @brief Throw errt::Exception with isValid()'s message unless the options are valid. */
        void validate() const;
    };
}  // namespace errt
