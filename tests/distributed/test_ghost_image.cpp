// The copy of an owner's grain a ghost takes (distributed/ghost_image.hpp): the image nearest
// to the ghost this rank's lists were built with. Closed forms in a cell of size (4, 3, 2):
//  - across a plain face, the position moves by a period and the velocity is unchanged;
//  - across a sheared face (offset 0.5, rate 0.2), the image above is at x + (0.5, 3, 0) and
//    moves at v + (0.2 x 3, 0, 0): the mean flow's velocity one period up; wrapping that
//    image back into the cell (what its owner did) gives the owner's state again;
//  - without periodic axes the state is the owner's.
#include <gtest/gtest.h>

#include "distributed/ghost_image.hpp"

namespace rdem {
namespace {

PeriodicLattice cell(double shear, double rate) {
  PeriodicLattice lattice;
  lattice.periodic = {true, true, true};
  lattice.size = Vec3(4.0, 3.0, 2.0);
  lattice.shear = shear;
  lattice.shearRate = rate;
  return lattice;
}

}  // namespace

TEST(GhostImage, AcrossAPlainFaceTheCopyMovesByAPeriodOnly) {
  Vec3 x(0.1, 1.0, 1.0), v(0.3, -0.2, 0.1);
  asImageNearestTo(cell(0.0, 0.0), Vec3(4.05, 1.0, 1.0), x, v);
  EXPECT_EQ(x, Vec3(4.1, 1.0, 1.0));
  EXPECT_EQ(v, Vec3(0.3, -0.2, 0.1));
}

TEST(GhostImage, AcrossAShearedFaceTheCopyIsTheImageAboveWithItsVelocity) {
  const PeriodicLattice lattice = cell(0.5, 0.2);
  const Vec3 owner(1.0, 0.1, 1.0), ownerVelocity(0.3, 0.0, 0.0);
  Vec3 x = owner, v = ownerVelocity;
  asImageNearestTo(lattice, Vec3(1.45, 3.05, 1.0), x, v);  // this rank's copy had not been wrapped
  EXPECT_EQ(x, Vec3(1.5, 3.1, 1.0));
  EXPECT_DOUBLE_EQ(v.x(), 0.3 + 0.2 * 3.0);
  EXPECT_EQ(v.y(), 0.0);
  EXPECT_TRUE(lattice.wrap(x).isApprox(owner, 1e-15));
  EXPECT_DOUBLE_EQ(lattice.wrapVelocity(x, v).x(), ownerVelocity.x());
  // Below the cell: the image n_y = -1, offset by -0.5 and moving at -0.6.
  x = Vec3(1.0, 2.9, 1.0);
  v = ownerVelocity;
  asImageNearestTo(lattice, Vec3(0.55, -0.05, 1.0), x, v);
  EXPECT_TRUE(x.isApprox(Vec3(0.5, -0.1, 1.0), 1e-15));
  EXPECT_DOUBLE_EQ(v.x(), 0.3 - 0.6);
}

TEST(GhostImage, WithoutPeriodicAxesTheCopyIsTheOwnersState) {
  Vec3 x(0.1, 1.0, 1.0), v(0.3, -0.2, 0.1);
  asImageNearestTo(PeriodicLattice{}, Vec3(40.0, -3.0, 1.0), x, v);
  EXPECT_EQ(x, Vec3(0.1, 1.0, 1.0));
  EXPECT_EQ(v, Vec3(0.3, -0.2, 0.1));
}

}  // namespace rdem
