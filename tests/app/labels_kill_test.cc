// A real SIGKILL of the workstation during a stream of labels: a child process runs the real
// window (labels_kill_child, under this test's X server) typing quality keys and
// acknowledging each label once it reads it back from the file; it is killed at a random
// moment. Every acknowledged label must be in the file, the file must pass
// PRAGMA integrity_check, and the project must open for writing again (the writer's lock
// died with the process).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include <opencv2/core.hpp>

#include "core/labels/label_store.h"
#include "core/project/project.h"
#include "core/util/image_io.h"
#include "tests/support/label_project.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_paths.h"

namespace rivage {
namespace {

TEST(LabelsKill, SigkillOfTheWindowLosesNoAcknowledgedLabel) {
  testing::TempDir dir;
  const std::string path = dir / "p.rivage";
  int64_t comparison = 0;
  {
    project::Project p = project::Project::Create(path);
    comparison = testing::PopulateSampleProject(&p, dir, 3);
    WriteImage(p.CachePath("warped.png"), cv::Mat(480, 704, CV_8UC3, cv::Scalar(90, 90, 90)));
  }
  const unsigned seed = std::random_device()();
  std::mt19937 random(seed);
  const int target = 15 + static_cast<int>(random() % 60);  // acknowledged labels before the kill
  std::printf("seed %u: SIGKILL after %d acknowledged labels\n", seed, target);

  int out[2];
  ASSERT_EQ(pipe(out), 0);
  const std::string child = testing::BinaryDir() + "/tests/labels_kill_child";
  const std::string id = std::to_string(comparison);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    dup2(out[1], STDOUT_FILENO);
    close(out[0]);
    close(out[1]);
    execl(child.c_str(), child.c_str(), path.c_str(), id.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(out[1]);

  // Acknowledgements: label id -> value, read line by line until the target.
  std::map<int64_t, std::string> acked;
  std::string pending;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  bool eof = false;
  while (static_cast<int>(acked.size()) < target && !eof &&
         std::chrono::steady_clock::now() < deadline) {
    pollfd fd{out[0], POLLIN, 0};
    if (poll(&fd, 1, 200) <= 0) continue;
    char buffer[4096];
    const ssize_t n = read(out[0], buffer, sizeof(buffer));
    if (n <= 0) {
      eof = true;
      break;
    }
    pending.append(buffer, n);
    for (size_t end; (end = pending.find('\n')) != std::string::npos;) {
      std::istringstream line(pending.substr(0, end));
      pending.erase(0, end + 1);
      std::string word, value;
      long long label = 0;
      if (line >> word >> label >> value && word == "acked") acked[label] = value;
      if (static_cast<int>(acked.size()) >= target) break;
    }
  }
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  close(out[0]);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
      << "the child ended by itself (status " << status << ") after " << acked.size() << " labels";
  ASSERT_EQ(static_cast<int>(acked.size()), target) << "too few acknowledgements in 20 s";

  // Every acknowledged label is in the file, as acknowledged; the file is intact; the
  // project opens for writing (no stale lock).
  project::Project p = project::Project::Open(path, project::OpenMode::kReadWrite);
  EXPECT_FALSE(p.read_only()) << p.notice();
  EXPECT_EQ(p.CheckIntegrity(), "ok");
  labels::LabelStore store(&p);
  std::map<int64_t, std::string> stored;
  for (const labels::Label& l : store.Labels(comparison)) stored[l.id] = l.value;
  int lost = 0;
  for (const auto& [label, value] : acked) {
    const auto it = stored.find(label);
    lost += it == stored.end() || it->second != value;
  }
  EXPECT_EQ(lost, 0) << acked.size() << " acknowledged, " << stored.size() << " stored";
  EXPECT_GE(stored.size(), acked.size());
  // And it takes labels again.
  labels::Label again;
  again.kind = labels::LabelKind::kQuality;
  again.comparison = comparison;
  again.pair = 0;
  again.value = "precise";
  EXPECT_GT(store.AddLabel(again), 0);
}

}  // namespace
}  // namespace rivage
