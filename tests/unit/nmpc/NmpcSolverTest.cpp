#include "NmpcTestPaths.h"

#include <errt/Exception.h>
#include <errt/nmpc/IpoptOptionError.h>
#include <errt/nmpc/NmpcSolver.h>
#include <errt/nmpc/UavModel.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <thread>

using errt::test::cruiseState;
using errt::test::linePath;
using errt::test::turnPath;

namespace
{
    std::shared_ptr<errt::UavModel> uav()
    {
        return std::make_shared<errt::UavModel>();
    }

    void expectWithinBounds(const errt::NmpcSummary &s, const errt::NmpcOptions &o)
    {
        for (std::size_t j = 0; j < s.inputs.size(); ++j)
            for (int i = 0; i < 3; ++i)
            {
                EXPECT_GE(s.inputs[j][i], o.inputLowerBounds[i]) << "input " << j << "[" << i << "]";
                EXPECT_LE(s.inputs[j][i], o.inputUpperBounds[i]) << "input " << j << "[" << i << "]";
            }
    }

    /** A ground vehicle in the plane: state [x, y, z, v, heading], input [acceleration, yaw rate]. */
    class RoverModel : public errt::DynamicsModel
    {
    public:
        std::string getName() const override { return "rover"; }
        unsigned int getStateDimension() const override { return 5; }
        unsigned int getInputDimension() const override { return 2; }
        void step(const Eigen::Ref<const Eigen::VectorXd> &x, const Eigen::Ref<const Eigen::VectorXd> &u, double ts,
                  Eigen::Ref<Eigen::VectorXd> next) const override
        {
            next = x;
            next[0] += ts * x[3] * std::cos(x[4]);
            next[1] += ts * x[3] * std::sin(x[4]);
            next[3] += ts * u[0];
            next[4] += ts * u[1];
        }
        void stepJacobian(const Eigen::Ref<const Eigen::VectorXd> &x, const Eigen::Ref<const Eigen::VectorXd> &,
                          double ts, Eigen::Ref<Eigen::MatrixXd> jac) const override
        {
            jac.setZero();
            jac.leftCols(5).setIdentity();
            jac(0, 3) = ts * std::cos(x[4]);
            jac(0, 4) = -ts * x[3] * std::sin(x[4]);
            jac(1, 3) = ts * std::sin(x[4]);
            jac(1, 4) = ts * x[3] * std::cos(x[4]);
            jac(3, 5) = ts;
            jac(4, 6) = ts;
        }
    };
}  // namespace

TEST(NmpcSolver, HoverAtTheCurrentPositionCostsNothing)
{
    errt::NmpcSolver solver(uav());
    const Eigen::Vector3d p(1.0, 2.0, 1.5);
    const errt::NmpcSummary s = solver.solve({p}, uav()->restState(p));
    EXPECT_EQ(s.status, errt::NmpcSummary::Status::Success) << s.briefReport();
    EXPECT_LT(s.actuationCost, 1e-8);
    EXPECT_LT(s.cost, 1e-8);
    ASSERT_EQ(s.inputs.size(), 50u);
    ASSERT_EQ(s.states.size(), 51u);
    for (const Eigen::VectorXd &u : s.inputs)
        EXPECT_LT((u - errt::NmpcOptions().inputReference).norm(), 1e-5);
    for (const Eigen::VectorXd &x : s.states)
        EXPECT_LT((x.head<3>() - p).norm(), 1e-6);
}

TEST(NmpcSolver, StraightAtDesignSpeedIsCheaperThanATurnOrTwiceTheSpeed)
{
    errt::NmpcSolver solver(uav());
    const Eigen::Vector3d start(0, 0, 1.5);
    const Eigen::VectorXd x0 = cruiseState(start, 1.5);  // 0.75 m / 0.5 s
    const double straight = solver.solve(linePath(start, Eigen::Vector3d::UnitX(), 0.75, 60), x0).actuationCost;
    const double turn = solver.solve(turnPath(start, 0.75, 20, 60), x0).actuationCost;
    const double fast = solver.solve(linePath(start, Eigen::Vector3d::UnitX(), 1.5, 60), x0).actuationCost;
    EXPECT_LT(straight, turn);
    EXPECT_LT(straight, fast);
    EXPECT_GE(straight, 0.0);
}

TEST(NmpcSolver, InputBoundsAreNeverViolated)
{
    errt::NmpcOptions options;
    errt::NmpcSolver solver(uav(), options);
    const Eigen::Vector3d start(0, 0, 1.5);
    // Four times the design speed: the pitch reference saturates.
    const errt::NmpcSummary fast =
        solver.solve(linePath(start, Eigen::Vector3d::UnitX(), 3.0, 50), uav()->restState(start));
    expectWithinBounds(fast, options);
    bool saturated = false;
    for (const Eigen::VectorXd &u : fast.inputs)
        saturated |= (u - options.inputUpperBounds).cwiseAbs().minCoeff() < 1e-3 ||
                     (u - options.inputLowerBounds).cwiseAbs().minCoeff() < 1e-3;
    EXPECT_TRUE(saturated) << "the test path should drive an input to its bound";
    const errt::NmpcSummary up =
        solver.solve(linePath(start, Eigen::Vector3d::UnitZ(), 2.0, 50), uav()->restState(start));
    expectWithinBounds(up, options);
    // Not solvable within the iteration limit (falling faster than the minimum thrust allows); even the
    // flagged result stays within the bounds.
    options.maxIterations = 5;
    solver.setOptions(options);
    const errt::NmpcSummary down =
        solver.solve(linePath(start, -Eigen::Vector3d::UnitZ(), 3.0, 50), uav()->restState(start));
    EXPECT_FALSE(down.succeeded());
    expectWithinBounds(down, options);
}

TEST(NmpcSolver, PredictedPositionsTrackAFeasiblePath)
{
    // A gentle climbing turn at the design speed, starting in cruise: the predicted positions stay within 5 cm
    // of their references, except at the very end of the horizon. Eq. 8 weighs no terminal state, and an input
    // reaches the position only three steps later (input -> attitude -> velocity -> position), so the last
    // inputs are set by the input terms alone and the last two positions drift (about 0.2 m).
    errt::NmpcSolver solver(uav());
    std::vector<Eigen::Vector3d> path;
    for (int i = 0; i < 60; ++i)
    {
        const double a = 0.02 * i;  // heading, rad
        path.emplace_back(0.75 / 0.02 * std::sin(a), 0.75 / 0.02 * (1 - std::cos(a)), 1.5 + 0.02 * i);
    }
    Eigen::VectorXd x0 = cruiseState(path[0], 1.5);
    x0[5] = 0.04;  // climbing 0.02 m per 0.5 s
    const errt::NmpcSummary s = solver.solve(path, x0);
    ASSERT_TRUE(s.succeeded()) << s.briefReport();
    double worst = 0.0;
    for (unsigned int j = 0; j + 2 < 50; ++j)
        worst = std::max(worst, (s.states[j].head<3>() - path[j]).norm());
    EXPECT_LT(worst, 0.05);
    EXPECT_LT((s.states[49].head<3>() - path[49]).norm(), 0.3);
}

TEST(NmpcSolver, ShortPathsRepeatTheirLastPoint)
{
    errt::NmpcSolver solver(uav());
    const Eigen::Vector3d start(0, 0, 1);
    const auto path = linePath(start, Eigen::Vector3d::UnitX(), 0.75, 8);
    std::vector<Eigen::Vector3d> padded = path;
    padded.resize(50, path.back());
    const errt::NmpcSummary a = solver.solve(path, uav()->restState(start));
    const errt::NmpcSummary b = solver.solve(padded, uav()->restState(start));
    EXPECT_NEAR(a.actuationCost, b.actuationCost, 1e-9 * (1 + a.actuationCost));
    // and the vehicle comes to rest near the last point
    EXPECT_LT((a.states.back().head<3>() - path.back()).norm(), 0.3);
}

TEST(NmpcSolver, ActuationCostIsEquationTen)
{
    errt::NmpcOptions options;
    options.previousInput = Eigen::Vector3d(9.5, 0.05, -0.05);
    errt::NmpcSolver solver(uav(), options);
    const Eigen::Vector3d start(0, 0, 1);
    const errt::NmpcSummary s = solver.solve(turnPath(start, 0.75, 10, 30), uav()->restState(start));
    double ja = 0.0;
    Eigen::VectorXd last = options.previousInput;
    for (const Eigen::VectorXd &u : s.inputs)
    {
        ja += (options.inputReference - u).cwiseAbs2().dot(options.inputWeights) +
              (u - last).cwiseAbs2().dot(options.inputRateWeights);
        last = u;
    }
    EXPECT_NEAR(s.actuationCost, ja, 1e-9 * ja);
    EXPECT_GT(s.cost, s.actuationCost);
}

TEST(NmpcSolver, WarmStartGivesTheSameAnswerInNoMoreIterations)
{
    errt::NmpcSolver solver(uav());
    const Eigen::Vector3d start(0, 0, 1.5);
    const auto path = turnPath(start, 0.75, 15, 45);
    const Eigen::VectorXd x0 = uav()->restState(start);
    const errt::NmpcSummary cold = solver.solve(path, x0);
    const errt::NmpcSummary warm = solver.solve(path, x0, cold.inputs);
    ASSERT_TRUE(cold.succeeded());
    ASSERT_TRUE(warm.succeeded());
    EXPECT_FALSE(cold.warmStarted);
    EXPECT_TRUE(warm.warmStarted);
    EXPECT_LE(warm.iterations, cold.iterations);
    EXPECT_NEAR(warm.actuationCost, cold.actuationCost, 1e-5 * cold.actuationCost);
    for (std::size_t j = 0; j < cold.inputs.size(); ++j)
        EXPECT_LT((warm.inputs[j] - cold.inputs[j]).norm(), 1e-3);
    // A short guess is extended with its last input.
    const errt::NmpcSummary partial =
        solver.solve(path, x0, std::vector<Eigen::VectorXd>(cold.inputs.begin(), cold.inputs.begin() + 10));
    EXPECT_TRUE(partial.succeeded());
    EXPECT_NEAR(partial.actuationCost, cold.actuationCost, 1e-5 * cold.actuationCost);
}

TEST(NmpcSolver, CanStartFromThePreviousSolution)
{
    errt::NmpcOptions o;
    o.initialGuess = errt::NmpcOptions::InitialGuess::Previous;
    errt::NmpcSolver solver(uav(), o);
    const Eigen::Vector3d start(0, 0, 1.5);
    const auto path = turnPath(start, 0.75, 15, 45);
    const Eigen::VectorXd x0 = uav()->restState(start);
    const errt::NmpcSummary first = solver.solve(path, x0);
    const errt::NmpcSummary second = solver.solve(path, x0);
    EXPECT_FALSE(first.warmStarted);
    EXPECT_TRUE(second.warmStarted);
    EXPECT_LE(second.iterations, first.iterations);
    EXPECT_NEAR(second.actuationCost, first.actuationCost, 1e-5 * first.actuationCost);
    solver.clearWarmStart();
    EXPECT_FALSE(solver.solve(path, x0).warmStarted);
}

TEST(NmpcSolver, ReusableAcrossPathsAndHorizons)
{
    errt::NmpcSolver solver(uav());
    const Eigen::Vector3d start(0, 0, 1.5);
    const Eigen::VectorXd x0 = uav()->restState(start);
    const auto a = turnPath(start, 0.75, 10, 40);
    const auto b = linePath(start, Eigen::Vector3d(1, 1, 0.2), 0.75, 30);
    const double first = solver.solve(a, x0).actuationCost;
    solver.solve(b, x0);
    EXPECT_NEAR(solver.solve(a, x0).actuationCost, first, 1e-6 * first);

    errt::NmpcOptions shorter;
    shorter.horizon = 20;
    solver.setOptions(shorter);
    errt::NmpcSolver fresh(uav(), shorter);
    const errt::NmpcSummary s = solver.solve(a, x0);
    EXPECT_EQ(s.inputs.size(), 20u);
    EXPECT_NEAR(s.actuationCost, fresh.solve(a, x0).actuationCost, 1e-6 * s.actuationCost);

    solver.setOptions(errt::NmpcOptions());
    EXPECT_NEAR(solver.solve(a, x0).actuationCost, first, 1e-6 * first);
}

TEST(NmpcSolver, FormulationsAndHessiansAgree)
{
    const Eigen::Vector3d start(0, 0, 1.5);
    const auto path = turnPath(start, 0.75, 12, 40);
    const Eigen::VectorXd x0 = uav()->restState(start);
    const double reference = errt::NmpcSolver(uav()).solve(path, x0).actuationCost;
    errt::NmpcOptions o;
    o.hessian = errt::NmpcOptions::Hessian::GaussNewton;
    EXPECT_NEAR(errt::NmpcSolver(uav(), o).solve(path, x0).actuationCost, reference, 1e-4 * reference);
    o = {};
    o.formulation = errt::NmpcOptions::Formulation::SingleShooting;
    errt::NmpcSolver single(uav(), o);
    const errt::NmpcSummary first = single.solve(path, x0);
    EXPECT_NEAR(first.actuationCost, reference, 1e-4 * reference);
    // Reused for another path and start, starting where the last solve ended (nothing stale may be kept).
    const auto other = linePath(start, Eigen::Vector3d(1, -1, 0.3), 0.75, 30);
    const Eigen::VectorXd x1 = cruiseState(start, 1.0);
    const double expected = errt::NmpcSolver(uav()).solve(other, x1).actuationCost;
    EXPECT_NEAR(single.solve(other, x1, first.inputs).actuationCost, expected, 1e-4 * expected);
}

TEST(NmpcSolver, BadInputGivesAClearError)
{
    errt::NmpcOptions bad;
    bad.horizon = 0;
    try
    {
        errt::NmpcSolver solver(uav(), bad);
        FAIL() << "expected errt::Exception";
    }
    catch (const errt::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("horizon n_p must be in [1, 1000], got 0"), std::string::npos) << e.what();
    }
    bad = {};
    bad.sampleTime = -0.5;
    EXPECT_THROW(errt::NmpcSolver(uav(), bad), errt::Exception);
    bad = {};
    bad.inputRateWeights[1] = -1;
    EXPECT_THROW(errt::NmpcSolver(uav(), bad), errt::Exception);
    bad = {};
    bad.ipoptOptions["no_such_option"] = "1";
    EXPECT_THROW(errt::NmpcSolver(uav(), bad), errt::Exception);
    EXPECT_THROW(errt::NmpcSolver(nullptr), errt::Exception);

    errt::NmpcSolver solver(uav());
    const Eigen::VectorXd x0 = uav()->restState({0, 0, 1});
    auto message = [&](const std::vector<Eigen::Vector3d> &path, const Eigen::VectorXd &x) -> std::string {
        try
        {
            solver.solve(path, x);
        }
        catch (const errt::Exception &e)
        {
            return e.what();
        }
        return "no exception";
    };
    EXPECT_NE(message({}, x0).find("the path is empty"), std::string::npos);
    EXPECT_NE(message({{0, 0, 1}, {0, std::nan(""), 1}}, x0).find("path point 1 is not finite"), std::string::npos);
    EXPECT_NE(message({{0, 0, 1}}, Eigen::VectorXd::Zero(6)).find("must have 8 entries"), std::string::npos);
    Eigen::VectorXd nanState = x0;
    nanState[3] = std::numeric_limits<double>::infinity();
    EXPECT_NE(message({{0, 0, 1}}, nanState).find("not finite"), std::string::npos);
    EXPECT_THROW(solver.solve({{0, 0, 1}}, x0, std::vector<Eigen::VectorXd>{Eigen::VectorXd::Zero(2)}),
                 errt::Exception);
    // The solver still works after rejected input.
    EXPECT_TRUE(solver.solve({{0, 0, 1}}, x0).succeeded());
}

TEST(NmpcSolver, AnIpoptOptionItCannotApplyIsNamedByIpoptOptionError)
{
    // The option's name, for a caller that read it from a file: unknown, a value Ipopt refuses, set by the solver.
    const std::vector<std::pair<std::string, std::string>> refused{
        {"no_such_option", "1"},    {"max_iter", "abc"},        {"tol", "-1"},          {"mu_init", "0.1"},
        {"linear_solver", "mumps"}, {"max_iter", "4294967297"}, {"mu_strategy", "fast"}};
    for (const auto &[name, value] : refused)
    {
        errt::NmpcOptions options;
        options.ipoptOptions["print_level"] = "0";  // accepted, and sorted before or after the refused one
        options.ipoptOptions[name] = value;
        try
        {
            errt::NmpcSolver solver(uav(), options);
            ADD_FAILURE() << name << ": " << value << " accepted";
        }
        catch (const errt::IpoptOptionError &e)
        {
            EXPECT_EQ(e.option(), name) << e.what();
            EXPECT_NE(std::string(e.what()).find("'" + name + "'"), std::string::npos) << e.what();
        }
    }
    // A refused value says what Ipopt's registry accepts.
    errt::NmpcOptions tol;
    tol.ipoptOptions["tol"] = "0";
    try
    {
        errt::NmpcSolver solver(uav(), tol);
        ADD_FAILURE() << "tol 0 accepted";
    }
    catch (const errt::IpoptOptionError &e)
    {
        EXPECT_NE(std::string(e.what()).find("(a number > 0)"), std::string::npos) << e.what();
    }
    // Other invalid options are plain errt::Exception.
    errt::NmpcOptions horizon;
    horizon.horizon = 0;
    horizon.ipoptOptions["print_level"] = "0";
    try
    {
        errt::NmpcSolver solver(uav(), horizon);
        ADD_FAILURE() << "horizon 0 accepted";
    }
    catch (const errt::IpoptOptionError &e)
    {
        ADD_FAILURE() << "horizon 0 reported as an Ipopt option: " << e.what();
    }
    catch (const errt::Exception &)
    {
    }
}

TEST(NmpcSolver, SetOptionsIsAllOrNothingAndForgetsExtraIpoptOptions)
{
    errt::NmpcSolver solver(uav());
    const Eigen::VectorXd x0 = uav()->restState({0, 0, 1});
    const auto path = turnPath({0, 0, 1}, 0.75, 12, 30);
    const errt::NmpcSummary reference = solver.solve(path, x0);
    ASSERT_TRUE(reference.succeeded());
    ASSERT_GT(reference.iterations, 2u);

    // A rejected option changes nothing: not the options reported, not the solves.
    errt::NmpcOptions bad;
    bad.maxIterations = 2;
    bad.ipoptOptions["no_such_option"] = "1";
    EXPECT_THROW(solver.setOptions(bad), errt::Exception);
    EXPECT_EQ(solver.getOptions().maxIterations, 100u);
    solver.clearWarmStart();
    const errt::NmpcSummary after = solver.solve(path, x0);
    EXPECT_EQ(after.status, reference.status);
    EXPECT_EQ(after.iterations, reference.iterations);

    // An extra Ipopt option applies while it is given, and is gone once it is left out. (max_iter, given after the
    // solver's own; max_cpu_time 1e-9 was not always exceeded: a solve can take less than the CPU clock's tick.)
    errt::NmpcOptions limited;
    limited.ipoptOptions["max_iter"] = "1";
    solver.setOptions(limited);
    solver.clearWarmStart();
    EXPECT_EQ(solver.solve(path, x0).status, errt::NmpcSummary::Status::IterationLimit);
    solver.setOptions(errt::NmpcOptions());
    solver.clearWarmStart();
    EXPECT_EQ(solver.solve(path, x0).iterations, reference.iterations);

    // The options NmpcSolver sets at every solve are refused by name.
    errt::NmpcOptions reserved;
    reserved.ipoptOptions["mu_init"] = "0.1";
    try
    {
        solver.setOptions(reserved);
        ADD_FAILURE() << "mu_init accepted";
    }
    catch (const errt::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("initialBarrier"), std::string::npos) << e.what();
    }
    // linear_solver would switch to MUMPS behind the lock's back (two MUMPS solves at once abort the process).
    errt::NmpcOptions linear;
    linear.ipoptOptions["linear_solver"] = "mumps";
    try
    {
        solver.setOptions(linear);
        ADD_FAILURE() << "linear_solver accepted";
    }
    catch (const errt::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("NmpcOptions::linearSolver"), std::string::npos) << e.what();
    }
    EXPECT_THROW(errt::NmpcSolver(uav(), linear), errt::Exception);
}

TEST(NmpcSolver, IterationLimitIsFlaggedWithADefinedCost)
{
    errt::NmpcOptions o;
    o.maxIterations = 1;
    errt::NmpcSolver solver(uav(), o);
    const Eigen::Vector3d start(0, 0, 1.5);
    const errt::NmpcSummary s = solver.solve(turnPath(start, 0.75, 10, 50), uav()->restState(start));
    EXPECT_EQ(s.status, errt::NmpcSummary::Status::IterationLimit) << s.briefReport();
    EXPECT_FALSE(s.succeeded());
    EXPECT_TRUE(std::isfinite(s.actuationCost));
    EXPECT_GE(s.actuationCost, 0.0);
    EXPECT_TRUE(std::isfinite(s.cost));
    expectWithinBounds(s, o);
    EXPECT_EQ(s.states.size(), 51u);
}

TEST(NmpcSolver, NumericalTroubleIsFlaggedNotThrown)
{
    // A model that produces NaN: the solver reports it and still returns defined input costs.
    class NanModel : public RoverModel
    {
    public:
        void step(const Eigen::Ref<const Eigen::VectorXd> &, const Eigen::Ref<const Eigen::VectorXd> &, double,
                  Eigen::Ref<Eigen::VectorXd> next) const override
        {
            next.setConstant(std::nan(""));
        }
    };
    errt::NmpcOptions o;
    o.horizon = 10;
    o.stateWeights = Eigen::VectorXd::Ones(5);
    o.inputWeights = o.inputRateWeights = Eigen::Vector2d(1, 1);
    o.inputReference = Eigen::Vector2d(0, 0);
    o.inputLowerBounds = Eigen::Vector2d(-1, -1);
    o.inputUpperBounds = Eigen::Vector2d(1, 1);
    o.hessian = errt::NmpcOptions::Hessian::LimitedMemory;
    errt::NmpcSolver solver(std::make_shared<NanModel>(), o);
    errt::NmpcSummary s;
    EXPECT_NO_THROW(s = solver.solve({{1, 0, 0}}, Eigen::VectorXd::Zero(5)));
    EXPECT_FALSE(s.succeeded()) << s.briefReport();
    EXPECT_TRUE(std::isfinite(s.actuationCost));
    EXPECT_TRUE(std::isfinite(s.cost));  // flagged: the largest double
}

TEST(NmpcSolver, AnotherPlatformNeedsNoSolverChange)
{
    // A rover with first derivatives only (quasi-Newton Hessian) and the default, dense sparsity.
    auto rover = std::make_shared<RoverModel>();
    EXPECT_THROW(errt::NmpcSolver(rover, errt::NmpcOptions()), errt::Exception);  // UAV-sized options
    errt::NmpcOptions o;
    o.horizon = 20;
    o.stateWeights.resize(5);
    o.stateWeights << 10, 10, 0, 0, 0;
    o.inputWeights = Eigen::Vector2d(1, 1);
    o.inputRateWeights = Eigen::Vector2d(1, 1);
    o.inputReference = Eigen::Vector2d(0, 0);
    o.inputLowerBounds = Eigen::Vector2d(-1, -0.5);
    o.inputUpperBounds = Eigen::Vector2d(1, 0.5);
    o.hessian = errt::NmpcOptions::Hessian::LimitedMemory;
    errt::NmpcSolver solver(rover, o);
    Eigen::VectorXd x0 = Eigen::VectorXd::Zero(5);
    x0[3] = 1.0;  // 1 m/s along +x
    const errt::NmpcSummary s = solver.solve(linePath({0, 0, 0}, Eigen::Vector3d::UnitX(), 0.5, 30), x0);
    EXPECT_TRUE(s.succeeded()) << s.briefReport();
    EXPECT_LT(s.actuationCost, 0.1);
    for (unsigned int j = 0; j < 20; ++j)
        EXPECT_NEAR(s.states[j][0], 0.5 * j, 0.05);
}

TEST(NmpcSolver, IpoptPrintsNothing)
{
    errt::NmpcSolver solver(uav());
    ::testing::internal::CaptureStdout();
    solver.solve(linePath({0, 0, 1}, Eigen::Vector3d::UnitX(), 0.75, 20), uav()->restState({0, 0, 1}));
    EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
}

TEST(NmpcSolver, SeparateSolversInSeparateThreads)
{
    // Two solvers, each used by one thread, must give the answers a single thread gives.
    std::vector<std::vector<Eigen::Vector3d>> paths;
    for (int k = 0; k < 6; ++k)
        paths.push_back(turnPath({0, 0, 1.5}, 0.75, 5 + 3 * k, 40));
    const Eigen::VectorXd x0 = uav()->restState({0, 0, 1.5});
    std::vector<double> expected;
    {
        errt::NmpcSolver solver(uav());
        for (const auto &p : paths)
            expected.push_back(solver.solve(p, x0).actuationCost);
    }
    std::vector<double> got[2];
    auto work = [&](int t) {
        errt::NmpcSolver solver(uav());
        for (int round = 0; round < 2; ++round)
            for (const auto &p : paths)
                got[t].push_back(solver.solve(p, x0).actuationCost);
    };
    std::thread a(work, 0), b(work, 1);
    a.join();
    b.join();
    for (int t = 0; t < 2; ++t)
    {
        ASSERT_EQ(got[t].size(), 2 * paths.size());
        for (std::size_t i = 0; i < got[t].size(); ++i)
            EXPECT_NEAR(got[t][i], expected[i % paths.size()], 1e-6 * expected[i % paths.size()]);
    }
}

TEST(NmpcSolver, StaysOnTheThreadThatMadeIt)
{
    // Ipopt 3.11 tags its objects from a thread-local counter: a solver used on another thread is refused.
    errt::NmpcSolver solver(uav());
    EXPECT_TRUE(solver.isOnItsThread());
    const std::vector<Eigen::Vector3d> path{{0, 0, 1.5}, {0.6, 0, 1.5}, {1.2, 0, 1.5}};
    const Eigen::VectorXd x0 = uav()->restState(path.front());
    std::string solveError, allError, optionsError;
    bool onIts = true;
    std::thread other([&] {
        onIts = solver.isOnItsThread();
        try
        {
            solver.solve(path, x0);
        }
        catch (const errt::Exception &e)
        {
            solveError = e.what();
        }
        try
        {
            solver.solveAll({&path, &path}, x0);
        }
        catch (const errt::Exception &e)
        {
            allError = e.what();
        }
        try
        {
            solver.setOptions(errt::NmpcOptions());
        }
        catch (const errt::Exception &e)
        {
            optionsError = e.what();
        }
    });
    other.join();
    EXPECT_FALSE(onIts);
    EXPECT_NE(solveError.find("NmpcSolver::solve: called on another thread"), std::string::npos) << solveError;
    EXPECT_NE(allError.find("NmpcSolver::solveAll: called on another thread"), std::string::npos) << allError;
    EXPECT_NE(optionsError.find("NmpcSolver::setOptions: called on another thread"), std::string::npos) << optionsError;
    EXPECT_TRUE(solver.solve(path, x0).succeeded());  // still usable on its own thread

    // A solver made on a thread that has ended is refused on a later thread, also where the system gives that
    // thread the ended one's std::thread::id.
    std::unique_ptr<errt::NmpcSolver> orphan;
    std::thread maker([&] { orphan = std::make_unique<errt::NmpcSolver>(uav()); });
    maker.join();
    bool later = true;
    std::thread user([&] { later = orphan->isOnItsThread(); });
    user.join();
    EXPECT_FALSE(later);
}

namespace
{
    /** Paths like one ERRT call's candidates: a shared trunk, branches turning up to 90 degrees, climbs, 10-50 points.
     */
    std::vector<std::vector<Eigen::Vector3d>> branchingPaths()
    {
        std::vector<std::vector<Eigen::Vector3d>> paths;
        for (int k = 0; k < 8; ++k)
        {
            std::vector<Eigen::Vector3d> p = linePath({0, 0, 1.5}, Eigen::Vector3d::UnitX(), 0.75, 3 + k);
            const double yaw = (k % 2 == 0 ? 1 : -1) * 0.2 * k;
            const Eigen::Vector3d d(std::cos(yaw), std::sin(yaw), k % 3 == 0 ? 0.3 : 0.0);
            const int n = 10 + 5 * k;
            while (static_cast<int>(p.size()) < n)
                p.push_back(p.back() + 0.75 * d.normalized());
            paths.push_back(p);
        }
        return paths;
    }
}  // namespace

TEST(NmpcSolver, SolveAllEqualsSolvingOneByOne)
{
    // Helper threads and their solvers give the cold solve's answer bit for bit, on every call, also after the
    // options change (the helpers follow them).
    const auto paths = branchingPaths();
    std::vector<const std::vector<Eigen::Vector3d> *> pointers;
    for (const auto &p : paths)
        pointers.push_back(&p);
    const Eigen::VectorXd x0 = uav()->restState({0, 0, 1.5});
    errt::NmpcOptions options;
    options.threads = 2;
    errt::NmpcSolver sequential(uav(), options);
    errt::NmpcSolver parallel(uav(), options);
    for (const unsigned int horizon : {50u, 30u})
    {
        options.horizon = horizon;
        sequential.setOptions(options);
        parallel.setOptions(options);
        for (int call = 0; call < 2; ++call)
        {
            const std::vector<errt::NmpcSummary> all = parallel.solveAll(pointers, x0);
            ASSERT_EQ(all.size(), paths.size());
            for (std::size_t i = 0; i < paths.size(); ++i)
            {
                sequential.clearWarmStart();
                const errt::NmpcSummary one = sequential.solve(paths[i], x0);
                EXPECT_EQ(all[i].status, one.status) << "path " << i;
                EXPECT_EQ(all[i].iterations, one.iterations) << "path " << i;
                EXPECT_EQ(all[i].actuationCost, one.actuationCost) << "path " << i << ", n_p " << horizon;
                EXPECT_EQ(all[i].cost, one.cost) << "path " << i;
                ASSERT_EQ(all[i].inputs.size(), horizon);
                EXPECT_EQ(all[i].inputs.back(), one.inputs.back());
            }
        }
    }
    const std::vector<const std::vector<Eigen::Vector3d> *> bad{&paths[0], nullptr};
    EXPECT_THROW(parallel.solveAll(bad, x0), errt::Exception);
    EXPECT_TRUE(parallel.solveAll({}, x0).empty());
}

TEST(NmpcSolver, TheParallelismFollowsTheOptionsNotTheMachine)
{
    // The evaluator's rounds are getParallelism() candidates wide: clamped to the hardware's threads, a one-core
    // machine solved other candidates than this one. More threads than cores (up to 31 cores; the bound is 64)
    // still give the one-by-one answers.
    errt::NmpcOptions options;
    options.threads =
        std::min(errt::NmpcOptions::kMaxThreads, 2 * std::max(1u, std::thread::hardware_concurrency()) + 1);
    errt::NmpcSolver wide(uav(), options);
    EXPECT_EQ(wide.getParallelism(), options.threads);
    options.linearSolver = errt::NmpcOptions::LinearSolver::Mumps;
    EXPECT_EQ(errt::NmpcSolver(uav(), options).getParallelism(), 1u);
    const auto paths = branchingPaths();
    std::vector<const std::vector<Eigen::Vector3d> *> pointers;
    for (const auto &p : paths)
        pointers.push_back(&p);
    const Eigen::VectorXd x0 = uav()->restState({0, 0, 1.5});
    const std::vector<errt::NmpcSummary> all = wide.solveAll(pointers, x0);
    errt::NmpcSolver one(uav(), errt::NmpcOptions());
    for (std::size_t i = 0; i < paths.size(); ++i)
    {
        one.clearWarmStart();
        EXPECT_EQ(all[i].actuationCost, one.solve(paths[i], x0).actuationCost) << "path " << i;
    }
}

TEST(NmpcSolver, FrontalAndMumpsAgreeOnTheActuationCost)
{
    // Two exact linear solvers behind the same Ipopt iterations: J_a agrees within the stated tolerance
    // (docs/nmpc.md: 1e-6 relative + 1e-6 absolute).
    errt::NmpcOptions frontal, mumps;
    mumps.linearSolver = errt::NmpcOptions::LinearSolver::Mumps;
    errt::NmpcSolver a(uav(), frontal), b(uav(), mumps);
    const Eigen::VectorXd x0 = uav()->restState({0, 0, 1.5});
    for (const auto &p : branchingPaths())
    {
        const errt::NmpcSummary sa = a.solve(p, x0), sb = b.solve(p, x0);
        ASSERT_TRUE(sa.succeeded()) << sa.briefReport();
        ASSERT_TRUE(sb.succeeded()) << sb.briefReport();
        EXPECT_NEAR(sa.actuationCost, sb.actuationCost, 1e-6 * sb.actuationCost + 1e-6);
        EXPECT_NEAR(sa.cost, sb.cost, 1e-6 * sb.cost + 1e-6);
    }
}

TEST(NmpcSolver, WarmStartGivesTheColdCostWithinTolerance)
{
    // A warm start from another path's solution (a shared prefix) and from the path's own solution reach the cold
    // solve's J_a within the stated tolerance (1e-6 relative + 1e-6 absolute).
    errt::NmpcSolver solver(uav());
    const Eigen::VectorXd x0 = uav()->restState({0, 0, 1.5});
    const auto paths = branchingPaths();
    std::vector<Eigen::VectorXd> previous;
    for (const auto &p : paths)
    {
        solver.clearWarmStart();
        const errt::NmpcSummary cold = solver.solve(p, x0);
        ASSERT_TRUE(cold.succeeded());
        const errt::NmpcSummary own = solver.solve(p, x0, cold.inputs);
        EXPECT_TRUE(own.warmStarted);
        EXPECT_NEAR(own.actuationCost, cold.actuationCost, 1e-6 * cold.actuationCost + 1e-6);
        if (!previous.empty())
        {
            const errt::NmpcSummary other = solver.solve(p, x0, previous);
            EXPECT_NEAR(other.actuationCost, cold.actuationCost, 1e-6 * cold.actuationCost + 1e-6);
        }
        previous = cold.inputs;
    }
}

TEST(NmpcSolver, ChangedIpoptOptionsTakeEffectOnASolverThatHasSolved)
{
    // Ipopt fixes its barrier update (and linear solver, scaling, ...) when it builds its algorithm; re-solving kept
    // the old one, so setOptions(adaptiveBarrier) had no effect on a solver that had solved, while solveAll's new
    // helper solvers did apply it (answers depending on which thread took a path).
    const Eigen::VectorXd x0 = uav()->restState({0, 0, 1.5});
    const auto path = turnPath({0, 0, 1.5}, 0.75, 20, 90);
    errt::NmpcOptions monotone, adaptive;
    adaptive.adaptiveBarrier = true;
    errt::NmpcSolver fresh(uav(), adaptive);
    const errt::NmpcSummary expected = fresh.solve(path, x0);
    errt::NmpcSolver reused(uav(), monotone);
    const errt::NmpcSummary before = reused.solve(path, x0);
    ASSERT_TRUE(before.succeeded()) << before.briefReport();
    reused.setOptions(adaptive);
    reused.clearWarmStart();
    const errt::NmpcSummary after = reused.solve(path, x0);
    EXPECT_EQ(after.iterations, expected.iterations);
    EXPECT_EQ(after.actuationCost, expected.actuationCost);
    EXPECT_NE(before.iterations == after.iterations && before.actuationCost == after.actuationCost, true)
        << "the two barrier updates should differ on this path";
    // An extra Ipopt option likewise: the adaptive barrier's oracle, which Ipopt also fixes when it builds its
    // algorithm (the only change; nlp_scaling_method none had no effect on this well-scaled problem).
    errt::NmpcOptions scaled = adaptive;
    scaled.ipoptOptions["mu_oracle"] = "probing";
    errt::NmpcSolver freshScaled(uav(), scaled);
    const errt::NmpcSummary expectedScaled = freshScaled.solve(path, x0);
    reused.setOptions(scaled);
    reused.clearWarmStart();
    const errt::NmpcSummary afterScaled = reused.solve(path, x0);
    EXPECT_EQ(afterScaled.iterations, expectedScaled.iterations);
    EXPECT_EQ(afterScaled.actuationCost, expectedScaled.actuationCost);
    EXPECT_NE(after.iterations == afterScaled.iterations && after.actuationCost == afterScaled.actuationCost, true)
        << "the oracle option should change this solve";
}

TEST(NmpcSolver, AWarmStartTakesItsMultipliersFromTheSolveItsInputsCameFrom)
{
    // The inputs of a warm start are those of the last successful solve; the multipliers were those of the last
    // solve of any kind (a failed one, or a solveAll cold solve of another path). Now both come from one solve: a
    // warm start after other paths' solves is the same as one right after its own solve.
    errt::NmpcOptions o;
    o.initialGuess = errt::NmpcOptions::InitialGuess::Previous;
    o.threads = 1;
    const Eigen::VectorXd x0 = uav()->restState({0, 0, 1.5});
    const auto path = turnPath({0, 0, 1.5}, 0.75, 15, 45);
    const auto other = linePath({0, 0, 1.5}, -Eigen::Vector3d::UnitY(), 0.75, 30);  // another way from the start
    errt::NmpcSolver direct(uav(), o), interleaved(uav(), o);
    direct.solve(path, x0);
    const errt::NmpcSummary expected = direct.solve(path, x0);
    interleaved.solve(path, x0);
    interleaved.solveAll({&other, &other}, x0);  // cold solves: they keep neither their inputs nor multipliers
    const errt::NmpcSummary warm = interleaved.solve(path, x0);
    ASSERT_TRUE(warm.warmStarted);
    EXPECT_EQ(warm.iterations, expected.iterations);
    EXPECT_EQ(warm.actuationCost, expected.actuationCost);
}

TEST(NmpcSolver, SwitchingFromMumpsToFrontalKeepsOtherMumpsSolversSafe)
{
    // Replacing a MUMPS-based algorithm destroys its MUMPS instance, which must not happen while another thread's
    // MUMPS solver runs (MUMPS's teardown is not thread-safe). One thread switches a solver back and forth while
    // another solves with MUMPS; the answers stay those of a lone solver (run under the sanitizers in CI).
    const Eigen::VectorXd x0 = uav()->restState({0, 0, 1.5});
    const auto paths = branchingPaths();
    errt::NmpcOptions mumps, frontal;
    mumps.linearSolver = errt::NmpcOptions::LinearSolver::Mumps;
    errt::NmpcSolver reference(uav(), mumps);
    std::vector<double> expected;
    for (const auto &p : paths)
        expected.push_back(reference.solve(p, x0).actuationCost);
    std::vector<double> got(paths.size());
    std::thread worker([&] {
        errt::NmpcSolver s(uav(), mumps);
        for (std::size_t i = 0; i < paths.size(); ++i)
            got[i] = s.solve(paths[i], x0).actuationCost;
    });
    errt::NmpcSolver switching(uav(), mumps);
    for (std::size_t i = 0; i < paths.size(); ++i)
    {
        switching.setOptions(i % 2 ? frontal : mumps);
        EXPECT_TRUE(switching.solve(paths[i], x0).succeeded());
    }
    worker.join();
    for (std::size_t i = 0; i < paths.size(); ++i)
        EXPECT_EQ(got[i], expected[i]) << "path " << i;
}
