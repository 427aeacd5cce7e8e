#include <errt/Exception.h>
#include <errt/nmpc/UavModel.h>

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace
{
    Eigen::VectorXd randomState(std::mt19937 &rng)
    {
        std::uniform_real_distribution<double> d(-1.0, 1.0);
        Eigen::VectorXd x(8);
        for (int i = 0; i < 8; ++i)
            x[i] = (i < 6 ? 3.0 : 0.6) * d(rng);
        return x;
    }

    Eigen::VectorXd randomInput(std::mt19937 &rng)
    {
        std::uniform_real_distribution<double> d(-1.0, 1.0);
        return Eigen::Vector3d(9.81 + 3.0 * d(rng), 0.6 * d(rng), 0.6 * d(rng));
    }

    errt::UavModel::Parameters oddParameters()
    {
        errt::UavModel::Parameters p;
        p.drag = Eigen::Vector3d(0.3, 0.15, 0.25);
        p.tauPhi = 0.4;
        p.tauTheta = 0.6;
        p.gainPhi = 0.9;
        p.gainTheta = 1.1;
        return p;
    }
}  // namespace

TEST(UavModel, HoverIsAnEquilibrium)
{
    const errt::UavModel model;
    const Eigen::VectorXd x = model.restState({1.0, -2.0, 3.0});
    Eigen::VectorXd next(8);
    model.step(x, model.hoverInput(), 0.5, next);
    EXPECT_LT((next - x).norm(), 1e-12);
}

TEST(UavModel, StepIsExplicitEuler)
{
    const errt::UavModel model(oddParameters());
    std::mt19937 rng(3);
    const Eigen::VectorXd x = randomState(rng), u = randomInput(rng);
    Eigen::VectorXd xDot(8), next(8);
    model.dynamics(x, u, xDot);
    model.step(x, u, 0.3, next);
    EXPECT_LT((next - (x + 0.3 * xDot)).norm(), 1e-12);
    // Spot-check the model equations.
    EXPECT_NEAR(xDot[3], u[0] * std::cos(x[6]) * std::sin(x[7]) - 0.3 * x[3], 1e-12);
    EXPECT_NEAR(xDot[4], -u[0] * std::sin(x[6]) - 0.15 * x[4], 1e-12);
    EXPECT_NEAR(xDot[5], u[0] * std::cos(x[6]) * std::cos(x[7]) - 9.81 - 0.25 * x[5], 1e-12);
    EXPECT_NEAR(xDot[6], (0.9 * u[1] - x[6]) / 0.4, 1e-12);
    EXPECT_NEAR(xDot[7], (1.1 * u[2] - x[7]) / 0.6, 1e-12);
}

TEST(UavModel, JacobianMatchesFiniteDifferences)
{
    const errt::UavModel model(oddParameters());
    std::mt19937 rng(7);
    const double ts = 0.5, h = 1e-6;
    for (int trial = 0; trial < 20; ++trial)
    {
        const Eigen::VectorXd x = randomState(rng), u = randomInput(rng);
        Eigen::MatrixXd jac(8, 11);
        model.stepJacobian(x, u, ts, jac);
        Eigen::VectorXd plus(8), minus(8);
        for (int c = 0; c < 11; ++c)
        {
            Eigen::VectorXd xp = x, xm = x, up = u, um = u;
            if (c < 8)
            {
                xp[c] += h;
                xm[c] -= h;
            }
            else
            {
                up[c - 8] += h;
                um[c - 8] -= h;
            }
            model.step(xp, up, ts, plus);
            model.step(xm, um, ts, minus);
            const Eigen::VectorXd fd = (plus - minus) / (2 * h);
            EXPECT_LT((fd - jac.col(c)).cwiseAbs().maxCoeff(), 1e-7) << "column " << c;
        }
    }
}

TEST(UavModel, PatternsCoverAllNonZeros)
{
    const errt::UavModel model(oddParameters());
    std::set<std::pair<int, int>> jacPattern, hessPattern;
    for (const auto &e : model.getStepJacobianPattern())
        EXPECT_TRUE(jacPattern.insert(e).second) << "duplicate Jacobian entry";
    for (const auto &[r, c] : model.getStepHessianPattern())
    {
        EXPECT_GE(r, c) << "Hessian pattern must be a lower triangle";
        EXPECT_TRUE(hessPattern.insert({r, c}).second) << "duplicate Hessian entry";
    }
    std::mt19937 rng(11);
    for (int trial = 0; trial < 10; ++trial)
    {
        const Eigen::VectorXd x = randomState(rng), u = randomInput(rng);
        Eigen::MatrixXd jac = Eigen::MatrixXd::Constant(8, 11, 0.0);
        model.stepJacobian(x, u, 0.5, jac);
        for (int r = 0; r < 8; ++r)
            for (int c = 0; c < 11; ++c)
            {
                if (jacPattern.count({r, c}) == 0)
                {
                    EXPECT_EQ(jac(r, c), 0.0) << "(" << r << ", " << c << ") outside the pattern";
                }
            }
        Eigen::MatrixXd hess = Eigen::MatrixXd::Zero(11, 11);
        model.addStepHessian(x, u, 0.5, Eigen::VectorXd::Ones(8), hess);
        for (int r = 0; r < 11; ++r)
            for (int c = 0; c <= r; ++c)
            {
                if (hessPattern.count({r, c}) == 0)
                {
                    EXPECT_EQ(hess(r, c), 0.0) << "(" << r << ", " << c << ") outside the pattern";
                }
            }
    }
}

TEST(UavModel, SecondDerivativesMatchFiniteDifferences)
{
    const errt::UavModel model(oddParameters());
    std::mt19937 rng(13);
    const double ts = 0.5, h = 1e-6;
    for (int trial = 0; trial < 10; ++trial)
    {
        const Eigen::VectorXd x = randomState(rng), u = randomInput(rng);
        const Eigen::VectorXd w = randomState(rng);
        Eigen::MatrixXd hess = Eigen::MatrixXd::Zero(11, 11);
        model.addStepHessian(x, u, ts, w, hess);
        // d/dz (J(z)^T w) by central differences.
        Eigen::MatrixXd jp(8, 11), jm(8, 11);
        for (int c = 0; c < 11; ++c)
        {
            Eigen::VectorXd xp = x, xm = x, up = u, um = u;
            if (c < 8)
            {
                xp[c] += h;
                xm[c] -= h;
            }
            else
            {
                up[c - 8] += h;
                um[c - 8] -= h;
            }
            model.stepJacobian(xp, up, ts, jp);
            model.stepJacobian(xm, um, ts, jm);
            const Eigen::VectorXd fd = (jp - jm).transpose() * w / (2 * h);
            for (int r = c; r < 11; ++r)
                EXPECT_NEAR(hess(r, c), fd[r], 1e-6) << "(" << r << ", " << c << ")";
        }
    }
}

TEST(UavModel, ParametersAreValidated)
{
    errt::UavModel::Parameters p;
    std::string error;
    EXPECT_TRUE(p.isValid(&error));
    p.tauPhi = 0.0;
    EXPECT_FALSE(p.isValid(&error));
    EXPECT_NE(error.find("tau_phi must be > 0"), std::string::npos) << error;
    EXPECT_THROW(errt::UavModel{p}, errt::Exception);
    p = {};
    p.drag[2] = -0.1;
    EXPECT_FALSE(p.isValid(&error));
    EXPECT_NE(error.find("A[2] must be >= 0"), std::string::npos) << error;
    p = {};
    p.gravity = std::nan("");
    EXPECT_FALSE(p.isValid(&error));
    EXPECT_NE(error.find("gravity"), std::string::npos) << error;
}

TEST(UavModel, EulerStabilityLimitsTheSampleTime)
{
    const errt::UavModel model;  // tau = 0.5 s
    std::string error;
    EXPECT_TRUE(model.isSampleTimeValid(0.5, &error));
    EXPECT_FALSE(model.isSampleTimeValid(1.0, &error));
    EXPECT_NE(error.find("< 2 * min(tau_phi, tau_theta) = 1"), std::string::npos) << error;
    EXPECT_FALSE(model.isSampleTimeValid(0.0, &error));
    EXPECT_NE(error.find("must be > 0"), std::string::npos) << error;
}
