// FrontalLdlt, the sparse symmetric indefinite factorisation behind Ipopt's KKT solves: solutions and inertia
// against dense references, zero diagonals (KKT matrices), delayed pivots, singular matrices, bad input.

#include "nmpc/FrontalLdlt.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace
{
    using errt::detail::FrontalLdlt;
    using errt::detail::FrontalOrdering;

    struct Triplets
    {
        int n{0};
        std::vector<int> rows, cols;
        std::vector<double> values;

        void add(int r, int c, double v)
        {
            rows.push_back(r + 1);  // 1-based, as Ipopt's MA27 interface gives them
            cols.push_back(c + 1);
            values.push_back(v);
        }

        Eigen::MatrixXd dense() const
        {
            Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
            for (std::size_t k = 0; k < rows.size(); ++k)
            {
                const int r = rows[k] - 1, c = cols[k] - 1;
                a(r, c) += values[k];
                if (r != c)
                    a(c, r) += values[k];
            }
            return a;
        }
    };

    /** A KKT matrix [H J^T; J -delta I] of a banded problem: H banded (indefinite if asked), J banded, full rank. */
    Triplets kkt(int nVariables, int nConstraints, double delta, bool indefinite, unsigned int seed)
    {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> d(-1.0, 1.0);
        Triplets t;
        t.n = nVariables + nConstraints;
        for (int i = 0; i < nVariables; ++i)
        {
            t.add(i, i, indefinite ? 2.0 * d(rng) : 2.0 + d(rng));
            for (int j = std::max(0, i - 3); j < i; ++j)
                if (d(rng) > 0.2)
                    t.add(i, j, 0.5 * d(rng));
        }
        for (int c = 0; c < nConstraints; ++c)
        {
            const int row = nVariables + c;
            const int first = (c * nVariables) / nConstraints;
            t.add(row, first, 1.0);  // full row rank
            for (int j = first + 1; j < std::min(nVariables, first + 4); ++j)
                t.add(row, j, d(rng));
            if (delta != 0.0)
                t.add(row, row, -delta);
        }
        // A duplicate entry and an entry given in the upper triangle.
        t.add(0, 0, 0.25);
        t.add(0, 1, 0.125);
        return t;
    }

    int denseNegative(const Eigen::MatrixXd &a)
    {
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(a);
        int neg = 0;
        for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i)
            neg += es.eigenvalues()[i] < 0.0 ? 1 : 0;
        return neg;
    }

    void expectSolves(const Triplets &t, double threshold)
    {
        FrontalOrdering ordering;
        ASSERT_TRUE(errt::detail::frontalOrdering(t.n, static_cast<int>(t.rows.size()), t.rows.data(), t.cols.data(), 1,
                                                  ordering));
        ASSERT_EQ(ordering.order.size(), static_cast<std::size_t>(t.n));
        FrontalLdlt ldlt;
        ASSERT_EQ(ldlt.factorize(t.n, static_cast<int>(t.rows.size()), t.rows.data(), t.cols.data(), t.values.data(), 1,
                                 ordering.order.data(), threshold),
                  FrontalLdlt::Status::Success);
        const Eigen::MatrixXd a = t.dense();
        EXPECT_EQ(ldlt.negativeEigenvalues(), denseNegative(a));
        EXPECT_EQ(ldlt.rank(), t.n);
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> d(-1.0, 1.0);
        Eigen::VectorXd b(t.n);
        for (int i = 0; i < t.n; ++i)
            b[i] = d(rng);
        Eigen::VectorXd x = b;
        ldlt.solve(x.data());
        const Eigen::VectorXd reference = a.fullPivLu().solve(b);
        EXPECT_LT((a * x - b).norm(), 1e-10 * (1.0 + b.norm()));
        EXPECT_LT((x - reference).norm(), 1e-8 * (1.0 + reference.norm()));
        // The stored form gives the same answer.
        std::vector<int> ints = ldlt.integers();
        std::vector<double> reals = ldlt.reals();
        Eigen::VectorXd y = b;
        FrontalLdlt::solveStored(ints.data(), reals.data(), y.data());
        EXPECT_EQ((y - x).norm(), 0.0);
    }
}  // namespace

TEST(FrontalLdlt, SolvesDefiniteAndIndefiniteKktSystems)
{
    for (unsigned int seed = 1; seed <= 5; ++seed)
    {
        SCOPED_TRACE(seed);
        expectSolves(kkt(60, 30, 0.0, false, seed), 1e-8);  // zero (2,2) block: 2x2 pivots or delays needed
        expectSolves(kkt(60, 30, 1e-6, true, seed), 1e-8);
        expectSolves(kkt(60, 30, 0.0, true, seed), 0.1);
        expectSolves(kkt(40, 0, 0.0, true, seed), 0.5);
    }
}

TEST(FrontalLdlt, ZeroDiagonalNeedsTwoByTwoPivots)
{
    // [0 1; 1 0] (+ a decoupled 1x1): the first variable cannot be a 1x1 pivot.
    Triplets t;
    t.n = 3;
    t.add(1, 0, 1.0);
    t.add(2, 2, -4.0);
    expectSolves(t, 0.1);
    FrontalOrdering ordering;
    ASSERT_TRUE(errt::detail::frontalOrdering(t.n, 2, t.rows.data(), t.cols.data(), 1, ordering));
    FrontalLdlt ldlt;
    ldlt.factorize(t.n, 2, t.rows.data(), t.cols.data(), t.values.data(), 1, ordering.order.data(), 0.1);
    EXPECT_EQ(ldlt.negativeEigenvalues(), 2);  // eigenvalues -1, 1, -4
}

TEST(FrontalLdlt, CountsZeroPivotsOfASingularMatrix)
{
    // Two equal rows: rank 2 of 3.
    Triplets t;
    t.n = 3;
    t.add(0, 0, 1.0);
    t.add(1, 0, 1.0);
    t.add(1, 1, 1.0);
    t.add(2, 2, 2.0);
    FrontalOrdering ordering;
    ASSERT_TRUE(errt::detail::frontalOrdering(t.n, 4, t.rows.data(), t.cols.data(), 1, ordering));
    FrontalLdlt ldlt;
    EXPECT_EQ(ldlt.factorize(t.n, 4, t.rows.data(), t.cols.data(), t.values.data(), 1, ordering.order.data(), 0.1),
              FrontalLdlt::Status::Singular);
    EXPECT_EQ(ldlt.rank(), 2);
}

TEST(FrontalLdlt, RejectsIndicesOutOfRange)
{
    const int rows[] = {1, 3};
    const int cols[] = {1, 1};
    const double values[] = {1.0, 2.0};
    FrontalOrdering ordering;
    EXPECT_FALSE(errt::detail::frontalOrdering(2, 2, rows, cols, 1, ordering));
    const int order[] = {0, 1};
    FrontalLdlt ldlt;
    EXPECT_EQ(ldlt.factorize(2, 2, rows, cols, values, 1, order, 0.1), FrontalLdlt::Status::Invalid);
    const int badOrder[] = {0, 0};
    const int okRows[] = {1, 2};
    EXPECT_EQ(ldlt.factorize(2, 2, okRows, cols, values, 1, badOrder, 0.1), FrontalLdlt::Status::Invalid);
}
