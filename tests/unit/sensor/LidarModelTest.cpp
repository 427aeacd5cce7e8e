#include "sensor/ReferenceVisibility.h"

#include <errt/Exception.h>
#include <errt/sensor/LidarModel.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

using Eigen::Vector3d;
using errt::LidarModel;

namespace
{
    const double kPi = 3.14159265358979323846;
    const double kNan = std::numeric_limits<double>::quiet_NaN();
    const double kInf = std::numeric_limits<double>::infinity();

    /** Expect construction to throw errt::Exception whose message contains @p needle. */
    void expectBad(double r, double fov, double l, const std::string &needle)
    {
        try
        {
            LidarModel m(r, fov, l);
            ADD_FAILURE() << "no exception for r " << r << " fov " << fov << " l " << l;
        }
        catch (const errt::Exception &e)
        {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    }
}  // namespace

TEST(LidarModel, DefaultsAreThePapers)
{
    const LidarModel m;
    EXPECT_DOUBLE_EQ(m.range(), 6.0);
    EXPECT_DOUBLE_EQ(m.verticalFov(), 32.0 * kPi / 180.0);
    EXPECT_DOUBLE_EQ(m.arraySize(), 0.1);
    EXPECT_EQ(m.name(), "lidar");
}

TEST(LidarModel, HorizontalRangeIsACylinder)
{
    const LidarModel m(6.0, 32.0 * kPi / 180.0, 0.1);
    const Vector3d s(1, 2, 3);
    EXPECT_TRUE(m.inView(s, s + Vector3d(6.0, 0, 0)));
    EXPECT_TRUE(m.inView(s, s + Vector3d(0, -6.0, 0)));
    EXPECT_FALSE(m.inView(s, s + Vector3d(6.001, 0, 0)));
    EXPECT_FALSE(m.inView(s, s + Vector3d(4.3, 4.3, 0)));  // hypot 6.08
    EXPECT_TRUE(m.inView(s, s + Vector3d(4.2, 4.2, 0)));   // hypot 5.94
    // Range is horizontal: at rho = 6 the view reaches 6 tan(16 deg) + 0.05 = 1.770 m up, slant distance > 6.
    EXPECT_TRUE(m.inView(s, s + Vector3d(6.0, 0, 1.76)));
    EXPECT_FALSE(m.inView(s, s + Vector3d(6.0, 0, 1.78)));
}

TEST(LidarModel, VerticalFieldOfViewCone)
{
    const double fov = 32.0 * kPi / 180.0;
    const LidarModel m(6.0, fov, 0.1);
    const Vector3d s(0, 0, 0);
    for (const double rho : {0.5, 1.0, 3.0, 5.5})
    {
        const double h = rho * std::tan(fov / 2) + 0.05;
        EXPECT_TRUE(m.inView(s, Vector3d(rho, 0, h - 1e-9)));
        EXPECT_TRUE(m.inView(s, Vector3d(0, rho, -(h - 1e-9))));
        EXPECT_FALSE(m.inView(s, Vector3d(rho, 0, h + 1e-9)));
        EXPECT_FALSE(m.inView(s, Vector3d(0, -rho, -(h + 1e-9))));
    }
    // Straight above or below the sensor: out of view except within the array's half size.
    EXPECT_FALSE(m.inView(s, Vector3d(0, 0, 1.0)));
    EXPECT_TRUE(m.inView(s, Vector3d(0, 0, 0.049)));
    EXPECT_FALSE(m.inView(s, Vector3d(0, 0, -0.051)));
}

TEST(LidarModel, ArraySizeWidensTheViewNearTheSensor)
{
    const double fov = 32.0 * kPi / 180.0;
    const LidarModel thin(6.0, fov, 0.0), wide(6.0, fov, 0.1);
    const Vector3d s(0, 0, 0);
    EXPECT_TRUE(thin.inView(s, Vector3d(0, 0, 0)));
    EXPECT_FALSE(thin.inView(s, Vector3d(0, 0, 0.01)));
    EXPECT_TRUE(wide.inView(s, Vector3d(0, 0, 0.01)));
    // rho = 1: thin reaches 0.2867, wide 0.3367.
    EXPECT_FALSE(thin.inView(s, Vector3d(1, 0, 0.3)));
    EXPECT_TRUE(wide.inView(s, Vector3d(1, 0, 0.3)));
}

TEST(LidarModel, NonFiniteInputIsNeverInView)
{
    const LidarModel m;
    EXPECT_FALSE(m.inView(Vector3d(kNan, 0, 0), Vector3d(1, 0, 0)));
    EXPECT_FALSE(m.inView(Vector3d(0, 0, 0), Vector3d(1, kNan, 0)));
    EXPECT_FALSE(m.inView(Vector3d(0, 0, 0), Vector3d(1, 0, kNan)));
    EXPECT_FALSE(m.inView(Vector3d(0, 0, 0), Vector3d(kInf, 0, 0)));
}

TEST(LidarModel, BoundsAndSpansContainTheViewAndSpansAreExact)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-8.0, 8.0), uz(-4.0, 4.0);
    for (const double fov : {0.2, 32.0 * kPi / 180.0, 2.0, 3.1})
    {
        const LidarModel m(6.0, fov, 0.3);
        const errt::test::ReferenceLidar ref{6.0, fov, 0.3};
        const Vector3d s(0.3, -0.2, 1.1);
        const errt::Bounds box = m.viewBounds(s);
        for (int k = 0; k < 4000; ++k)
        {
            const Vector3d p = s + Vector3d(u(rng), u(rng), fov > 3 ? 10 * uz(rng) : uz(rng));
            const bool in = m.inView(s, p);
            double zLo = 0, zHi = 0;
            const bool span = m.viewSpan(p.x() - s.x(), p.y() - s.y(), zLo, zHi);
            ASSERT_EQ(in, span && p.z() - s.z() >= zLo && p.z() - s.z() <= zHi) << p.transpose();
            ASSERT_EQ(in, ref(s, p)) << p.transpose();
            if (in)
            {
                ASSERT_TRUE(box.contains(p)) << p.transpose();
            }
        }
    }
}

TEST(LidarModel, BadParametersGiveClearErrors)
{
    const double fov = 0.5;
    expectBad(-1.0, fov, 0.1, "range r_s");
    expectBad(0.0, fov, 0.1, "range r_s");
    expectBad(kNan, fov, 0.1, "range r_s");
    expectBad(kInf, fov, 0.1, "range r_s");
    expectBad(6.0, 0.0, 0.1, "(0, pi)");
    expectBad(6.0, -0.2, 0.1, "(0, pi)");
    expectBad(6.0, kPi, 0.1, "(0, pi)");
    expectBad(6.0, 4.0, 0.1, "(0, pi)");
    expectBad(6.0, kNan, 0.1, "theta_s");
    expectBad(6.0, fov, -0.1, "array size l_s");
    expectBad(6.0, fov, kNan, "array size l_s");
    EXPECT_NO_THROW(LidarModel(6.0, fov, 0.0));
    EXPECT_NO_THROW(LidarModel(0.01, 3.14, 10.0));
}
