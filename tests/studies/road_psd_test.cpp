// ISO 8608 class values and the temporal PSD (../shared/reference/analytic/road_iso8608.md).
#include <gtest/gtest.h>

#include <numbers>

#include "cvm/studies/road_psd.hpp"

namespace CVM_TEST_NS {

TEST(RoadPsd, ClassMeansAreTheGeometricMeansNotTheUpperLimits) {
  EXPECT_DOUBLE_EQ(*cvm::studies::iso8608_class_mean('A'), 16e-6);
  EXPECT_DOUBLE_EQ(*cvm::studies::iso8608_class_mean('B'), 64e-6);
  EXPECT_DOUBLE_EQ(*cvm::studies::iso8608_class_mean('C'), 256e-6);
  EXPECT_DOUBLE_EQ(*cvm::studies::iso8608_class_mean('H'), 262144e-6);
  EXPECT_FALSE(cvm::studies::iso8608_class_mean('I'));
  // The factor-2 trap: the B upper limit (128e-6) is class C's lower limit, not class B's value.
  EXPECT_EQ(*cvm::studies::iso8608_class_of(64e-6), 'B');
  EXPECT_EQ(*cvm::studies::iso8608_class_of(127e-6), 'B');
  EXPECT_EQ(*cvm::studies::iso8608_class_of(128e-6), 'C');
  EXPECT_EQ(*cvm::studies::iso8608_class_of(20e-6), 'A');
}

TEST(RoadPsd, TemporalPsdIsSpatialPsdAtFOverVDividedByV) {
  const double gd = 64e-6, v = 80.0 / 3.6;
  // At n = n0 the spatial PSD is the class value; f = n0 V gives G_z = G_d(n0) / V.
  EXPECT_DOUBLE_EQ(cvm::studies::road_spatial_psd(gd, 0.1), gd);
  EXPECT_NEAR(cvm::studies::road_temporal_psd(gd, v, 0.1 * v), gd / v, 1e-18);
  // w = 2: the road velocity PSD (2 pi f)^2 G_z is white.
  const double white = 4 * std::numbers::pi * std::numbers::pi * 1.0 * cvm::studies::road_temporal_psd(gd, v, 1.0);
  EXPECT_NEAR(4 * std::numbers::pi * std::numbers::pi * 49.0 * cvm::studies::road_temporal_psd(gd, v, 7.0), white, 1e-12 * white);
}

}  // namespace CVM_TEST_NS
