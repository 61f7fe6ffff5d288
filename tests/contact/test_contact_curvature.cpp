// R* of the elementary contacts (contact/contact_curvature.hpp) against Hertz's relative
// curvatures (Johnson 1985, section 4.2): two equal crossed cylinders at angle phi give
// R / sin(phi) (R at right angles, the sphere's own value), a sphere on a cylinder of the same
// radius sqrt(R/2 R) = R / sqrt(2), and a sphere on a flat face R.
#include <gtest/gtest.h>

#include <cmath>

#include "contact/contact_curvature.hpp"
#include "geometry/math.hpp"

using namespace rdem;

TEST(ContactCurvature, CrossedCylindersFollowHertzsRelativeCurvatures) {
  const double r = 0.3;
  EXPECT_NEAR(crossedCylindersRadius(r, r, 1.0), r, 1e-15);
  for (double phi : {0.2, 0.5, 1.0, 1.4})
    EXPECT_NEAR(crossedCylindersRadius(r, r, std::sin(phi)), r / std::sin(phi), 1e-12 * r) << phi;
  // Unequal radii at right angles: principal relative radii ri and rj, R* = sqrt(ri rj).
  EXPECT_NEAR(crossedCylindersRadius(0.2, 0.8, 1.0), std::sqrt(0.2 * 0.8), 1e-12);
  // Nearly parallel: floored at the line-contact sine.
  EXPECT_NEAR(crossedCylindersRadius(r, r, 1e-6), r / kLineContactSine, 1e-9);
}
