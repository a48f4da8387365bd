// Split sweeps merge to exactly the bytes of the whole job: every chunk sizes
// its aerodynamic table for the whole job's envelope (SplitJob pins it).
#include "jobs/chunking.h"

#include <cmath>

#include <algorithm>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "jobs/run_job.h"
#include "tests/common/kth_jobs.h"

namespace aeromu::jobs {
namespace {

using testing::KthJob;

// SplitJob's chunks run one by one and merged (text, as a client merges).
std::string RunAndMerge(const JobRequest& r, int chunks, aero::AeroTableCache* cache) {
  std::vector<std::string> results;
  for (const JobRequest& p : SplitJob(r, chunks)) {
    const JobResult pr = RunJob(p, cache);
    EXPECT_TRUE(pr.status.ok()) << pr.status;
    results.push_back(pr.json);
  }
  const StatusOr<std::string> merged = MergeResults(r.kind, results);
  EXPECT_TRUE(merged.ok()) << merged.status();
  return merged.ok() ? *merged : std::string();
}

// Longest first onto the lightest group: every index once, each group ascending, the
// heaviest group within 4/3 of the best split (Graham's LPT bound) and first.
TEST(Chunking, CostBalancedChunksSpreadTheCost) {
  const std::vector<double> cost = {2.4, 1.1, 0.3, 0.25, 0.7, 2.2, 1.9, 0.35};  // candidates' costs, once
  const auto g = CostBalancedChunks(cost, 2);
  ASSERT_EQ(g.size(), 2u);
  std::vector<int> seen(cost.size(), 0);
  std::vector<double> load;
  for (const auto& c : g) {
    EXPECT_TRUE(std::is_sorted(c.begin(), c.end()));
    load.push_back(0.0);
    for (std::size_t i : c) {
      ++seen[i];
      load.back() += cost[i];
    }
  }
  for (int n : seen) EXPECT_EQ(n, 1);
  // Total 9.2: the best split is 4.6 / 4.6 ({2.4, 1.9, 0.3}); LPT gives 4.5 / 4.7.
  EXPECT_NEAR(std::max(load[0], load[1]), 4.7, 1e-12);
  EXPECT_LE(std::max(load[0], load[1]), 4.0 / 3.0 * 4.6);
  // The heavier group first, so that workers taking them in turn end together.
  EXPECT_EQ(g[0], (std::vector<std::size_t>{3, 5, 6, 7}));
  EXPECT_EQ(g[1], (std::vector<std::size_t>{0, 1, 2, 4}));
  // Fewer items than chunks: one each; no chunks asked: one group.
  EXPECT_EQ(CostBalancedChunks({1.0, 2.0}, 5).size(), 2u);
  EXPECT_EQ(CostBalancedChunks({1.0, 2.0}, 0).size(), 1u);
  EXPECT_TRUE(CostBalancedChunks({}, 3).empty());
}

// Contiguous ranges over points given costliest first (a diagnose job's candidates):
// the costly ones alone and first, the light tail alone where chunks are left, at most
// `chunks` ranges that cover every point once, in order.
TEST(Chunking, CostRangesPutTheCostliestAloneAndFirst) {
  // RelativeFitCost of the nine candidates, costliest first; 8 chunks (2 workers x 4).
  const std::vector<double> cost = {2.9, 2.26, 1.0, 0.86, 0.51, 0.35, 0.27, 0.26, 0.14};
  using R = std::vector<std::pair<std::size_t, std::size_t>>;
  // Share 1.07: 0.51 + 0.35 stay below it; the last three alone in the chunks left.
  EXPECT_EQ(CostRanges(cost, 8), (R{{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 6}, {6, 7}, {7, 8}, {8, 9}}));
  // Three chunks: share 2.85; 2.9 alone, 2.26 + 1.0 passes it, the last takes the rest.
  EXPECT_EQ(CostRanges(cost, 3), (R{{0, 1}, {1, 2}, {2, 9}}));
  // Equal costs: as even as ChunkRanges, the remainder in the last range.
  EXPECT_EQ(CostRanges(std::vector<double>(5, 1.0), 2), (R{{0, 2}, {2, 5}}));
  EXPECT_EQ(CostRanges({1.0, 2.0}, 0), (R{{0, 2}}));
  EXPECT_EQ(CostRanges({3.0}, 4), (R{{0, 1}}));
  EXPECT_TRUE(CostRanges({}, 3).empty());
}

TEST(Chunking, SplitFrfMergesToTheWholeResultBitForBit) {
  JobRequest r = KthJob(JobKind::kFrf);
  r.theory = aero::Theory::kStrip;
  r.speeds_m_s = {12.0};
  for (int i = 0; i < 23; ++i) r.frequencies_hz.push_back(0.5 + 0.5 * i);
  aero::AeroTableCache cache;
  const JobResult whole = RunJob(r, &cache);
  ASSERT_TRUE(whole.status.ok()) << whole.status;
  const std::vector<JobRequest> parts = SplitJob(r, 4);
  ASSERT_EQ(parts.size(), 4u);
  EXPECT_EQ(parts[0].frequencies_hz.size(), 6u);
  EXPECT_EQ(parts[3].frequencies_hz.size(), 5u);
  EXPECT_EQ(RunAndMerge(r, 4, &cache), whole.json);
}

TEST(Chunking, WideFrfSweepChunksShareTheWholeJobsTable) {
  // 0.5 ... 150 Hz at 12 m/s: the top chunk alone would need a larger k_max than
  // the bottom chunk alone, so without the pinned envelope the chunks' tables
  // (and bits) would differ.
  JobRequest r = KthJob(JobKind::kFrf);
  r.theory = aero::Theory::kStrip;
  r.speeds_m_s = {12.0};
  for (int i = 0; i < 300; ++i) r.frequencies_hz.push_back(0.5 + 0.5 * i);
  aero::AeroTableCache cache;
  const JobResult whole = RunJob(r, &cache);
  ASSERT_TRUE(whole.status.ok()) << whole.status;
  const std::vector<JobRequest> parts = SplitJob(r, 5);
  for (const JobRequest& p : parts) {
    EXPECT_EQ(p.envelope_min_speed_m_s, 12.0);
    EXPECT_EQ(p.envelope_max_frequency_hz, 150.0);
  }
  JobRequest alone = parts.front();
  alone.envelope_max_frequency_hz = 0.0;
  const nlohmann::json own = nlohmann::json::parse(RunJob(alone, &cache).json);
  const nlohmann::json all = nlohmann::json::parse(whole.json);
  EXPECT_LT(own["provenance"]["table"]["k_max"].get<double>(), all["provenance"]["table"]["k_max"].get<double>())
      << "the test no longer exercises differing tables";
  EXPECT_EQ(RunAndMerge(r, 5, &cache), whole.json);
}

TEST(Chunking, MursSplitPerSpeedAndPerFrequencyBandIsBitIdentical) {
  JobRequest r = KthJob(JobKind::kMurs);
  r.uncertainty.alpha = 0.1;
  r.speeds_m_s = {0.5, 2.0, 8.0, 32.0};  // the lowest speed sets k_max: chunks alone would differ
  r.frequencies_hz = {2.0, 20.0};
  aero::AeroTableCache cache;
  const JobResult whole = RunJob(r, &cache);
  ASSERT_TRUE(whole.status.ok()) << whole.status;
  EXPECT_EQ(SplitJob(r, 4).back().speeds_m_s, std::vector<double>{32.0});
  EXPECT_EQ(RunAndMerge(r, 4, &cache), whole.json);
  // One speed: split along the frequencies instead.
  r.speeds_m_s = {15.0};
  r.frequencies_hz = {1.0, 2.0, 3.0, 4.0, 30.0};
  const JobResult one = RunJob(r, &cache);
  ASSERT_TRUE(one.status.ok()) << one.status;
  ASSERT_EQ(SplitJob(r, 2).size(), 2u);
  EXPECT_EQ(SplitJob(r, 2)[0].frequencies_hz.size(), 3u);
  EXPECT_EQ(RunAndMerge(r, 2, &cache), one.json);
}

TEST(Chunking, MuvalSplitPerMeasuredPointIsBitIdentical) {
  // The bundled synthetic data (4 sensors x 45 points, 15 and 17 m/s): the
  // merged minima, alphas and critical point are the whole job's.
  JobRequest r = KthJob(JobKind::kMuval);
  r.uncertainty.alpha = 0.13;
  r.measured = testing::KthSyntheticMeasured();
  ASSERT_EQ(r.measured.size(), 180u);
  aero::AeroTableCache cache;
  const JobResult whole = RunJob(r, &cache);
  ASSERT_TRUE(whole.status.ok()) << whole.status;
  const nlohmann::json doc = nlohmann::json::parse(whole.json);
  ASSERT_TRUE(doc.contains("critical_point"));
  const int critical = doc["critical_point"].get<int>();
  EXPECT_GT(critical, 30) << "the minimum should lie beyond the first of 6 chunks for the test to bite";
  EXPECT_EQ(RunAndMerge(r, 6, &cache), whole.json);
  // Selected sensors: only their points are split (a chunk of y1 rows alone
  // would otherwise fail with "no measured point for the selected sensors").
  r.sensors = {"y3"};
  const JobResult y3 = RunJob(r, &cache);
  ASSERT_TRUE(y3.status.ok()) << y3.status;
  for (const JobRequest& p : SplitJob(r, 4))
    for (const MeasuredPoint& m : p.measured) EXPECT_EQ(m.sensor, "y3");
  EXPECT_EQ(RunAndMerge(r, 4, &cache), y3.json);
}

TEST(Chunking, EnvelopeMustCoverTheRequestsPoints) {
  JobRequest r = KthJob(JobKind::kFrf);
  r.speeds_m_s = {12.0};
  r.frequencies_hz = {1.0, 5.0};
  r.envelope_max_frequency_hz = 4.0;
  JobResult res = RunJob(r, nullptr);
  EXPECT_EQ(res.status.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(res.status.message().find("envelope_max_frequency_hz = 4"), std::string::npos) << res.status;
  r.envelope_max_frequency_hz = 0.0;
  r.envelope_min_speed_m_s = 13.0;
  res = RunJob(r, nullptr);
  EXPECT_NE(res.status.message().find("envelope_min_speed_m_s = 13"), std::string::npos) << res.status;
  r.envelope_min_speed_m_s = std::nan("");
  res = RunJob(r, nullptr);
  EXPECT_NE(res.status.message().find("envelope_min_speed_m_s = nan"), std::string::npos) << res.status;
}

TEST(Chunking, ChunksWithOtherProvenanceAreNotMerged) {
  JobRequest r;
  r.kind = JobKind::kMurs;
  const std::string a = R"({"points":[1],"provenance":{"table":{"k_max":2.0}}})";
  const std::string b = R"({"points":[2],"provenance":{"table":{"k_max":4.0}}})";
  const StatusOr<std::string> merged = MergeResults(r.kind, {a, b});
  ASSERT_FALSE(merged.ok());
  EXPECT_EQ(merged.status().code(), StatusCode::kFailedPrecondition);
  const StatusOr<std::string> same = MergeResults(r.kind, {a, a});
  ASSERT_TRUE(same.ok()) << same.status();
  EXPECT_EQ(nlohmann::json::parse(*same)["points"], nlohmann::json::parse("[1,1]"));
  EXPECT_EQ(MergeResults(r.kind, {a, R"({"provenance":{"table":{"k_max":2.0}}})"}).status().code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(MergeResults(r.kind, {a, "not json"}).status().code(), StatusCode::kInvalidArgument);
}

TEST(Chunking, UnsplittableKindsStayWhole) {
  JobRequest r;
  r.kind = JobKind::kFlutter;
  r.speeds_m_s = {1, 2, 3, 4};
  EXPECT_EQ(SplitJob(r, 3).size(), 1u);
  EXPECT_FALSE(MergeResults(r.kind, {"{}", "{}"}).ok());
}

}  // namespace
}  // namespace aeromu::jobs
