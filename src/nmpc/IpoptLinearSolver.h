#pragma once

namespace errt::detail
{
    /**
     * @brief Make FrontalLdlt available to Ipopt as its linear solver "ma27" (once per process, thread-safe).
     *
     * Ipopt 3.11 built with its linear-solver loader (Debian's) takes MA27's four Fortran entry points through
     * LSL_setMA27(); this registers reentrant C++ implementations of them that keep every factor in the arrays Ipopt
     * passes (IKEEP holds the elimination order, A and IW the factor). Ipopt's algorithm is unchanged: only the
     * factorisation of its KKT systems, with the inertia it needs, is done by FrontalLdlt instead of MUMPS.
     * Afterwards, `linear_solver ma27` in any IpoptApplication of the process uses FrontalLdlt (a real HSL MA27 in
     * libhsl.so is then not loaded). Returns false if Ipopt was built without the loader.
     */
    bool registerFrontalSolverWithIpopt();
}  // namespace errt::detail
