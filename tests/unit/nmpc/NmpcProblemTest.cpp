// Finite-difference checks of the NLP handed to Ipopt: objective gradient, constraint Jacobian and Hessian of the
// Lagrangian, for both formulations. The solver itself never differentiates numerically.

#include "nmpc/MultipleShootingProblem.h"
#include "nmpc/SingleShootingProblem.h"

#include <errt/nmpc/UavModel.h>

#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <set>

namespace
{
    using errt::NmpcOptions;

    struct Case
    {
        NmpcOptions::Formulation formulation;
        const char *name;
    };

    std::unique_ptr<errt::detail::NmpcProblem> makeProblem(const errt::DynamicsModel &model, const NmpcOptions &options)
    {
        if (options.formulation == NmpcOptions::Formulation::SingleShooting)
            return std::make_unique<errt::detail::SingleShootingProblem>(model, options);
        return std::make_unique<errt::detail::MultipleShootingProblem>(model, options);
    }

    class NmpcProblemDerivatives : public ::testing::TestWithParam<Case>
    {
    protected:
        void SetUp() override
        {
            options_.horizon = 7;
            options_.formulation = GetParam().formulation;
            options_.previousInput = Eigen::Vector3d(9.0, 0.1, -0.1);
            problem_ = makeProblem(model_, options_);
            std::vector<Eigen::Vector3d> path;
            for (int i = 0; i < 5; ++i)
                path.emplace_back(0.75 * i, 0.1 * i * i, 1.0 + 0.2 * i);
            Eigen::VectorXd x0 = model_.restState({0.0, 0.0, 1.0});
            x0[3] = 0.5;
            x0[6] = 0.1;
            x0[7] = -0.2;
            problem_->setReferences(path, x0);

            std::mt19937 rng(5);
            std::uniform_real_distribution<double> d(-0.4, 0.4);
            z_.resize(static_cast<std::size_t>(problem_->getNumVariables()));
            for (double &v : z_)
                v = d(rng);
            std::vector<Eigen::VectorXd> inputs(options_.horizon);
            for (auto &u : inputs)
                u = Eigen::Vector3d(9.81 + 5 * d(rng), d(rng), d(rng));
            problem_->initialPoint(inputs, false, z_.data());
            for (double &v : z_)  // move off the consistent point so that the constraints are not all zero
                v += 0.1 * d(rng);
            lambda_.resize(static_cast<std::size_t>(problem_->getNumConstraints()));
            for (double &v : lambda_)
                v = 10 * d(rng);
        }

        /** Gradient of objFactor * f + lambda^T c. */
        std::vector<double> lagrangianGradient(const std::vector<double> &z, double objFactor) const
        {
            const int n = problem_->getNumVariables();
            std::vector<double> g(static_cast<std::size_t>(n));
            EXPECT_TRUE(problem_->gradient(z.data(), g.data()));
            for (double &v : g)
                v *= objFactor;
            const int nnz = problem_->getJacobianNonZeros();
            std::vector<int> rows(static_cast<std::size_t>(nnz)), cols(static_cast<std::size_t>(nnz));
            std::vector<double> values(static_cast<std::size_t>(nnz));
            problem_->jacobianStructure(rows.data(), cols.data());
            EXPECT_TRUE(problem_->jacobianValues(z.data(), values.data()));
            for (int k = 0; k < nnz; ++k)
                g[static_cast<std::size_t>(cols[k])] += lambda_[static_cast<std::size_t>(rows[k])] * values[k];
            return g;
        }

        errt::UavModel model_;
        NmpcOptions options_;
        std::unique_ptr<errt::detail::NmpcProblem> problem_;
        std::vector<double> z_, lambda_;
    };
}  // namespace

TEST_P(NmpcProblemDerivatives, GradientMatchesFiniteDifferences)
{
    const int n = problem_->getNumVariables();
    std::vector<double> g(static_cast<std::size_t>(n));
    ASSERT_TRUE(problem_->gradient(z_.data(), g.data()));
    const double h = 1e-6;
    for (int i = 0; i < n; ++i)
    {
        std::vector<double> zp = z_, zm = z_;
        zp[i] += h;
        zm[i] -= h;
        double fp = 0, fm = 0;
        ASSERT_TRUE(problem_->objective(zp.data(), fp));
        ASSERT_TRUE(problem_->objective(zm.data(), fm));
        const double fd = (fp - fm) / (2 * h);
        EXPECT_NEAR(g[i], fd, 1e-5 * (1.0 + std::abs(fd))) << "variable " << i;
    }
}

TEST_P(NmpcProblemDerivatives, ConstraintJacobianMatchesFiniteDifferences)
{
    const int n = problem_->getNumVariables(), m = problem_->getNumConstraints();
    const int nnz = problem_->getJacobianNonZeros();
    std::vector<int> rows(static_cast<std::size_t>(nnz)), cols(static_cast<std::size_t>(nnz));
    std::vector<double> values(static_cast<std::size_t>(nnz));
    problem_->jacobianStructure(rows.data(), cols.data());
    ASSERT_TRUE(problem_->jacobianValues(z_.data(), values.data()));
    Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(m, n);
    std::set<std::pair<int, int>> seen;
    for (int k = 0; k < nnz; ++k)
    {
        ASSERT_TRUE(rows[k] >= 0 && rows[k] < m && cols[k] >= 0 && cols[k] < n);
        EXPECT_TRUE(seen.insert({rows[k], cols[k]}).second) << "duplicate Jacobian entry";
        jac(rows[k], cols[k]) = values[k];
    }
    const double h = 1e-6;
    std::vector<double> cp(static_cast<std::size_t>(m)), cm(static_cast<std::size_t>(m));
    for (int i = 0; i < n; ++i)
    {
        std::vector<double> zp = z_, zm = z_;
        zp[i] += h;
        zm[i] -= h;
        ASSERT_TRUE(problem_->constraints(zp.data(), cp.data()));
        ASSERT_TRUE(problem_->constraints(zm.data(), cm.data()));
        for (int r = 0; r < m; ++r)
            EXPECT_NEAR(jac(r, i), (cp[r] - cm[r]) / (2 * h), 1e-6) << "(" << r << ", " << i << ")";
    }
}

TEST_P(NmpcProblemDerivatives, HessianOfTheLagrangianMatchesFiniteDifferences)
{
    const int n = problem_->getNumVariables();
    const int nnz = problem_->getHessianNonZeros();
    std::vector<int> rows(static_cast<std::size_t>(nnz)), cols(static_cast<std::size_t>(nnz));
    std::vector<double> values(static_cast<std::size_t>(nnz));
    const double objFactor = 0.7;
    problem_->hessianStructure(rows.data(), cols.data());
    ASSERT_TRUE(problem_->hessianValues(z_.data(), objFactor, lambda_.data(), values.data()));
    Eigen::MatrixXd hess = Eigen::MatrixXd::Zero(n, n);
    std::set<std::pair<int, int>> seen;
    for (int k = 0; k < nnz; ++k)
    {
        ASSERT_TRUE(rows[k] >= cols[k]) << "the Hessian must be given as its lower triangle";
        EXPECT_TRUE(seen.insert({rows[k], cols[k]}).second) << "duplicate Hessian entry";
        hess(rows[k], cols[k]) = values[k];
        hess(cols[k], rows[k]) = values[k];
    }
    const double h = 1e-5;
    for (int i = 0; i < n; ++i)
    {
        std::vector<double> zp = z_, zm = z_;
        zp[i] += h;
        zm[i] -= h;
        const std::vector<double> gp = lagrangianGradient(zp, objFactor), gm = lagrangianGradient(zm, objFactor);
        for (int r = 0; r < n; ++r)
        {
            const double fd = (gp[r] - gm[r]) / (2 * h);
            EXPECT_NEAR(hess(r, i), fd, 1e-4 * (1.0 + std::abs(fd))) << "(" << r << ", " << i << ")";
        }
    }
}

TEST_P(NmpcProblemDerivatives, CostHelpersAgreeWithTheObjective)
{
    // At a point that satisfies the dynamics, the NLP objective is J_nmpc of the simulated trajectory.
    std::vector<Eigen::VectorXd> inputs = problem_->extractInputs(z_.data());
    problem_->projectInputs(inputs);
    std::vector<double> z(z_.size());
    problem_->initialPoint(inputs, false, z.data());
    EXPECT_LT(problem_->constraintViolation(z.data()), 1e-12);
    double f = 0.0;
    ASSERT_TRUE(problem_->objective(z.data(), f));
    EXPECT_NEAR(f, problem_->cost(problem_->simulate(inputs), inputs), 1e-9 * (1 + f));
}

INSTANTIATE_TEST_SUITE_P(Formulations, NmpcProblemDerivatives,
                         ::testing::Values(Case{NmpcOptions::Formulation::MultipleShooting, "MultipleShooting"},
                                           Case{NmpcOptions::Formulation::SingleShooting, "SingleShooting"}),
                         [](const ::testing::TestParamInfo<Case> &info) { return info.param.name; });
