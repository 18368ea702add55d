#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/types.hpp>

namespace rivage::changes {

// A change a person marked on one image of a registered pair: a polygon (a rectangle is a
// four-point polygon) in pixels of that image, a category, a note and a severity, and the 3D
// place it is attached to (through the camera pose and the shore map), so that it shows on
// the map and on other surveys' frames of the same place.
struct Annotation {
  int64_t id = 0;  // the project's annotation id (0 before it is stored)
  int64_t comparison = 0;
  int pair = -1;
  char image = 'a';                      // 'a' the reference, 'b' the target
  std::vector<Eigen::Vector2d> polygon;  // pixels (origin top left), at least 3 points
  int image_width = 0, image_height = 0;
  std::string category;  // kDefaultChangeCategories or a user's own (lower-case slug)
  std::string note;
  int severity = 1;                                        // 1 minor .. 3 major
  Eigen::Vector3d place = Eigen::Vector3d::Constant(NAN);  // local metres; NaN when unknown
  std::string survey;                                      // the survey of the annotated image
  int64_t frame_seq = -1;                                  // and its frame
  int64_t candidate = 0;  // the suggested candidate it was accepted from (0: drawn by hand)
  std::string author;
  std::string created_at;

  cv::Rect2d BoundingBox() const;
  double Area() const;  // of the polygon (shoelace), pixels²
};

// vegetation_growth, vegetation_loss, fallen_tree, object_added, object_removed, water_level,
// erosion, other. Users may add their own: any lower-case slug is accepted.
const std::vector<std::string>& DefaultChangeCategories();
// Whether `name` is a valid category name: [a-z][a-z0-9_]* (at most 40 characters).
bool IsValidCategoryName(std::string_view name);

// Parses "x,y x,y x,y ..." (pixels). Throws rivage::Error naming the point at fault.
std::vector<Eigen::Vector2d> ParsePolygon(std::string_view text);
// The inverse: "x,y x,y ..." with each number in its shortest exact form.
std::string PolygonToText(const std::vector<Eigen::Vector2d>& polygon);

// Throws rivage::Error naming the field: fewer than 3 points, points outside the image,
// category not a slug, severity not 1..3, image not a or b.
void ValidateAnnotation(const Annotation& annotation);

}  // namespace rivage::changes
