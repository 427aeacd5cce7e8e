#pragma once
// Internal: the sliding-window OR of the visibility and discovery grids (defined in SensorVisibility.cpp).

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace errt::detail
{
    /**
     * Sliding-window OR along @p axis of a dense x-fastest array of dimensions @p dims:
     * out[i] = any(in[i + lo .. i + hi]) (clipped to the line).
     */
    void windowAny(const std::vector<std::uint8_t> &in, std::vector<std::uint8_t> &out, const Eigen::Vector3i &dims,
                   int axis, int lo, int hi);
}  // namespace errt::detail
