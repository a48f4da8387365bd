// A split FRF sweep merges to exactly the bytes of the whole job.
#include "server/jobs/chunking.h"

#include <gtest/gtest.h>

#include "core/io/model_file.h"
#include "server/jobs/run_job.h"

namespace aeromu::jobs {
namespace {

TEST(Chunking, SplitFrfMergesToTheWholeResultBitForBit) {
  JobRequest r;
  r.kind = JobKind::kFrf;
  auto text = io::ReadTextFile(std::string(AEROMU_SOURCE_DIR) + "/models/kth-labwing.toml");
  ASSERT_TRUE(text.ok());
  r.model_toml = *text;
  r.theory = "strip";
  r.speeds_m_s = {12.0};
  for (int i = 0; i < 23; ++i) r.frequencies_hz.push_back(0.5 + 0.5 * i);
  aero::AeroTableCache cache;
  const JobResult whole = RunJob(r, &cache);
  ASSERT_TRUE(whole.status.ok()) << whole.status;
  const std::vector<JobRequest> parts = SplitJob(r, 4);
  ASSERT_EQ(parts.size(), 4u);
  EXPECT_EQ(parts[0].frequencies_hz.size(), 6u);
  EXPECT_EQ(parts[3].frequencies_hz.size(), 5u);
  std::vector<std::string> results;
  for (const JobRequest& p : parts) {
    const JobResult pr = RunJob(p, &cache);
    ASSERT_TRUE(pr.status.ok()) << pr.status;
    results.push_back(pr.json);
  }
  const StatusOr<std::string> merged = MergeResults(r, results);
  ASSERT_TRUE(merged.ok()) << merged.status();
  EXPECT_EQ(*merged, whole.json);
}

TEST(Chunking, UnsplittableKindsStayWhole) {
  JobRequest r;
  r.kind = JobKind::kFlutter;
  r.speeds_m_s = {1, 2, 3, 4};
  EXPECT_EQ(SplitJob(r, 3).size(), 1u);
  EXPECT_FALSE(MergeResults(r, {"{}", "{}"}).ok());
}

}  // namespace
}  // namespace aeromu::jobs
