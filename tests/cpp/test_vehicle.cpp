#include <auvplan/vehicle.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using auvplan::Vehicle;

TEST(Vehicle, PaperLimits) {
    const Vehicle v = Vehicle::paper();
    EXPECT_NEAR(v.speed, 5.5 * 1852.0 / 3600.0, 1e-12);
    EXPECT_NEAR(v.surge_max, 5.25 * 1852.0 / 3600.0, 1e-12);
    EXPECT_NEAR(v.sway_max, 0.97 * 1852.0 / 3600.0, 1e-12);
    EXPECT_NEAR(v.pitch_max, 20.0 * M_PI / 180.0, 1e-12);
    EXPECT_NEAR(v.yaw_rate_max, 17.0 * M_PI / 180.0, 1e-12);
    EXPECT_TRUE(std::isinf(v.crab_angle_max));
    EXPECT_NO_THROW(v.validate());
}

TEST(Vehicle, UnconstrainedHasNoLimits) {
    const Vehicle v = Vehicle::unconstrained(1.5);
    EXPECT_EQ(v.speed, 1.5);
    for (double limit : {v.surge_max, v.sway_max, v.pitch_max, v.yaw_rate_max, v.crab_angle_max})
        EXPECT_TRUE(std::isinf(limit));
}

TEST(Vehicle, ValidationNamesTheField) {
    Vehicle v;
    v.speed = -1.0;
    try {
        v.validate();
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("speed = -1"), std::string::npos) << e.what();
    }
    v = Vehicle{};
    v.pitch_max = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(v.validate(), std::invalid_argument);
    EXPECT_THROW(Vehicle::unconstrained(0.0), std::invalid_argument);
}
