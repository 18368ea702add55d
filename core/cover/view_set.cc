#include "core/cover/view_set.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <unordered_map>

#include "core/cover/set_cover.h"
#include "core/util/error.h"
#include "core/util/text.h"
#include "core/util/timer.h"

namespace rivage::cover {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

Eigen::Vector2d Horizontal(const Eigen::Vector3d& v) {
  const Eigen::Vector2d h(v.x(), v.y());
  const double n = h.norm();
  return n > 1e-12 ? Eigen::Vector2d(h / n) : Eigen::Vector2d::UnitX();
}

// Why a frame cannot give a view (checked in this order).
enum class FrameReject : uint8_t { kNone, kCameraMoving, kImageMissing, kMotionBlur };

FrameReject RejectionOf(const Frame& f, const ViewSetOptions& options) {
  if (f.flags & (kFlagCameraMoving | kFlagTiltUnset)) return FrameReject::kCameraMoving;
  if (f.flags & kFlagImageMissing) return FrameReject::kImageMissing;
  if (!(std::abs(f.omega) <= options.max_yaw_rate)) return FrameReject::kMotionBlur;
  return FrameReject::kNone;
}

// The poses of one survey: per frame its footprint, why it is rejected, and the shore cells
// it observes (sorted cell ids; empty when rejected).
struct SurveyViews {
  std::vector<CameraFootprint> footprints;
  std::vector<FrameReject> reject;
  std::vector<std::vector<int>> cells;
  std::unordered_map<seq_t, frame_t> frame_of_seq;
  bool from_slam = false;
};

SurveyViews MakeViews(const Survey& survey, const slam::SlamMap* slam,
                      const ViewSetOptions& options) {
  SurveyViews v;
  std::unordered_map<seq_t, const slam::SlamPoseRow*> slam_pose;
  if (slam != nullptr && options.use_slam_poses)
    for (const slam::SlamPoseRow& p : slam->poses) slam_pose[p.seq] = &p;
  const size_t n = survey.frames.size();
  v.footprints.resize(n);
  v.reject.resize(n);
  v.cells.resize(n);
  v.frame_of_seq.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const Frame& f = survey.frames[i];
    v.frame_of_seq.emplace(f.seq, static_cast<frame_t>(i));
    const auto it = slam_pose.find(f.seq);
    v.footprints[i] = FootprintOf(survey, f, it == slam_pose.end() ? nullptr : it->second);
    v.reject[i] = RejectionOf(f, options);
  }
  v.from_slam = slam != nullptr;
  return v;
}

// A dense raster over the poses' surroundings: cell (ix, iy) covers
// [origin + ix * cell, origin + (ix + 1) * cell) east, the same north.
class Grid {
 public:
  Grid(const Eigen::Vector2d& min, const Eigen::Vector2d& max, double cell) : cell_(cell) {
    origin_ = min;
    const double w = std::ceil((max.x() - min.x()) / cell) + 1;
    const double h = std::ceil((max.y() - min.y()) / cell) + 1;
    // 64 M cells (256 MB of ids): a survey spread over ~8 km at 1 m is a position error.
    if (!(w * h <= 64e6))
      throw Error(
          StringPrintf("view set: the poses span %.0f x %.0f m, too large for %.2f m "
                       "cells (wrong positions, or raise cell_size_m)",
                       max.x() - min.x(), max.y() - min.y(), cell));
    width_ = static_cast<int>(w);
    height_ = static_cast<int>(h);
    ids_.assign(static_cast<size_t>(width_) * height_, -1);
  }
  bool Index(const Eigen::Vector2d& p, int* ix, int* iy) const {
    const double fx = std::floor((p.x() - origin_.x()) / cell_);
    const double fy = std::floor((p.y() - origin_.y()) / cell_);
    if (!(fx >= 0 && fy >= 0 && fx < width_ && fy < height_)) return false;
    *ix = static_cast<int>(fx);
    *iy = static_cast<int>(fy);
    return true;
  }
  Eigen::Vector2d Center(int ix, int iy) const {
    return origin_ + cell_ * Eigen::Vector2d(ix + 0.5, iy + 0.5);
  }
  int& Id(int ix, int iy) { return ids_[static_cast<size_t>(iy) * width_ + ix]; }
  int width() const { return width_; }
  int height() const { return height_; }
  double cell() const { return cell_; }

 private:
  Eigen::Vector2d origin_;
  double cell_;
  int width_ = 0;
  int height_ = 0;
  std::vector<int> ids_;  // -1, or the shore cell's index
};

// Marks the shore of one survey into `count` (per grid cell): its SLAM shore landmarks, or
// without SLAM the line of its accepted cameras' axis points d metres out.
void RasteriseShore(const SurveyViews& views, const slam::SlamMap* slam,
                    const ViewSetOptions& options, const Grid& grid, std::vector<int>* count,
                    std::vector<int>* line) {
  int ix, iy;
  if (slam != nullptr) {
    for (const slam::SlamLandmarkRow& l : slam->landmarks) {
      if (l.cls != LandmarkClass::kShore) continue;
      if (grid.Index(l.point.head<2>(), &ix, &iy)) ++(*count)[iy * grid.width() + ix];
    }
    return;
  }
  const double d = options.shore_distance_m;
  const double step = 0.5 * grid.cell();
  bool have_previous = false;
  Eigen::Vector2d previous = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < views.footprints.size(); ++i) {
    if (views.reject[i] != FrameReject::kNone) continue;
    const Eigen::Vector2d p = views.footprints[i].AxisPoint(d);
    const double gap = have_previous ? (p - previous).norm() : 0.0;
    const int samples = have_previous && gap <= options.shore_line_max_gap_m
                            ? static_cast<int>(std::ceil(gap / step))
                            : 0;
    for (int s = 0; s <= samples; ++s) {
      const Eigen::Vector2d q =
          samples == 0 ? p : previous + (p - previous) * (s / double(samples));
      if (grid.Index(q, &ix, &iy)) (*line)[iy * grid.width() + ix] = 1;
    }
    previous = p;
    have_previous = true;
  }
}

// The shore cells each accepted camera observes (cell ids, ascending).
void ObserveShore(Grid* grid, const ViewSetOptions& options, SurveyViews* views,
                  Feedback* feedback) {
  const double r_out = options.shore_distance_m + options.shore_thickness_m;
  const int reach = static_cast<int>(std::ceil(r_out / grid->cell())) + 1;
  for (size_t i = 0; i < views->footprints.size(); ++i) {
    if ((i & 255) == 0 && feedback != nullptr) feedback->ThrowIfCancelled();
    if (views->reject[i] != FrameReject::kNone) continue;
    const CameraFootprint& fp = views->footprints[i];
    int cx, cy;
    if (!grid->Index(fp.position, &cx, &cy)) continue;
    std::vector<int>& cells = views->cells[i];
    for (int iy = std::max(0, cy - reach); iy <= std::min(grid->height() - 1, cy + reach); ++iy) {
      for (int ix = std::max(0, cx - reach); ix <= std::min(grid->width() - 1, cx + reach); ++ix) {
        const int id = grid->Id(ix, iy);
        if (id >= 0 && OnArc(fp, grid->Center(ix, iy), options)) cells.push_back(id);
      }
    }
    std::sort(cells.begin(), cells.end());
  }
}

}  // namespace

void ViewSetOptions::Check() const {
  RIVAGE_CHECK(shore_distance_m > 0, "view set: shore_distance_m must be > 0");
  RIVAGE_CHECK(shore_thickness_m > 0 && shore_thickness_m < shore_distance_m,
               "view set: shore_thickness_m must be in (0, shore_distance_m)");
  RIVAGE_CHECK(cell_size_m > 0, "view set: cell_size_m must be > 0");
  RIVAGE_CHECK(min_landmarks_per_cell >= 1, "view set: min_landmarks_per_cell must be >= 1");
  RIVAGE_CHECK(shore_line_max_gap_m >= 0, "view set: shore_line_max_gap_m must be >= 0");
  RIVAGE_CHECK(max_yaw_rate > 0, "view set: max_yaw_rate must be > 0");
  RIVAGE_CHECK(max_position_distance_m >= 0, "view set: max_position_distance_m must be >= 0");
  RIVAGE_CHECK(max_axis_distance_m >= 0, "view set: max_axis_distance_m must be >= 0");
}

CameraFootprint FootprintOf(const Survey& survey, const Frame& frame,
                            const slam::SlamPoseRow* slam_pose) {
  Frame f = frame;
  if (slam_pose != nullptr) {
    f.x = slam_pose->position.x();
    f.y = slam_pose->position.y();
    f.theta = slam_pose->yaw;  // the boat's yaw; the camera adds its pan
  }
  const Eigen::Matrix3d world_from_camera = survey.WorldFromCamera(f).RotationMatrix();
  const CameraModel& cam = survey.camera;
  // The edge rays through the principal row: the horizontal field of view, distortion included.
  const Eigen::Vector3d left = cam.Unproject(Eigen::Vector2d(-0.5, cam.cy));
  const Eigen::Vector3d right = cam.Unproject(Eigen::Vector2d(cam.width - 0.5, cam.cy));
  CameraFootprint fp;
  fp.position = Eigen::Vector2d(f.x, f.y);
  fp.axis = Horizontal(world_from_camera.col(2));
  fp.left_edge = Horizontal(world_from_camera * left);
  fp.right_edge = Horizontal(world_from_camera * right);
  // Seen from above, the left edge lies counter-clockwise of the axis; a mirrored model
  // (negative focal length) would swap them.
  if (Cross(fp.axis, fp.left_edge) < 0) std::swap(fp.left_edge, fp.right_edge);
  return fp;
}

bool OnArc(const CameraFootprint& fp, const Eigen::Vector2d& point, const ViewSetOptions& options) {
  const Eigen::Vector2d v = point - fp.position;
  const double r = v.norm();
  if (r < options.shore_distance_m - options.shore_thickness_m ||
      r > options.shore_distance_m + options.shore_thickness_m)
    return false;
  // Inside the cone between the two edges (a field of view under 180 degrees).
  return Cross(fp.right_edge, v) >= 0 && Cross(v, fp.left_edge) >= 0;
}

ViewSet SelectViewSet(const Survey& a, const slam::SlamMap* slam_a, const Survey& b,
                      const slam::SlamMap* slam_b, const align::Alignment& alignment,
                      const ViewSetOptions& options, Feedback* feedback) {
  options.Check();
  const Timer timer;
  const auto progress = [&](double f, const char* message) {
    if (feedback == nullptr) return;
    feedback->ThrowIfCancelled();
    feedback->SetProgress(f, message);
  };
  progress(0.0, "view set: poses");
  ViewSet result;
  result.candidates = static_cast<int>(alignment.matches.size());
  result.shore_source_a = slam_a != nullptr ? "slam" : "poses";
  result.shore_source_b = slam_b != nullptr ? "slam" : "poses";
  SurveyViews va = MakeViews(a, slam_a, options);
  SurveyViews vb = MakeViews(b, slam_b, options);

  // The grid spans every accepted camera and the arc around it.
  Eigen::Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (const SurveyViews* v : {&va, &vb}) {
    for (size_t i = 0; i < v->footprints.size(); ++i) {
      if (v->reject[i] != FrameReject::kNone) continue;
      lo = lo.cwiseMin(v->footprints[i].position);
      hi = hi.cwiseMax(v->footprints[i].position);
    }
  }
  const bool any_pose = lo.x() <= hi.x();
  const double pad = options.shore_distance_m + options.shore_thickness_m + 2 * options.cell_size_m;
  Grid grid(any_pose ? Eigen::Vector2d(lo.array() - pad) : Eigen::Vector2d::Zero(),
            any_pose ? Eigen::Vector2d(hi.array() + pad) : Eigen::Vector2d::Zero(),
            options.cell_size_m);

  progress(0.1, "view set: shore");
  {
    const size_t cells = static_cast<size_t>(grid.width()) * grid.height();
    std::vector<int> count(cells, 0), line(cells, 0);
    if (any_pose) {
      RasteriseShore(va, slam_a, options, grid, &count, &line);
      RasteriseShore(vb, slam_b, options, grid, &count, &line);
    }
    for (int iy = 0; iy < grid.height(); ++iy) {
      for (int ix = 0; ix < grid.width(); ++ix) {
        const size_t k = static_cast<size_t>(iy) * grid.width() + ix;
        if (line[k] == 0 && count[k] < options.min_landmarks_per_cell) continue;
        grid.Id(ix, iy) = static_cast<int>(result.shore.size());
        ShoreCell c;
        c.center = grid.Center(ix, iy);
        result.shore.push_back(c);
      }
    }
  }
  result.shore_cells = static_cast<int>(result.shore.size());

  progress(0.2, "view set: arcs");
  ObserveShore(&grid, options, &va, feedback);
  ObserveShore(&grid, options, &vb, feedback);
  for (const auto& cells : va.cells)
    for (int c : cells) result.shore[c].seen_by_a = true;
  for (const auto& cells : vb.cells)
    for (int c : cells) result.shore[c].seen_by_b = true;

  progress(0.6, "view set: similar views");
  struct Candidate {
    frame_t a, b;
    std::vector<int> cells;  // seen by both images
  };
  std::vector<Candidate> candidates;
  ViewSetRejections& rej = result.rejected;
  for (const align::FrameMatch& m : alignment.matches) {
    const auto ia = va.frame_of_seq.find(m.a_seq);
    const auto ib = vb.frame_of_seq.find(m.b_seq);
    if (ia == va.frame_of_seq.end() || ib == vb.frame_of_seq.end()) {
      ++rej.unknown_frame;
      continue;
    }
    const frame_t fa = ia->second, fb = ib->second;
    const FrameReject why = va.reject[fa] != FrameReject::kNone ? va.reject[fa] : vb.reject[fb];
    if (why == FrameReject::kCameraMoving) {
      ++rej.camera_moving;
      continue;
    }
    if (why == FrameReject::kImageMissing) {
      ++rej.image_missing;
      continue;
    }
    if (why == FrameReject::kMotionBlur) {
      ++rej.motion_blur;
      continue;
    }
    const CameraFootprint& pa = va.footprints[fa];
    const CameraFootprint& pb = vb.footprints[fb];
    if (!((pa.position - pb.position).norm() <= options.max_position_distance_m)) {
      ++rej.far_positions;
      continue;
    }
    const double d = options.shore_distance_m;
    if (!((pa.AxisPoint(d) - pb.AxisPoint(d)).norm() <= options.max_axis_distance_m)) {
      ++rej.far_axes;
      continue;
    }
    Candidate c{fa, fb, {}};
    if (options.pair_sees_both) {
      std::set_intersection(va.cells[fa].begin(), va.cells[fa].end(), vb.cells[fb].begin(),
                            vb.cells[fb].end(), std::back_inserter(c.cells));
    } else {
      for (int cell : va.cells[fa])
        if (result.shore[cell].seen_by_b) c.cells.push_back(cell);
    }
    if (c.cells.empty()) {
      ++rej.no_common_shore;
      continue;
    }
    candidates.push_back(std::move(c));
  }
  if (result.candidates > 0 && rej.unknown_frame == result.candidates)
    throw Error(
        StringPrintf("view set: none of the %d pairs of the alignment names frames of "
                     "surveys %s and %s (wrong surveys?)",
                     result.candidates, a.id.c_str(), b.id.c_str()));
  result.accepted = result.candidates - rej.Total() + rej.no_common_shore;

  progress(0.7, "view set: set cover");
  // Algorithm 1 over the cells some similar-view pair sees (compact point ids).
  std::vector<int> point_of_cell(result.shore.size(), -1);
  std::vector<int> cell_of_point;
  SetCoverInstance instance;
  instance.sets.reserve(candidates.size());
  for (const Candidate& c : candidates) {
    std::vector<int> set;
    set.reserve(c.cells.size());
    for (int cell : c.cells) {
      if (point_of_cell[cell] < 0) {
        point_of_cell[cell] = static_cast<int>(cell_of_point.size());
        cell_of_point.push_back(cell);
      }
      set.push_back(point_of_cell[cell]);
    }
    instance.sets.push_back(std::move(set));
  }
  instance.num_points = static_cast<int>(cell_of_point.size());
  for (int cell : cell_of_point) result.shore[cell].coverable = true;
  const std::vector<int> chosen = GreedySetCover(instance);
  for (int s : chosen) {
    const Candidate& c = candidates[s];
    ViewPair p;
    p.a_frame = c.a;
    p.b_frame = c.b;
    p.a_seq = a.frames[c.a].seq;
    p.b_seq = b.frames[c.b].seq;
    p.cells = static_cast<int>(c.cells.size());
    for (int cell : c.cells) {
      p.new_cells += !result.shore[cell].covered;
      result.shore[cell].covered = true;
    }
    result.pairs.push_back(p);
  }
  std::sort(result.pairs.begin(), result.pairs.end(), [](const ViewPair& x, const ViewPair& y) {
    return x.a_frame != y.a_frame ? x.a_frame < y.a_frame : x.b_frame < y.b_frame;
  });
  for (const ShoreCell& c : result.shore) {
    result.seen_a_cells += c.seen_by_a;
    result.seen_b_cells += c.seen_by_b;
    result.covisible_cells += c.seen_by_a && c.seen_by_b;
    result.covered_cells += c.covered;
  }
  result.coverage =
      result.covisible_cells > 0 ? double(result.covered_cells) / result.covisible_cells : 0.0;
  result.time_s = timer.ElapsedSeconds();
  progress(1.0, "view set: done");
  return result;
}

}  // namespace rivage::cover
