// Resuming a run from a checkpoint, in memory: saved at step K (where contacts carry a
// history), encoded, decoded and restored into a freshly set-up simulation, it must go on bit
// for bit as the run that never stopped, on any thread count.
#pragma once

#include <gtest/gtest.h>

#include <omp.h>

#include <cstring>
#include <variant>
#include <vector>

#include "io/checkpoint.hpp"
#include "simulation/setup.hpp"

namespace rdem::support {

inline bool sameBits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }

inline void expectSameState(const Simulation& a, const Simulation& b) {
  ASSERT_EQ(a.stepCount(), b.stepCount());
  ASSERT_EQ(a.time(), b.time());
  ASSERT_EQ(a.grains().size(), b.grains().size());
  for (int g = 0; g < a.grains().size(); ++g) {
    ASSERT_TRUE(sameBits(a.grains().position[g], b.grains().position[g])) << "grain " << g;
    ASSERT_TRUE(sameBits(a.grains().velocity[g], b.grains().velocity[g])) << "grain " << g;
    ASSERT_TRUE(sameBits(a.grains().angularMomentum[g], b.grains().angularMomentum[g])) << "grain " << g;
    ASSERT_EQ(std::memcmp(a.grains().orientation[g].coeffs().data(), b.grains().orientation[g].coeffs().data(), 32), 0);
    ASSERT_TRUE(sameBits(a.grains().force[g], b.grains().force[g])) << "grain " << g;
  }
  const auto& ca = a.grainContacts().contacts();
  const auto& cb = b.grainContacts().contacts();
  ASSERT_EQ(ca.size(), cb.size());
  for (size_t k = 0; k < ca.size(); ++k) ASSERT_TRUE(sameBits(ca[k].tangentialSpring, cb[k].tangentialSpring)) << k;
  ASSERT_EQ(a.boundaries().size(), b.boundaries().size());
  for (size_t k = 0; k < a.boundaries().size(); ++k)
    EXPECT_EQ(archivedFields(a.boundaries()[k]), archivedFields(b.boundaries()[k])) << "boundary " << k;
  EXPECT_EQ(a.neighborListBuilds(), b.neighborListBuilds());
}

/// `withHistory`: the law keeps tangential springs, which must then cross the checkpoint.
inline void expectResumeIsExact(const CaseDescription& c, int stepsBefore, int stepsAfter, int threadsAfter,
                                bool withHistory = true) {
  Simulation straight, first;
  setUpSimulation(c, straight);
  straight.initialize();
  setUpSimulation(c, first);
  first.initialize();
  // Checkpoint at a step where grains touch each other, so that springs cross it.
  while (first.stepCount() < stepsBefore || (first.grainContacts().size() == 0 && first.stepCount() < 4 * stepsBefore))
    first.step();
  ASSERT_GT(first.grainContacts().size(), 0u) << "no contact carries a history across the checkpoint";
  // Frictional contacts carry their springs across the checkpoint (else the forces after it
  // would differ): a law with history must have stretched some.
  bool stretched = false;
  for (const Contact& k : first.grainContacts().contacts()) stretched |= k.tangentialSpring.norm() > 0.0;
  EXPECT_EQ(stretched, withHistory) << first.grainContacts().size() << " grain contacts at the checkpoint";
  stepsBefore = static_cast<int>(first.stepCount());
  Checkpoint saved{"test", "{}", first.restartState(), {}};
  const Checkpoint read = decodeCheckpoint(encodeCheckpoint(saved), "memory");

  CaseDescription bare = c;
  bare.insertions.clear();
  bare.grains.clear();
  Simulation resumed;
  setUpSimulation(bare, resumed);
  resumed.restore(read.simulation);

  const int before = omp_get_max_threads();
  for (int n = 0; n < stepsBefore + stepsAfter; ++n) straight.step();
  omp_set_num_threads(threadsAfter);
  for (int n = 0; n < stepsAfter; ++n) resumed.step();
  omp_set_num_threads(before);
  expectSameState(straight, resumed);
}

}  // namespace rdem::support
