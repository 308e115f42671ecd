// System B's fast RCAC block (fast/.../magnetic/rcac_block.hpp), beyond what the closed-loop
// comparisons with the reference path show: it allocates nothing per step.
#include <gtest/gtest.h>

#include "malloc_counter.hpp"

#include "rcac/common/noise.hpp"
#include "rcac/fast/systems/magnetic/rcac_block.hpp"

#include <Eigen/Dense>

namespace {

using namespace rcac;

#ifdef RCAC_COUNT_MALLOC
// System B's fast RCAC block (fast/.../magnetic/rcac_block.hpp): after construction, a step with
// the default B-3 reading allocates nothing, averaged (90 × 90) and decentralized (30 × 30) alike.
TEST(FastMagneticRcac, BlockStepDoesNotAllocate) {
  NoiseStream rng{12345};
  for (const bool averaged : {true, false}) {
    const int l_u = averaged ? 3 : 1, l_z = averaged ? 6 : 2;
    rcac::magnetic::Parameters p;  // n_c = 10, q_g = 1, newest
    fast::magnetic::RcacBlock block(l_u, l_z, p, 561);
    const Eigen::VectorXd R_Z = Eigen::VectorXd::Constant(l_z, 1e-5), R_U = Eigen::VectorXd::Constant(l_u, 1e-4);
    Eigen::VectorXd z(l_z);
    Eigen::MatrixXd H(l_z, l_u);
    long allocations = 0;
    for (int k = 0; k < 50; ++k) {
      for (int i = 0; i < l_z; ++i) z(i) = rng.next_gaussian();
      for (int i = 0; i < l_z; ++i)
        for (int j = 0; j < l_u; ++j) H(i, j) = rng.next_gaussian();
      const long before = g_malloc_calls;
      const fast::magnetic::Input u = block.step(z, H, R_Z, R_U);
      allocations += g_malloc_calls - before;
      ASSERT_TRUE(u.allFinite());
    }
    EXPECT_EQ(allocations, 0) << (averaged ? "averaged" : "decentralized");
    EXPECT_GT(block.Theta().cwiseAbs().maxCoeff(), 0.0);  // the steps updated Θ
  }
}
#endif

}  // namespace
