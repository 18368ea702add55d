#include "core/slam/slam_io.h"

#include <gtest/gtest.h>

#include "core/util/error.h"

namespace rivage {
namespace {

std::vector<slam::SlamFrame> Frames() {
  std::vector<slam::SlamFrame> frames(3);
  for (int i = 0; i < 3; ++i) frames[i].seq = 100 + 5 * i;
  return frames;
}

TEST(TracksCsv, RoundTrips) {
  std::vector<slam::FeatureTrack> tracks(2);
  tracks[0].id = 4;
  tracks[0].observations = {{0, {10.25, 20.5}}, {1, {12.125, 21.0}}};
  tracks[1].id = 9;
  tracks[1].observations = {{1, {300.0, 200.0}}, {2, {301.5, 199.25}}};
  const std::string text = slam::FormatTracksCsv(Frames(), tracks);
  const std::vector<slam::FeatureTrack> back = slam::ParseTracksCsv(text, "tracks.csv", Frames());
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].id, 9);
  ASSERT_EQ(back[1].observations.size(), 2u);
  EXPECT_EQ(back[1].observations[1].frame, 2);
  EXPECT_NEAR(back[1].observations[1].pixel.y(), 199.25, 1e-9);
}

TEST(TracksCsv, NamesTheLineOfBadRows) {
  const std::string bad = "track_id,seq,u,v\n1,100,3,4\n1,105,x,4\n";
  try {
    slam::ParseTracksCsv(bad, "out/tracks.csv", Frames());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "out/tracks.csv:3: u and v must be numbers");
  }
  try {
    slam::ParseTracksCsv("track_id,seq,u,v\n1,101,3,4\n", "t.csv", Frames());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("t.csv:2: seq 101 is not a frame"), std::string::npos);
  }
}

}  // namespace
}  // namespace rivage
