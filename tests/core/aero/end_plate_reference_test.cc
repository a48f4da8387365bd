// Today's trailing-wake kernel J and end plate wake against their code of ed1c113
// (end_plate_reference.h): the invariants hoisted out of the loops (Struve nodes and
// denominators, the wing vortices' positions and strengths) must leave every bit as it was.
#include <cmath>

#include <gtest/gtest.h>

#include "core/aero/end_plate.h"
#include "core/aero/lifting_line_kernel.h"
#include "tests/core/aero/end_plate_reference.h"

namespace aeromu::aero::lifting_line {
namespace {

TEST(EndPlateReference, TrailingKernelJIsBitIdentical) {
  std::vector<double> p = {0.0, 1e-12, 39.999999, 40.0, 40.000001, 699.0, 701.0};
  for (int i = 0; i <= 600; ++i) p.push_back(1e-6 * std::pow(10.0, i / 60.0));  // 1e-6 .. 1e4
  for (double x : p) {
    const cd got = TrailingKernelJ(x), want = reference::ReferenceTrailingKernelJ(x);
    EXPECT_TRUE(got == want) << "p = " << x << ": " << got << " vs " << want;
  }
}

TEST(EndPlateReference, PlateJumpIsBitIdentical) {
  struct Case {
    double L, h, nu;
    WakeKernel kernel;
    int terms;
  };
  for (const Case& c : {Case{1.6, 0.105, 0.0, WakeKernel::kOscillatingTrailing, 7},
                        Case{1.6, 0.105, 3.7, WakeKernel::kOscillatingTrailing, 7},
                        Case{1.6, 0.7, 11.0, WakeKernel::kOscillatingTrailing, 9},
                        Case{2.0, 0.3, 1.2, WakeKernel::kPseudoSteady, 5}}) {
    auto got = EndPlateWake::Create(c.L, c.h, c.nu, c.kernel, c.terms);
    auto want = reference::ReferencePlateJump(c.L, c.h, c.nu, c.kernel, c.terms);
    ASSERT_TRUE(got.ok() && want.ok());
    ASSERT_EQ(got->plate_jump().rows(), want->rows());
    EXPECT_TRUE(got->plate_jump() == *want)
        << "h = " << c.h << ", nu = " << c.nu << ": differs by " << (got->plate_jump() - *want).cwiseAbs().maxCoeff();
  }
}

}  // namespace
}  // namespace aeromu::aero::lifting_line
