#include "core/geometry/landmark_class.h"

#include <gtest/gtest.h>

#include "core/util/error.h"

namespace rivage {
namespace {

TEST(LandmarkClass, NamesRoundTrip) {
  for (LandmarkClass cls :
       {LandmarkClass::kUnknown, LandmarkClass::kShore, LandmarkClass::kWater, LandmarkClass::kSky})
    EXPECT_EQ(LandmarkClassFromName(LandmarkClassName(cls)), cls);
  EXPECT_STREQ(LandmarkClassName(LandmarkClass::kShore), "shore");
  EXPECT_FALSE(LandmarkClassFromName("tree").has_value());
  EXPECT_FALSE(LandmarkClassFromName("Shore").has_value());  // the files' spelling only
}

TEST(LandmarkClass, ThePapersRuleAtItsThresholds) {
  const LandmarkRule rule;
  EXPECT_EQ(ClassifyLandmark({0, 10, 1.5}, 10, rule), LandmarkClass::kShore);
  EXPECT_EQ(ClassifyLandmark({0, 10, -0.29}, 10, rule), LandmarkClass::kShore);  // the bank
  EXPECT_EQ(ClassifyLandmark({0, 10, -0.31}, 10, rule), LandmarkClass::kWater);
  EXPECT_EQ(ClassifyLandmark({0, 10, 29.9}, 149, rule), LandmarkClass::kShore);
  EXPECT_EQ(ClassifyLandmark({0, 10, 30.1}, 10, rule), LandmarkClass::kSky);
  EXPECT_EQ(ClassifyLandmark({0, 10, 1.0}, 151, rule), LandmarkClass::kSky);
  // Water wins over distance: a far reflection is still in the water.
  EXPECT_EQ(ClassifyLandmark({0, 10, -2.0}, 500, rule), LandmarkClass::kWater);
  LandmarkRule bad;
  bad.sky_above_z = -1;
  try {
    bad.Check();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "landmark rule: sky_above_z must be above water_below_z");
  }
}

}  // namespace
}  // namespace rivage
