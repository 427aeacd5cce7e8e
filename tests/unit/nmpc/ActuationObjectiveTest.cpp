#include "NmpcTestPaths.h"

#include <errt/Exception.h>
#include <errt/nmpc/UavModel.h>
#include <errt/objectives/ActuationObjective.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <gtest/gtest.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    ob::SpaceInformationPtr realVectorSpace(unsigned int dim = 3)
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(dim);
        space->setBounds(-100, 100);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setup();
        return si;
    }

    og::PathGeometric toPath(const ob::SpaceInformationPtr &si, const std::vector<Eigen::Vector3d> &points)
    {
        og::PathGeometric path(si);
        const errt::StatePosition position(*si->getStateSpace());
        ob::State *s = si->allocState();
        for (const Eigen::Vector3d &p : points)
        {
            position.setPosition(s, p);
            path.append(s);
        }
        si->freeState(s);
        return path;
    }
}  // namespace

TEST(ActuationObjective, PerMotionCostsAreZero)
{
    auto si = realVectorSpace();
    const errt::UavModel model;
    errt::ActuationObjective objective(si, model.restState({0, 0, 1}));
    ob::State *a = si->allocState(), *b = si->allocState();
    a->as<ob::RealVectorStateSpace::StateType>()->values[0] = 0;
    b->as<ob::RealVectorStateSpace::StateType>()->values[0] = 5;
    EXPECT_EQ(objective.motionCost(a, b).value(), 0.0);
    EXPECT_EQ(objective.stateCost(a).value(), 0.0);
    EXPECT_TRUE(objective.isCostEquivalentTo(objective.motionCost(a, b), objective.identityCost()));
    si->freeState(a);
    si->freeState(b);
}

TEST(ActuationObjective, PathActuationIsTheSolversJa)
{
    const std::vector<Eigen::Vector3d> points = errt::test::turnPath({0, 0, 1}, 0.75, 10, 30);
    auto model = std::make_shared<errt::UavModel>();
    const Eigen::VectorXd x0 = model->restState(points[0]);
    const double expected = errt::NmpcSolver(model).solve(points, x0).actuationCost;

    auto si = realVectorSpace();
    auto solver = std::make_shared<errt::NmpcSolver>(model);
    errt::ActuationObjective objective(si, solver, x0);
    const og::PathGeometric path = toPath(si, points);
    EXPECT_NEAR(objective.pathActuation(path).value(), expected, 1e-6 * expected);
    const errt::NmpcSummary s = objective.solvePath(path);
    EXPECT_TRUE(s.succeeded());
    EXPECT_NEAR(objective.solvePath(path, s.inputs).actuationCost, expected, 1e-5 * expected);

    // The same through SE3 states.
    auto se3 = std::make_shared<ob::SE3StateSpace>();
    ob::RealVectorBounds bounds(3);
    bounds.setLow(-100);
    bounds.setHigh(100);
    se3->setBounds(bounds);
    auto siSe3 = std::make_shared<ob::SpaceInformation>(se3);
    siSe3->setup();
    errt::ActuationObjective objectiveSe3(siSe3, solver, x0);
    EXPECT_NEAR(objectiveSe3.pathActuation(toPath(siSe3, points)).value(), expected, 1e-6 * expected);
}

TEST(ActuationObjective, ResamplesAtTheReferenceSpacing)
{
    auto si = realVectorSpace();
    errt::ActuationObjective objective(si, errt::UavModel().restState({0, 0, 1}));
    const og::PathGeometric path = toPath(si, {{0, 0, 1}, {3, 0, 1}, {3, 1.6, 1}});
    EXPECT_EQ(objective.referencePositions(path).size(), 3u);
    objective.setReferenceSpacing(0.75);
    const std::vector<Eigen::Vector3d> r = objective.referencePositions(path);
    ASSERT_EQ(r.size(), 8u);  // 0, 0.75, ..., 4.5 and the end at 4.6
    for (std::size_t i = 0; i + 1 < r.size(); ++i)
        EXPECT_NEAR((r[i + 1] - r[i]).norm(), i + 2 < r.size() ? 0.75 : 0.1, 1e-9);
    EXPECT_LT((r.back() - Eigen::Vector3d(3, 1.6, 1)).norm(), 1e-12);
    EXPECT_THROW(objective.setReferenceSpacing(-1), errt::Exception);
    // A spacing tiny against the path gives the n_p references the solver uses (once 46 million points, and
    // 1e-17 m never ended), and the solve still works.
    const unsigned int horizon = objective.getSolver()->getOptions().horizon;
    for (const double tiny : {1e-7, 1e-17})
    {
        objective.setReferenceSpacing(tiny);
        const std::vector<Eigen::Vector3d> few = objective.referencePositions(path);
        EXPECT_EQ(few.size(), horizon) << tiny;
    }
    EXPECT_TRUE(objective.solvePath(path).succeeded());
}

TEST(ActuationObjective, RejectsBadInput)
{
    const Eigen::VectorXd x0 = errt::UavModel().restState({0, 0, 1});
    EXPECT_THROW(errt::ActuationObjective(realVectorSpace(2), x0), errt::Exception);
    EXPECT_THROW(errt::ActuationObjective(realVectorSpace(), Eigen::VectorXd::Zero(3)), errt::Exception);
    errt::ActuationObjective objective(realVectorSpace(), x0);
    EXPECT_THROW(objective.pathActuation(og::PathGeometric(objective.getSpaceInformation())), errt::Exception);
}
