// compare_calibration: the data behind the automatic quality guess's thresholds
// (docs/compare.md, "Quality guess"). For simulated survey pairs it registers frame pairs as
// `compare` does (local search + SIFT Flow with the SLAM shore mask) and scores each against
// the simulator's true correspondence, one CSV row per pair:
//
//   compare_calibration OUT.csv EVERY SHIFTS A1 B1 [A2 B2 ...]
//
// Every EVERY-th usable frame of A is paired with the frame of B nearest by true camera pose,
// then also with that frame's neighbours SHIFTS (comma list of frame offsets, e.g. 0,6,25)
// away, so that coarse and misaligned pairs are sampled too.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/compare/pair_registration.h"
#include "core/compare/quality.h"
#include "core/sim/truth_flow.h"
#include "core/slam/slam_result_reader.h"
#include "core/survey/survey.h"
#include "core/survey/survey_loader.h"
#include "core/util/error.h"
#include "core/util/file.h"
#include "core/util/text.h"

namespace {

using rivage::seq_t;
namespace compare = rivage::compare;
namespace sim = rivage::sim;

// B's frame nearest to A's frame by true pose: position, plus 10 m per radian of view angle.
int NearestByTruth(const sim::SimulatedSurvey& a, int ia, const sim::SimulatedSurvey& b,
                   const rivage::Survey& sb) {
  const rivage::Rigid3d& pa = a.truth.poses[ia].world_from_camera;
  const Eigen::Vector3d za = pa.rotation * Eigen::Vector3d::UnitZ();
  int best = -1;
  double best_cost = 1e300;
  for (size_t j = 0; j < b.truth.poses.size(); ++j) {
    if (!sb.frames[j].has_image()) continue;
    const rivage::Rigid3d& pb = b.truth.poses[j].world_from_camera;
    const Eigen::Vector3d zb = pb.rotation * Eigen::Vector3d::UnitZ();
    const double angle = std::acos(std::clamp(za.dot(zb), -1.0, 1.0));
    const double cost = (pa.translation - pb.translation).norm() + 10.0 * angle;
    if (cost < best_cost) {
      best_cost = cost;
      best = static_cast<int>(j);
    }
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 6 || (argc - 4) % 2 != 0) {
    std::fprintf(stderr, "usage: compare_calibration OUT.csv EVERY SHIFTS A1 B1 [A2 B2 ...]\n");
    return 2;
  }
  try {
    const std::string out_path = argv[1];
    const int every = std::max(1, std::atoi(argv[2]));
    std::vector<int> shifts;
    std::vector<std::string_view> fields;
    rivage::SplitFields(argv[3], ',', &fields);
    for (std::string_view f : fields) shifts.push_back(static_cast<int>(*rivage::ParseInteger(f)));
    std::string csv =
        "a_survey,b_survey,days,shift,coarse_a_seq,coarse_b_seq,a_seq,b_seq,search_energy,"
        "normalized_energy,consistency,mask_share,truth_within_3px,truth_known,truth,guess\n";
    const compare::PairRegistrationOptions options;
    for (int k = 4; k + 1 < argc; k += 2) {
      const std::string dir_a = argv[k], dir_b = argv[k + 1];
      rivage::ImportReport ra, rb;
      const rivage::Survey sa = rivage::LoadSurvey(dir_a, &ra), sb = rivage::LoadSurvey(dir_b, &rb);
      const sim::SimulatedSurvey ta = sim::LoadSimulatedSurvey(dir_a);
      const sim::SimulatedSurvey tb = sim::LoadSimulatedSurvey(dir_b);
      rivage::slam::SlamMap slam_a;
      const bool has_slam = rivage::slam::HasSlamMap(rivage::slam::SlamDirOf(dir_a));
      if (has_slam) slam_a = rivage::slam::ReadSlamMap(rivage::slam::SlamDirOf(dir_a));
      const sim::World world(ta.world_options);
      const long days =
          sa.date && sb.date ? sb.date->DaysSinceEpoch() - sa.date->DaysSinceEpoch() : 0;
      int n = 0;
      for (size_t ia = 0; ia < sa.frames.size(); ++ia) {
        if (!sa.frames[ia].valid() || (n++ % every) != 0) continue;
        const int jb = NearestByTruth(ta, static_cast<int>(ia), tb, sb);
        if (jb < 0) continue;
        for (int shift : shifts) {
          const int j = jb + shift;
          if (j < 0 || j >= static_cast<int>(sb.frames.size()) || !sb.frames[j].valid()) continue;
          const compare::RegisteredPair pair =
              compare::RegisterPair({&sa, has_slam ? &slam_a : nullptr}, {&sb, nullptr},
                                    sa.frames[ia].seq, sb.frames[j].seq, options);
          const int ta_i = ta.truth.FindSeq(pair.a_seq), tb_i = tb.truth.FindSeq(pair.b_seq);
          const cv::Mat truth = sim::TrueCorrespondence(
              world, ta.camera, ta.appearance, ta.truth.poses[ta_i].world_from_camera,
              tb.appearance, tb.truth.poses[tb_i].world_from_camera, 2);
          const compare::TruthQuality tq = compare::TruthQualityOf(pair.flow, truth);
          csv += rivage::StringPrintf(
              "%s,%s,%ld,%d,%lld,%lld,%lld,%lld,%.6g,%.6g,%.5f,%.5f,%.5f,%.5f,%s,%s\n",
              sa.id.c_str(), sb.id.c_str(), days, shift, static_cast<long long>(pair.coarse_a_seq),
              static_cast<long long>(pair.coarse_b_seq), static_cast<long long>(pair.a_seq),
              static_cast<long long>(pair.b_seq), pair.search_energy, pair.normalized_energy,
              pair.consistency, pair.mask_share, tq.share_within, tq.known_share,
              rivage::project::QualityName(tq.quality), rivage::project::QualityName(pair.quality));
          std::fprintf(stderr, "%s %s a %lld b %lld shift %d: E %.0f c %.3f truth %.3f (%s)\n",
                       sa.id.c_str(), sb.id.c_str(), static_cast<long long>(pair.a_seq),
                       static_cast<long long>(pair.b_seq), shift, pair.normalized_energy,
                       pair.consistency, tq.share_within, rivage::project::QualityName(tq.quality));
        }
      }
      rivage::WriteTextFile(out_path, csv);  // after each survey pair: partial runs keep data
    }
  } catch (const rivage::Error& e) {
    std::fprintf(stderr, "compare_calibration: error: %s\n", e.what());
    return 3;
  }
  return 0;
}
