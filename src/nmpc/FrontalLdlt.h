#pragma once

#include <cstddef>
#include <vector>

namespace errt::detail
{
    /**
     * @brief Elimination order for FrontalLdlt: reverse Cuthill-McKee from a pseudo-peripheral vertex, per connected
     *        component, with the symbolic front statistics of that order (no delayed pivots).
     */
    struct FrontalOrdering
    {
        /** order[k] = the variable eliminated at step k (0-based). */
        std::vector<int> order;
        /** Largest front (dense frontal matrix dimension) without delayed pivots. */
        std::size_t maxFront{0};
        /** Off-diagonal factor entries without delayed pivots. */
        std::size_t factorEntries{0};
        /** Multiply-adds of the numerical factorization without delayed pivots (about sum of front^2 / 2). */
        double operations{0.0};
    };

    /**
     * @brief Order the symmetric matrix of dimension @p n whose entries are (@p rows[k], @p cols[k]), k < @p nonzeros,
     *        with indices starting at @p base (0 or 1). Returns false if an index is out of range.
     */
    bool frontalOrdering(int n, int nonzeros, const int *rows, const int *cols, int base, FrontalOrdering &result);

    /**
     * @brief Sparse symmetric indefinite factorisation P A P^T = L D L^T (D with 1x1 and 2x2 blocks) by a frontal
     *        method on a given elimination order.
     *
     * The variables are assembled in the given order; a variable is fully summed once it is assembled, and the fully
     * summed variables of the dense front are eliminated with threshold pivoting: a 1x1 pivot a_rr if |a_rr| >= u
     * max_j |a_rj|, else a 2x2 pivot with the fully summed s of largest |a_rs| if |D^{-1}| bounds the growth by 1/u
     * (the tests of Duff and Reid's MA27). A variable that passes neither stays in the front (delayed) until more of
     * the matrix is assembled; the last front is factorised with Bunch-Kaufman pivoting, which always succeeds. So the
     * factorisation is exact (backward stable for u > 0), and the inertia is that of D (Sylvester's law): the number
     * of negative eigenvalues, and zero pivots (an exactly singular matrix) are counted.
     *
     * The factor is kept as two flat arrays (integers and reals) so that it can be copied into caller-owned storage
     * and used from there (solveStored()). Reentrant: no global state.
     */
    class FrontalLdlt
    {
    public:
        /** @brief Outcome of factorize(). */
        enum class Status
        {
            Success,   ///< nonsingular
            Singular,  ///< zero pivots were met (rank() < n); solve() treats them as zero
            Invalid    ///< an index out of range or an order of the wrong size
        };

        /**
         * @brief Factorise the matrix with entries (@p rows[k], @p cols[k], @p values[k]) (indices from @p base; one
         *        triangle or both, duplicates summed; an entry and its transpose are the same entry) in the order
         *        @p order (n entries), with pivot threshold @p threshold (clamped to [0, 0.5]).
         */
        Status factorize(int n, int nonzeros, const int *rows, const int *cols, const double *values, int base,
                         const int *order, double threshold);

        /** @brief Negative eigenvalues of the last factorised matrix. */
        int negativeEigenvalues() const { return negative_; }
        /** @brief Non-zero pivots of the last factorisation (= n when nonsingular). */
        int rank() const { return rank_; }
        /** @brief Largest front met (delayed pivots included). */
        std::size_t maxFront() const { return maxFront_; }
        /** @brief Delayed pivots of the last factorisation (a variable delayed at several steps counts once). */
        int delayedPivots() const { return delayed_; }

        /** @brief The factor's integer part. */
        const std::vector<int> &integers() const { return ints_; }
        /** @brief The factor's real part. */
        const std::vector<double> &reals() const { return reals_; }

        /** @brief Solve A x = b in place (@p rhs has n entries). */
        void solve(double *rhs) const { solveStored(ints_.data(), reals_.data(), rhs); }

        /** @brief Solve with a factor stored elsewhere (copies of integers() and reals()). */
        static void solveStored(const int *integers, const double *reals, double *rhs);

    private:
        double &at(int i, int j)
        {
            return i >= j ? front_[static_cast<std::size_t>(j) * cap_ + i]
                          : front_[static_cast<std::size_t>(i) * cap_ + j];
        }
        int addSlot(int variable);
        void removeSlot(int slot);
        void grow();
        void eliminate1(int r);
        void eliminate2(int r, int s);
        bool tryPivot(int r, double u);
        void finalPivots();

        std::vector<int> ints_;
        std::vector<double> reals_;
        int negative_{0};
        int rank_{0};
        int delayed_{0};
        std::size_t maxFront_{0};

        // Work space of one factorisation.
        std::vector<double> front_;
        std::size_t cap_{0};
        int size_{0};
        std::vector<int> slotVar_;
        std::vector<char> summed_;
        std::vector<int> slotOf_;
        std::vector<char> delayedOnce_;
        std::vector<double> colR_, colS_;
        std::vector<int> pivotInts_;   // per pivot: offset into ints_ body
        std::vector<int> pivotReals_;  // per pivot: offset into reals_
        std::vector<int> body_;        // pivot records
        std::vector<int> pos_, start_, fill_, other_;
        std::vector<double> value_;
        double zero_{0.0};
    };
}  // namespace errt::detail
