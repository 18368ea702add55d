#include "core/changes/annotation.h"

#include <gtest/gtest.h>

#include "core/util/error.h"

namespace rivage {
namespace {

changes::Annotation Box() {
  changes::Annotation a;
  a.comparison = 1;
  a.pair = 0;
  a.polygon = changes::ParsePolygon("100,100 200,100  200,180 100,180");
  a.image_width = 352;
  a.image_height = 240;
  a.category = "fallen_tree";
  return a;
}

TEST(Annotation, PolygonParsesAndMeasures) {
  const changes::Annotation a = Box();
  ASSERT_EQ(a.polygon.size(), 4u);
  EXPECT_EQ(a.polygon[2], Eigen::Vector2d(200, 180));
  EXPECT_DOUBLE_EQ(a.Area(), 8000);
  EXPECT_EQ(a.BoundingBox(), cv::Rect2d(100, 100, 100, 80));
  EXPECT_NO_THROW(changes::ValidateAnnotation(a));
}

TEST(Annotation, ErrorsNameWhatIsWrong) {
  try {
    changes::ParsePolygon("1,2 3;4 5,6");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "polygon: point 2 '3;4' is not x,y");
  }
  changes::Annotation a = Box();
  a.polygon[1].x() = 400;
  try {
    changes::ValidateAnnotation(a);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "annotation: polygon point 2 (400, 100) is outside the 352x240 image");
  }
  a = Box();
  a.severity = 4;
  EXPECT_THROW(changes::ValidateAnnotation(a), Error);
  a = Box();
  a.category = "Fallen Tree";
  EXPECT_THROW(changes::ValidateAnnotation(a), Error);
  a.category = "beaver_dam";  // a user's own category
  EXPECT_NO_THROW(changes::ValidateAnnotation(a));
  a.polygon.resize(2);
  EXPECT_THROW(changes::ValidateAnnotation(a), Error);
}

TEST(Annotation, DefaultCategoriesAreValidNames) {
  ASSERT_EQ(changes::DefaultChangeCategories().size(), 8u);
  for (const std::string& c : changes::DefaultChangeCategories())
    EXPECT_TRUE(changes::IsValidCategoryName(c)) << c;
}

}  // namespace
}  // namespace rivage
