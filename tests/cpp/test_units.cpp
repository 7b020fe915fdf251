#include <auvplan/units.hpp>
#include <gtest/gtest.h>

using namespace auvplan::units;

TEST(Units, KnotIsNauticalMilePerHour) {
    EXPECT_DOUBLE_EQ(knots_to_mps(1.0), 1852.0 / 3600.0);
    EXPECT_NEAR(knots_to_mps(5.5), 2.829444, 1e-6);
    EXPECT_DOUBLE_EQ(mps_to_knots(knots_to_mps(3.7)), 3.7);
}

TEST(Units, Degrees) {
    EXPECT_DOUBLE_EQ(deg_to_rad(180.0), kPi);
    EXPECT_NEAR(rad_to_deg(deg_to_rad(17.0)), 17.0, 1e-12);
}
