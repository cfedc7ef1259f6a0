#include "aerie/base/vec3.hpp"

#include <gtest/gtest.h>

namespace aerie {
namespace {

TEST(Vec3, CrossFollowsTheRightHandRule) {
  const Vec3 z = cross({1, 0, 0}, {0, 1, 0});
  EXPECT_EQ(z, (Vec3{0, 0, 1}));
}

TEST(Mat3, InverseTimesMatrixIsIdentity) {
  Mat3 a;
  a.m[0][0] = 2;
  a.m[0][1] = 1;
  a.m[1][1] = 3;
  a.m[1][2] = -1;
  a.m[2][0] = 0.5;
  a.m[2][2] = 4;
  const Mat3 p = inverse(a) * a;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(p(i, j), i == j ? 1.0 : 0.0, 1e-14);
}

TEST(Quat, EulerRoundTripsThroughTheMatrix) {
  const Vec3 e = euler_from_matrix(Quat::from_euler(0.3, -0.2, 2.5).to_matrix());
  EXPECT_NEAR(e.x, 0.3, 1e-14);
  EXPECT_NEAR(e.y, -0.2, 1e-14);
  EXPECT_NEAR(e.z, 2.5, 1e-14);
}

}  // namespace
}  // namespace aerie
