#include "IpoptLinearSolver.h"

#include "FrontalLdlt.h"

#include <HSLLoader.h>

#include <algorithm>
#include <cstring>
#include <mutex>

// The MA27 calling convention (Fortran, 1-based indices), as Ipopt 3.11's Ma27TSolverInterface uses it:
//   MA27AD: analysis of (IRN, ICN); Ipopt keeps only IKEEP (3 N), NSTEPS and the sizes INFO(5) (reals, LA) and
//           INFO(6) (integers, LIW) it allocates for MA27BD.
//   MA27BD: factorisation of the values A(1..NZ); the factor goes to A and IW; INFO(15) = negative eigenvalues;
//           INFO(1) = -3 / -4 with INFO(2) = the size needed when LIW / LA is too small (Ipopt enlarges and calls
//           again), 3 when singular (INFO(2) = rank).
//   MA27CD: solve with the factor in A and IW; RHS is overwritten by the solution.
// Here IKEEP(1..N) is the elimination order (0-based variables), A(NZ+1..) the factor's reals and IW = [magic, NZ,
// number of reals, the factor's integers].

namespace
{
    using errt::detail::FrontalLdlt;
    using errt::detail::FrontalOrdering;

    constexpr int kMagic = 0x45525254;  // "ERRT"
    constexpr int kHeader = 3;

    FrontalLdlt &workspace()
    {
        thread_local FrontalLdlt ldlt;
        return ldlt;
    }

    void ma27id(ipfint *icntl, double *cntl)
    {
        std::fill(icntl, icntl + 30, 0);
        std::fill(cntl, cntl + 5, 0.0);
        cntl[0] = 0.1;  // pivot threshold u
        cntl[1] = 1.0;
    }

    void ma27ad(ipfint *n, ipfint *nz, const ipfint *irn, const ipfint *icn, ipfint * /*iw*/, ipfint * /*liw*/,
                ipfint *ikeep, ipfint * /*iw1*/, ipfint *nsteps, ipfint *iflag, ipfint * /*icntl*/, double * /*cntl*/,
                ipfint *info, double *ops)
    {
        std::fill(info, info + 20, 0);
        *iflag = 0;
        FrontalOrdering ordering;
        if (*n < 1 || *nz < 0 || !errt::detail::frontalOrdering(*n, *nz, irn, icn, 1, ordering))
        {
            info[0] = -1;
            *iflag = -1;
            return;
        }
        std::copy(ordering.order.begin(), ordering.order.end(), ikeep);
        std::fill(ikeep + *n, ikeep + 3 * *n, 0);
        // Without delayed pivots: one real per pivot and per factor entry, and about as many integers; a margin
        // for delays (2x2 pivots store two reals per entry).
        const double entries = static_cast<double>(ordering.factorEntries);
        info[4] = static_cast<ipfint>(std::min(2e9, *nz + 1.5 * entries + 4.0 * *n + 64));      // reals (LA)
        info[5] = static_cast<ipfint>(std::min(2e9, kHeader + 1.2 * entries + 6.0 * *n + 64));  // integers (LIW)
        info[6] = static_cast<ipfint>(ordering.maxFront);
        *nsteps = 1;
        *ops = ordering.operations;
    }

    void ma27bd(ipfint *n, ipfint *nz, const ipfint *irn, const ipfint *icn, double *a, ipfint *la, ipfint *iw,
                ipfint *liw, ipfint *ikeep, ipfint * /*nsteps*/, ipfint *maxfrt, ipfint * /*iw1*/, ipfint * /*icntl*/,
                double *cntl, ipfint *info)
    {
        std::fill(info, info + 20, 0);
        FrontalLdlt &ldlt = workspace();
        const FrontalLdlt::Status status = ldlt.factorize(*n, *nz, irn, icn, a, 1, ikeep, cntl[0]);
        if (status == FrontalLdlt::Status::Invalid)
        {
            info[0] = -1;
            return;
        }
        const long reals = static_cast<long>(ldlt.reals().size());
        const long ints = static_cast<long>(ldlt.integers().size());
        if (kHeader + ints > *liw)
        {
            info[0] = -3;
            info[1] = static_cast<ipfint>(kHeader + ints);
            return;
        }
        if (*nz + reals > *la)
        {
            info[0] = -4;
            info[1] = static_cast<ipfint>(*nz + reals);
            return;
        }
        iw[0] = kMagic;
        iw[1] = *nz;
        iw[2] = static_cast<ipfint>(reals);
        std::memcpy(iw + kHeader, ldlt.integers().data(), sizeof(int) * static_cast<std::size_t>(ints));
        std::memcpy(a + *nz, ldlt.reals().data(), sizeof(double) * static_cast<std::size_t>(reals));
        *maxfrt = std::max<ipfint>(1, static_cast<ipfint>(ldlt.maxFront()));
        info[8] = static_cast<ipfint>(reals);
        info[9] = static_cast<ipfint>(ints);
        info[14] = ldlt.negativeEigenvalues();
        if (status == FrontalLdlt::Status::Singular)
        {
            info[0] = 3;
            info[1] = ldlt.rank();
        }
    }

    void ma27cd(ipfint * /*n*/, double *a, ipfint * /*la*/, ipfint *iw, ipfint * /*liw*/, double * /*w*/,
                ipfint * /*maxfrt*/, double *rhs, ipfint * /*iw1*/, ipfint * /*nsteps*/, ipfint * /*icntl*/,
                double * /*cntl*/)
    {
        if (iw[0] != kMagic)
            return;  // no factor (Ipopt only solves after a successful factorisation)
        FrontalLdlt::solveStored(iw + kHeader, a + iw[1], rhs);
    }
}  // namespace

bool errt::detail::registerFrontalSolverWithIpopt()
{
    static std::once_flag once;
    std::call_once(once, [] { LSL_setMA27(&ma27ad, &ma27bd, &ma27cd, &ma27id); });
    return LSL_isMA27available() != 0;
}
