#include "core/cover/view_set_io.h"

#include "core/util/file.h"
#include "core/util/json_writer.h"
#include "core/util/text.h"

namespace rivage::cover {

void WriteViewSetCsv(const std::string& path, const ViewSet& view_set) {
  std::string out = "a_seq,b_seq\n";
  for (const ViewPair& p : view_set.pairs)
    out += StringPrintf("%lld,%lld\n", static_cast<long long>(p.a_seq),
                        static_cast<long long>(p.b_seq));
  WriteTextFile(path, out);
}

void WriteShoreCellsCsv(const std::string& path, const ViewSet& view_set) {
  std::string out = "x,y,seen_by_a,seen_by_b,coverable,covered\n";
  for (const ShoreCell& c : view_set.shore)
    out += StringPrintf("%.3f,%.3f,%d,%d,%d,%d\n", c.center.x(), c.center.y(), c.seen_by_a,
                        c.seen_by_b, c.coverable, c.covered);
  WriteTextFile(path, out);
}

std::string ViewSetReportJson(const ViewSet& vs, const ViewSetOptions& o, const std::string& a_id,
                              const std::string& b_id) {
  const ViewSetRejections& r = vs.rejected;
  JsonWriter json;
  json.BeginObject()
      .Field("a", a_id)
      .Field("b", b_id)
      .Field("candidates", vs.candidates)
      .Field("accepted", vs.accepted)
      .Field("selected", static_cast<int>(vs.pairs.size()))
      .Field("coverage", vs.coverage)
      .Field("time_s", vs.time_s);
  json.Key("rejected")
      .BeginObject()
      .Field("total", r.Total())
      .Field("unknown_frame", r.unknown_frame)
      .Field("camera_moving", r.camera_moving)
      .Field("image_missing", r.image_missing)
      .Field("motion_blur", r.motion_blur)
      .Field("far_positions", r.far_positions)
      .Field("far_axes", r.far_axes)
      .Field("no_common_shore", r.no_common_shore)
      .EndObject();
  json.Field("shore_cells", vs.shore_cells)
      .Field("seen_a_cells", vs.seen_a_cells)
      .Field("seen_b_cells", vs.seen_b_cells)
      .Field("covisible_cells", vs.covisible_cells)
      .Field("covered_cells", vs.covered_cells);
  json.Key("shore_source")
      .BeginObject()
      .Field("a", vs.shore_source_a)
      .Field("b", vs.shore_source_b)
      .EndObject();
  json.Key("options")
      .BeginObject()
      .Field("shore_distance_m", o.shore_distance_m)
      .Field("shore_thickness_m", o.shore_thickness_m)
      .Field("cell_size_m", o.cell_size_m)
      .Field("min_landmarks_per_cell", o.min_landmarks_per_cell)
      .Field("shore_line_max_gap_m", o.shore_line_max_gap_m)
      .Field("max_yaw_rate", o.max_yaw_rate)
      .Field("max_position_distance_m", o.max_position_distance_m)
      .Field("max_axis_distance_m", o.max_axis_distance_m)
      .Field("use_slam_poses", o.use_slam_poses)
      .EndObject();
  json.EndObject();
  return json.str() + "\n";
}

}  // namespace rivage::cover
