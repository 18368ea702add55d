#include "core/slam/slam_result_reader.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/util/error.h"
#include "tests/support/temp_dir.h"

namespace rivage {
namespace {

using testing::TempDir;

// The header rivage-cli slam writes (docs/data-formats.md, "SLAM outputs").
const char* kPosesHeader =
    "seq,t,x,y,z,roll,pitch,yaw,pan,tilt,qw,qx,qy,qz,gps_x,gps_y,compass_yaw,observations,"
    "reproj_before_px,reproj_after_px,vx,vy,wz,imu_yaw_rate\n";

std::string PoseRow(int seq, double x, int observations, double before, double after) {
  char buf[256];
  std::snprintf(buf, sizeof(buf),
                "%d,%d.5,%.2f,2.0,0.01,0,0,1.5,1.569978,0.199948,1,0,0,0,%.2f,2.3,1.4,%d,%.3f,%.3f,"
                "0.4,0,0,0\n",
                seq, seq, x, x + 0.5, observations, before, after);
  return buf;
}

TEST(SlamResultReader, ReadsPosesAndLandmarks) {
  TempDir dir;
  dir.Write("slam/poses.csv", std::string(kPosesHeader) + PoseRow(10, 1.0, 30, 20.0, 1.0) +
                                  PoseRow(20, 2.0, 10, 12.0, 3.0) +
                                  "30,30.5,3.0,2.0,0.01,0,0,1.5,1.569978,0.199948,1,0,0,0,3.5,2.3,"
                                  "1.4,0,nan,nan,0.4,0,0,0\n");
  dir.Write("slam/landmarks.csv",
            "id,x,y,z,class\n0,5,6,0.8,shore\n7,5,9,-1.5,water\n9,50,60,30,sky\n");
  ASSERT_TRUE(slam::HasSlamMap(dir / "slam"));
  const slam::SlamMap map = slam::ReadSlamMap(dir / "slam");
  ASSERT_EQ(map.poses.size(), 3u);
  EXPECT_EQ(map.poses[1].seq, 20);
  EXPECT_DOUBLE_EQ(map.poses[1].position.x(), 2.0);
  EXPECT_DOUBLE_EQ(map.poses[1].gps_x, 2.5);
  EXPECT_DOUBLE_EQ(map.poses[1].yaw, 1.5);
  ASSERT_EQ(map.landmarks.size(), 3u);
  EXPECT_EQ(map.landmarks[1].id, 7);
  EXPECT_EQ(map.landmarks[1].cls, LandmarkClass::kWater);
  EXPECT_TRUE(std::isnan(map.poses[2].reproj_after_px));  // a frame seeing no landmark
  // Means over observations: (30*20 + 10*12) / 40 and (30*1 + 10*3) / 40.
  EXPECT_DOUBLE_EQ(map.MeanReprojectionBefore(), 18.0);
  EXPECT_DOUBLE_EQ(map.MeanReprojectionAfter(), 1.5);
}

TEST(SlamResultReader, ErrorsNameFileLineAndField) {
  TempDir dir;
  dir.Write("slam/poses.csv", std::string(kPosesHeader) + PoseRow(10, 1.0, 3, 2, 1) +
                                  "11,1.0,nan,2,0,0,0,0,0,0,1,0,0,0,0,0,0,1,1,1,0,0,0,0\n");
  dir.Write("slam/landmarks.csv", "id,x,y,z,class\n");
  try {
    slam::ReadSlamMap(dir / "slam");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("poses.csv:3: 'x' is not a finite number"),
              std::string::npos)
        << e.what();
  }
  dir.Write("slam/poses.csv", std::string(kPosesHeader) + PoseRow(10, 1.0, 3, 2, 1));
  dir.Write("slam/landmarks.csv", "id,x,y,z,class\n4,1,2,3,tree\n");
  try {
    slam::ReadSlamMap(dir / "slam");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("landmarks.csv:2: unknown class 'tree'"),
              std::string::npos)
        << e.what();
  }
  dir.Write("slam/poses.csv", "seq,t\n1,2\n");
  EXPECT_THROW(slam::ReadSlamMap(dir / "slam"), Error);
}

TEST(SlamResultReader, AbsentResultsAreNotAMap) {
  TempDir dir;
  EXPECT_FALSE(slam::HasSlamMap(dir / "slam"));
  EXPECT_EQ(slam::SlamDirOf("/data/140106"), "/data/140106/slam");
}

}  // namespace
}  // namespace rivage
