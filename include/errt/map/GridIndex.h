#pragma once

namespace errt
{
    /**
     * @brief Largest voxel coordinate, in voxels from a grid's origin, that grid arithmetic represents (2^29).
     *
     * Points farther out are farther than any grid reaches (a grid has at most 2^28 voxels): their voxel
     * coordinates saturate at this value, which keeps sums of coordinates and offsets inside an int.
     */
    constexpr int kGridIndexLimit = 1 << 29;

    /** @brief floor(@p u) as a voxel coordinate, saturated to [-kGridIndexLimit, kGridIndexLimit]; NaN gives
     * -kGridIndexLimit. */
    inline int gridFloor(double u)
    {
        constexpr double lim = kGridIndexLimit;
        u = u > -lim ? u : -lim;  // NaN too
        u = u < lim ? u : lim;
        const int i = static_cast<int>(u);  // truncates toward zero
        return i - (u < i ? 1 : 0);
    }

    /** @brief ceil(@p u) as a voxel coordinate, saturated as gridFloor() is; NaN gives kGridIndexLimit. */
    inline int gridCeil(double u)
    {
        return -gridFloor(-u);
    }
}  // namespace errt
