#include <errt/nmpc/NmpcOptions.h>
#include <errt/nmpc/UavModel.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace
{
    /** isValid() must fail, with a message containing @p expected. */
    void expectInvalid(const std::function<void(errt::NmpcOptions &)> &change, const std::string &expected)
    {
        errt::NmpcOptions options;
        change(options);
        std::string error;
        EXPECT_FALSE(options.isValid(errt::UavModel(), &error)) << "expected: " << expected;
        EXPECT_NE(error.find(expected), std::string::npos) << "message: " << error;
    }
}  // namespace

TEST(NmpcOptions, DefaultsAreThePapersAndValid)
{
    const errt::NmpcOptions o;
    EXPECT_EQ(o.horizon, 50u);
    EXPECT_DOUBLE_EQ(o.sampleTime, 0.5);
    Eigen::VectorXd qx(8);
    qx << 30, 30, 30, 2, 2, 2, 4, 4;
    EXPECT_EQ(o.stateWeights, qx);
    EXPECT_EQ(o.inputWeights, Eigen::VectorXd(Eigen::Vector3d(2, 2, 2)));
    EXPECT_EQ(o.inputRateWeights, Eigen::VectorXd(Eigen::Vector3d(2, 2, 2)));
    EXPECT_EQ(o.inputReference, Eigen::VectorXd(Eigen::Vector3d(9.81, 0, 0)));
    EXPECT_EQ(o.getPreviousInput(), o.inputReference);
    EXPECT_EQ(o.inputLowerBounds, Eigen::VectorXd(Eigen::Vector3d(5, -0.7, -0.7)));
    EXPECT_EQ(o.inputUpperBounds, Eigen::VectorXd(Eigen::Vector3d(13.5, 0.7, 0.7)));
    std::string error;
    EXPECT_TRUE(o.isValid(&error)) << error;
    EXPECT_TRUE(o.isValid(errt::UavModel(), &error)) << error;
}

TEST(NmpcOptions, MessagesNameTheBrokenBound)
{
    using O = errt::NmpcOptions;
    expectInvalid([](O &o) { o.horizon = 0; }, "horizon n_p must be in [1, 1000], got 0");
    // 4294967295 made the solver allocate until std::bad_alloc.
    expectInvalid([](O &o) { o.horizon = 4294967295u; }, "horizon n_p must be in [1, 1000], got 4294967295");
    expectInvalid([](O &o) { o.sampleTime = 0.0; }, "sampling time Ts must be > 0, got 0");
    expectInvalid([](O &o) { o.sampleTime = -1.0; }, "sampling time Ts must be > 0, got -1");
    expectInvalid([](O &o) { o.sampleTime = std::nan(""); }, "sampling time Ts must be > 0");
    expectInvalid([](O &o) { o.sampleTime = 1.2; }, "explicit Euler");
    expectInvalid([](O &o) { o.stateWeights[4] = -2; }, "Q_x must be positive semidefinite: Q_x[4] must be >= 0");
    expectInvalid([](O &o) { o.stateWeights[0] = std::nan(""); }, "Q_x[0] must be finite");
    expectInvalid([](O &o) { o.inputWeights[1] = -1; }, "Q_u must be positive semidefinite: Q_u[1]");
    expectInvalid([](O &o) { o.inputRateWeights[2] = -1; }, "Q_du must be positive semidefinite: Q_du[2]");
    expectInvalid(
        [](O &o) {
            o.inputWeights[0] = 0;
            o.inputRateWeights[0] = 0;
        },
        "Q_u + Q_du must be positive definite: Q_u[0] + Q_du[0] must be > 0");
    expectInvalid([](O &o) { o.stateWeights = Eigen::VectorXd::Ones(6); }, "Q_x must have 8 entries");
    expectInvalid([](O &o) { o.inputWeights = Eigen::VectorXd::Ones(2); }, "Q_u must have 3 entries");
    expectInvalid([](O &o) { o.inputLowerBounds[0] = 14; }, "u_min[0] must be < u_max[0], got 14 >= 13.5");
    expectInvalid([](O &o) { o.inputReference[0] = 20; }, "u_ref[0] must be within [u_min, u_max] = [5, 13.5]");
    expectInvalid([](O &o) { o.previousInput = Eigen::VectorXd::Ones(2); }, "u_prev must have 3 entries");
    expectInvalid([](O &o) { o.tolerance = 0; }, "solver tolerance must be > 0");
    expectInvalid([](O &o) { o.acceptableTolerance = 1e-9; }, "acceptable_tolerance must be >= tolerance");
    expectInvalid([](O &o) { o.maxIterations = 0; }, "max_iterations must be in [1, 1000000], got 0");
    // Ipopt's max_iter is an int: 4294967295 became -1, which Ipopt refused with a line on stdout.
    expectInvalid([](O &o) { o.maxIterations = 4294967295u; },
                  "max_iterations must be in [1, 1000000], got 4294967295");
    expectInvalid([](O &o) { o.initialBarrier = -1; }, "initial_barrier must be > 0");
    expectInvalid([](O &o) { o.threads = 0; }, "threads must be within [1, 64], got 0");
    expectInvalid([](O &o) { o.threads = 65; }, "threads must be within [1, 64], got 65");
    O o;
    o.threads = O::kMaxThreads;
    EXPECT_TRUE(o.isValid(nullptr));
}

TEST(NmpcOptions, ZeroStateWeightsArePositiveSemidefinite)
{
    errt::NmpcOptions o;
    o.stateWeights.tail<5>().setZero();  // weigh positions only
    o.inputWeights.setZero();            // rate terms only, as the authors' code
    std::string error;
    EXPECT_TRUE(o.isValid(errt::UavModel(), &error)) << error;
}
