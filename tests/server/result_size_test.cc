// MinResultBytes is a true lower bound: the printed result of real jobs is
// never shorter, and a job beyond the limit is refused with the sizes named.
#include "server/jobs/result_size.h"

#include <gtest/gtest.h>

#include "core/io/measured_frf.h"
#include "core/io/model_file.h"
#include "server/jobs/run_job.h"

namespace aeromu::jobs {
namespace {

JobRequest Kth(JobKind kind) {
  JobRequest r;
  r.kind = kind;
  r.model_toml = io::ReadTextFile(std::string(AEROMU_SOURCE_DIR) + "/models/kth-labwing.toml").value();
  return r;
}

void ExpectBoundHolds(const JobRequest& r) {
  aero::AeroTableCache cache;
  const JobResult res = RunJob(r, &cache);
  ASSERT_TRUE(res.status.ok()) << res.status;
  const StatusOr<std::size_t> bound = MinResultBytes(r);
  ASSERT_TRUE(bound.ok()) << bound.status();
  EXPECT_GT(*bound, 0u);
  EXPECT_LE(*bound, res.json.size()) << JobKindName(r.kind);
}

TEST(ResultSize, LowerBoundOfFrfMursAndMuvalResults) {
  JobRequest frf = Kth(JobKind::kFrf);  // all 4 sensors of the model
  frf.speeds_m_s = {12.0};
  for (int i = 0; i < 50; ++i) frf.frequencies_hz.push_back(0.5 + 0.1 * i);
  ExpectBoundHolds(frf);
  EXPECT_EQ(MinResultBytes(frf).value(), 50u * 4u * 33u);

  JobRequest murs = Kth(JobKind::kMurs);
  murs.alpha = 0.1;
  murs.speeds_m_s = {10.0, 12.0};
  murs.frequencies_hz = {2.0, 3.0, 4.0};
  ExpectBoundHolds(murs);

  JobRequest muval = Kth(JobKind::kMuval);
  muval.alpha = 0.13;
  auto rows = io::ParseMeasuredFrf(
      io::ReadTextFile(std::string(AEROMU_SOURCE_DIR) + "/models/kth-labwing-synthetic-frf.csv").value());
  ASSERT_TRUE(rows.ok());
  for (std::size_t i = 0; i < 12; ++i)
    muval.measured.push_back({(*rows)[i].speed_m_s, (*rows)[i].frequency_hz, (*rows)[i].sensor, (*rows)[i].re,
                              (*rows)[i].im});
  ExpectBoundHolds(muval);
}

TEST(ResultSize, TooLargeIsOutOfRangeWithTheSizesNamed) {
  JobRequest frf = Kth(JobKind::kFrf);
  frf.speeds_m_s = {12.0};
  frf.frequencies_hz.assign(1000, 1.0);
  EXPECT_TRUE(CheckResultFits(frf, 1000u * 4u * 33u).ok());
  const Status s = CheckResultFits(frf, 1000u * 4u * 33u - 1u);
  EXPECT_EQ(s.code(), StatusCode::kOutOfRange);
  EXPECT_NE(s.message().find("1000 points need at least 132000 bytes"), std::string::npos) << s;
  JobRequest modes = Kth(JobKind::kModes);
  EXPECT_TRUE(CheckResultFits(modes, 1).ok());  // no point list: nothing to bound
  frf.model_toml = "not toml [";
  EXPECT_EQ(CheckResultFits(frf, 1u << 20).code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace aeromu::jobs
