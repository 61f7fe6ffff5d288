#include <gtest/gtest.h>

#include "geometry/shape_generators.hpp"

using namespace rdem;

TEST(Shape, BoxHasEightVerticesTwelveEdgesSixFacesAndIsSolid) {
  Shape s = makeBox(Vec3(1, 2, 3), 0.1);
  EXPECT_EQ(s.vertexCount(), 8);
  EXPECT_EQ(s.edgeCount(), 12);
  EXPECT_EQ(s.faceCount(), 6);
  EXPECT_TRUE(s.solid);
}
