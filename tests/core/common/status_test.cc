#include "core/common/status.h"

#include <gtest/gtest.h>

namespace aeromu {
namespace {

StatusOr<int> Half(int x) {
  if (x % 2) return InvalidArgument("Half: x = " + std::to_string(x) + " is odd");
  return x / 2;
}

Status Quarter(int x, int* out) {
  AEROMU_ASSIGN_OR_RETURN(const int h, Half(x));
  AEROMU_ASSIGN_OR_RETURN(*out, Half(h));
  return Status::Ok();
}

TEST(Status, PropagatesTheFirstErrorWithItsMessage) {
  int q = 0;
  EXPECT_TRUE(Quarter(8, &q).ok());
  EXPECT_EQ(q, 2);
  const Status s = Quarter(6, &q);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(s.message(), "Half: x = 3 is odd");
  EXPECT_EQ(s.ToString(), "INVALID_ARGUMENT: Half: x = 3 is odd");
}

TEST(StatusOr, OkStatusIsNotAValue) {
  const StatusOr<int> v(Status::Ok());
  EXPECT_FALSE(v.ok());
  EXPECT_EQ(v.status().code(), StatusCode::kInternal);
}

}  // namespace
}  // namespace aeromu
