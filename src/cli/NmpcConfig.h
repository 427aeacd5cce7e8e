#pragma once

#include <errt/nmpc/NmpcOptions.h>
#include <errt/nmpc/UavModel.h>

#include <map>
#include <string>

namespace YAML
{
    class Node;
}

namespace errt::cli
{
    /** @brief NMPC settings read from YAML: the problem and solver options and the UAV model's constants. */
    struct NmpcConfig
    {
        /** @brief Problem and solver options. */
        NmpcOptions options;
        /** @brief UAV model constants. */
        UavModel::Parameters model;
        /**
         * @brief Where each entry of options.ipoptOptions was given ("FILE:LINE: key 'solver.ipopt.NAME'"), to name
         *        it when Ipopt refuses it (IpoptOptionError).
         */
        std::map<std::string, std::string> ipoptOptionWhere;
    };

    /**
     * @brief Read an NMPC configuration from the map @p node; @p source names it in messages (a file name, or
     *        "FILE: nmpc" for a section).
     *
     * Keys: n_p, Ts, Q_x (8 numbers), Q_u, Q_du, u_ref, u_prev, u_min, u_max (3 each), the model constants g,
     * A (3), tau_phi, tau_theta, K_phi, K_theta, and a `solver` map (tolerance, acceptable_tolerance,
     * constraint_tolerance, max_iterations, hessian, formulation, initial_guess, initial_barrier,
     * warm_start_barrier, warm_start_multipliers, mu_strategy, print_level, ipopt). Missing keys keep their
     * defaults. Throws CliError naming the key (and its line) for an unknown key, a malformed value or a value
     * out of bounds.
     */
    NmpcConfig parseNmpcConfig(const YAML::Node &node, const std::string &source);

    /** @brief Load and parse the YAML file @p path (see parseNmpcConfig()); throws CliError. */
    NmpcConfig loadNmpcConfig(const std::string &path);
}  // namespace errt::cli
