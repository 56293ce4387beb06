// Current profile. Reference: the case-format.md example profile, interpolated by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/core/errors.hpp"
#include "engine/environment/current_profile.hpp"

namespace fe = floatsweep::engine::environment;
namespace fm = floatsweep::model;

namespace {

fm::Current example() {
  fm::Current c;
  c.heading_deg = 150.0;
  c.profile = {{0.0, 1.0668}, {60.96, 1.0668}, {91.44, 0.0914}, {1828.8, 0.0914}};
  return c;
}

TEST(CurrentProfile, InterpolatesByHand) {
  const fe::CurrentProfile p(example());
  EXPECT_DOUBLE_EQ(p.speed_at_depth(0.0), 1.0668);
  EXPECT_DOUBLE_EQ(p.speed_at_depth(30.0), 1.0668);
  EXPECT_DOUBLE_EQ(p.speed_at_depth(60.96), 1.0668);
  EXPECT_NEAR(p.speed_at_depth(76.2), 0.5 * (1.0668 + 0.0914), 1e-15);         // mid-way
  EXPECT_NEAR(p.speed_at_depth(68.58), 0.75 * 1.0668 + 0.25 * 0.0914, 1e-15);  // a quarter
  EXPECT_DOUBLE_EQ(p.speed_at_depth(91.44), 0.0914);
  EXPECT_DOUBLE_EQ(p.speed_at_depth(1000.0), 0.0914);
  EXPECT_DOUBLE_EQ(p.speed_at_depth(5000.0), 0.0914);  // below the last point
  EXPECT_DOUBLE_EQ(p.speed_at_depth(-3.0), 1.0668);    // above the surface
}

TEST(CurrentProfile, VelocityFollowsTheHeadingAndUsesZUp) {
  const fe::CurrentProfile p(example());
  const double b = 150.0 * std::numbers::pi / 180.0;
  const auto v = p.velocity(-76.2);  // z = -76.2 m is 76.2 m deep
  const double s = 0.5 * (1.0668 + 0.0914);
  EXPECT_NEAR(v.x(), s * std::cos(b), 1e-15);
  EXPECT_NEAR(v.y(), s * std::sin(b), 1e-15);
  EXPECT_EQ(v.z(), 0.0);
  EXPECT_NEAR(p.velocity(4.0).norm(), 1.0668, 1e-15);  // above z = 0: the surface speed
}

TEST(CurrentProfile, ProfileNotStartingAtTheSurfaceAndEmpty) {
  fm::Current c;
  c.profile = {{10.0, 2.0}, {20.0, 1.0}};
  const fe::CurrentProfile p(c);
  EXPECT_DOUBLE_EQ(p.speed_at_depth(0.0), 2.0);
  EXPECT_DOUBLE_EQ(p.speed_at_depth(15.0), 1.5);
  EXPECT_DOUBLE_EQ(p.velocity(0.0).x(), 2.0);  // heading 0: along +x
  const fe::CurrentProfile none{fm::Current{}};
  EXPECT_TRUE(none.empty());
  EXPECT_EQ(none.velocity(-5.0), floatsweep::core::Vec3::Zero());
  c.profile = {{10.0, 2.0}, {10.0, 1.0}};
  EXPECT_THROW(fe::CurrentProfile{c}, floatsweep::core::InputError);
}

}  // namespace
