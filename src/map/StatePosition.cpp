#include <errt/map/StatePosition.h>

#include <errt/Exception.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

errt::StatePosition::StatePosition(const ompl::base::StateSpace &space)
{
    if (dynamic_cast<const ompl::base::SE3StateSpace *>(&space) != nullptr)
        kind_ = Kind::SE3;
    else if (dynamic_cast<const ompl::base::RealVectorStateSpace *>(&space) != nullptr && space.getDimension() == 3)
        kind_ = Kind::RealVector3;
    else
        throw Exception("StatePosition: state space '" + space.getName() +
                        "' is neither RealVectorStateSpace(3) nor SE3StateSpace");
}

Eigen::Vector3d errt::StatePosition::position(const ompl::base::State *state) const
{
    if (kind_ == Kind::SE3)
    {
        const auto *s = state->as<ompl::base::SE3StateSpace::StateType>();
        return {s->getX(), s->getY(), s->getZ()};
    }
    const double *v = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    return {v[0], v[1], v[2]};
}

void errt::StatePosition::setPosition(ompl::base::State *state, const Eigen::Vector3d &p) const
{
    if (kind_ == Kind::SE3)
    {
        state->as<ompl::base::SE3StateSpace::StateType>()->setXYZ(p.x(), p.y(), p.z());
        return;
    }
    double *v = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    v[0] = p.x();
    v[1] = p.y();
    v[2] = p.z();
}

errt::Bounds errt::StatePosition::positionBounds(const ompl::base::StateSpace &space) const
{
    // The kind is checked again: another space than the one given at construction is an error, not a bad cast.
    const auto *se3 = dynamic_cast<const ompl::base::SE3StateSpace *>(&space);
    const auto *rv = dynamic_cast<const ompl::base::RealVectorStateSpace *>(&space);
    if (kind_ == Kind::SE3 ? se3 == nullptr : (rv == nullptr || space.getDimension() != 3))
        throw Exception("StatePosition::positionBounds: state space '" + space.getName() +
                        "' is not of the kind this StatePosition was made for");
    const ompl::base::RealVectorBounds &b = se3 != nullptr ? se3->getBounds() : rv->getBounds();
    Bounds bounds;
    for (int i = 0; i < 3; ++i)
    {
        bounds.min[i] = b.low.at(static_cast<std::size_t>(i));
        bounds.max[i] = b.high.at(static_cast<std::size_t>(i));
    }
    return bounds;
}
