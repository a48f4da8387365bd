// The diagnose job kind against a direct diagnosis::Diagnose call on a small
// case (tests/common/diagnose_case.h): the job's printed document is the
// diagnosis's JSON byte for byte, on one thread, on the executor's workers and
// split into chunks whose documents travel as text and are concluded by the
// merging side; the result's detail gives back the DiagnosisResult; bad
// requests are refused naming the field and the value.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <cmath>
#include <functional>
#include <future>
#include <limits>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io/model_writer.h"
#include "jobs/chunking.h"
#include "jobs/diagnose_document.h"
#include "jobs/diagnose_jobs.h"
#include "jobs/executor.h"
#include "jobs/job_kind.h"
#include "jobs/run_job.h"
#include "tests/common/diagnose_case.h"

namespace aeromu::jobs {
namespace {

using nlohmann::json;

// The direct call, once for the whole file (the reference).
const diagnosis::DiagnosisResult& Direct() {
  static const diagnosis::DiagnosisResult r = [] {
    auto d = diagnosis::Diagnose(testing::KthModel(), testing::SmallDiagnosisRows(), testing::SmallDiagnosisOptions(),
                                 "data");
    EXPECT_TRUE(d.ok()) << d.status();
    return d.ok() ? *d : diagnosis::DiagnosisResult{};
  }();
  return r;
}

std::string DirectJson() { return DiagnosisJson(Direct()).dump(); }

// The printed document without provenance (Diagnose has none).
std::string Printed(const json& doc) {
  json j = PrintedDiagnosis(doc);
  j.erase("provenance");
  return j.dump();
}

// Each chunk run alone, its document parsed back from text, as a server sends it.
std::vector<json> RunChunks(const std::vector<JobRequest>& parts) {
  std::vector<json> docs;
  for (const JobRequest& p : parts) {
    StatusOr<json> d = RunJobDocument(p, nullptr);
    EXPECT_TRUE(d.ok()) << d.status();
    if (!d.ok()) return {};
    docs.push_back(json::parse(d->dump()));
  }
  return docs;
}

TEST(DiagnoseJob, WholeJobIsTheDirectDiagnosisByteForByte) {
  ASSERT_FALSE(Direct().effects.empty());
  EXPECT_EQ(Direct().effects[0], "sensor_delay");  // the case exercises the written model
  const JobRequest req = testing::SmallDiagnosisRequest();
  StatusOr<json> doc = RunJobDocument(req, nullptr);
  ASSERT_TRUE(doc.ok()) << doc.status();
  EXPECT_EQ(Printed(*doc), DirectJson());
  EXPECT_TRUE((*doc)["provenance"].contains("version"));
  EXPECT_TRUE(doc->contains(kDiagnosisDetailKey));

  // The detail gives back the result: the same JSON, the written model, the FRFs bit for bit.
  const std::string text = doc->dump();
  StatusOr<diagnosis::DiagnosisResult> back = DiagnosisResultOf(req, json::parse(text));
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(DiagnosisJson(*back).dump(), DirectJson());
  EXPECT_EQ(io::WriteModel(back->updated_model), io::WriteModel(Direct().updated_model));
  ASSERT_EQ(back->model_after.size(), Direct().model_after.size());
  for (std::size_t i = 0; i < back->model_after.size(); ++i) {
    ASSERT_EQ(back->model_after[i], Direct().model_after[i]) << i;
    ASSERT_EQ(back->fit_before[i], Direct().fit_before[i]) << i;
  }
  ASSERT_EQ(back->candidates.size(), Direct().candidates.size());
  for (std::size_t i = 0; i < back->candidates.size(); ++i)
    EXPECT_EQ(back->candidates[i].param_names, Direct().candidates[i].param_names);  // SpecFor order, not sorted
}

// A result document of an older server (no written parameters, no flutter errors in its
// detail) still reads; what it lacks stays empty.
TEST(DiagnoseJob, AnOlderServersDetailStillReads) {
  const JobRequest req = testing::SmallDiagnosisRequest();
  StatusOr<json> doc = RunJobDocument(req, nullptr);
  ASSERT_TRUE(doc.ok()) << doc.status();
  json old = json::parse(doc->dump());
  json& detail = old[kDiagnosisDetailKey];
  ASSERT_TRUE(detail.contains("written_parameters"));
  EXPECT_FALSE(detail["written_parameters"].empty());  // the latency's, written
  detail.erase("written_parameters");
  for (const char* k : {"flutter_before", "flutter_after"}) {
    ASSERT_TRUE(detail[k].contains("error")) << k;
    detail[k].erase("error");
  }
  StatusOr<diagnosis::DiagnosisResult> back = DiagnosisResultOf(req, old);
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_TRUE(back->written_parameters.empty());
  EXPECT_TRUE(back->flutter_before.error.empty());
  EXPECT_EQ(io::WriteModel(back->updated_model), io::WriteModel(Direct().updated_model));
}

TEST(DiagnoseJob, OnTheExecutorsWorkersIsTheDirectDiagnosis) {
  ExecutorOptions eo;
  eo.threads = 2;
  Executor ex(eo);
  std::promise<StatusOr<json>> got;
  JobCallbacks cb;
  cb.on_done = [&](StatusOr<json> d) { got.set_value(std::move(d)); };
  JobOptions jo;
  jo.max_chunks = 3;  // one candidate per range
  ASSERT_TRUE(ex.Submit(testing::SmallDiagnosisRequest(), cb, jo).ok());
  auto f = got.get_future();
  ASSERT_EQ(f.wait_for(std::chrono::minutes(5)), std::future_status::ready);
  StatusOr<json> doc = f.get();
  ASSERT_TRUE(doc.ok()) << doc.status();
  EXPECT_EQ(Printed(*doc), DirectJson());
  EXPECT_EQ(ex.stats().prepared, 1u);  // set up and `none` fitted once
  EXPECT_EQ(ex.stats().chunks_run, 3u);
}

// A prepared diagnose job lists its candidates costliest first (RelativeFitCost), so
// that the executor's cost ranges (CostRanges) start the costliest fit first and alone;
// the request's order comes back in the conclusion (the test above).
TEST(DiagnoseJob, ItsPointsAreTheCandidatesCostliestFirst) {
  JobRequest r = testing::SmallDiagnosisRequest();  // actuator, sensor_delay, structural_damping
  r.diagnosis.fits_only = true;                     // the fits alone: no nominal table
  const StatusOr<const JobKindSpec*> spec = FindKind(JobKind::kDiagnose);
  ASSERT_TRUE(spec.ok());
  StatusOr<std::unique_ptr<const PreparedJob>> job = (*spec)->prepare(r, nullptr);
  ASSERT_TRUE(job.ok()) << job.status();
  using diagnosis::Effect;
  const std::vector<double> want = {diagnosis::RelativeFitCost(Effect::kStructuralDamping),
                                    diagnosis::RelativeFitCost(Effect::kActuator),
                                    diagnosis::RelativeFitCost(Effect::kSensorDelay)};
  EXPECT_EQ((*job)->PointCosts(), want);
  ASSERT_TRUE(std::is_sorted(want.rbegin(), want.rend()));
  const StatusOr<json> first = (*job)->Run(0, 1, std::stop_token{}, {});
  ASSERT_TRUE(first.ok()) << first.status();
  ASSERT_EQ((*first)["fits"].size(), 1u);
  EXPECT_EQ((*first)["fits"][0]["effects"], json::array({"structural_damping"}));
  EXPECT_EQ(CostRanges((*job)->PointCosts(), 3).front(), (std::pair<std::size_t, std::size_t>{0, 1}));
}

TEST(DiagnoseJob, CancelledBetweenCandidatesEndsCancelledAndProgressCountsCandidates) {
  ExecutorOptions eo;
  eo.threads = 1;
  Executor ex(eo);
  std::promise<StatusOr<json>> got;
  std::atomic<uint64_t> total{0};
  std::optional<JobId> id;
  std::mutex id_mu;
  JobCallbacks cb;
  cb.on_progress = [&](const ExecutorProgress& p) {
    total = p.points_total;
    std::lock_guard<std::mutex> lk(id_mu);
    if (p.started && id) ex.Cancel(*id, Cancelled("stop"));  // prepared: before any candidate is fitted
  };
  cb.on_done = [&](StatusOr<json> d) { got.set_value(std::move(d)); };
  {
    std::lock_guard<std::mutex> lk(id_mu);
    auto submitted = ex.Submit(testing::SmallDiagnosisRequest(), cb);
    ASSERT_TRUE(submitted.ok()) << submitted.status();
    id = *submitted;
  }
  auto f = got.get_future();
  ASSERT_EQ(f.wait_for(std::chrono::minutes(5)), std::future_status::ready);
  const StatusOr<json> doc = f.get();
  EXPECT_EQ(doc.status().code(), StatusCode::kCancelled) << doc.status();
  EXPECT_EQ(total.load(), 3u);  // the points are the candidates
}

TEST(DiagnoseJob, TwoChunksMergedAndConcludedAreTheWholeJob) {
  const JobRequest req = testing::SmallDiagnosisRequest();
  ASSERT_TRUE(IsSplittable(JobKind::kDiagnose));
  EXPECT_EQ(SweepPoints(req), 3u);
  const std::vector<JobRequest> parts = SplitJob(req, 2);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].diagnosis.candidates, (std::vector<std::string>{"structural_damping"}));  // the heavier first
  EXPECT_EQ(parts[1].diagnosis.candidates, (std::vector<std::string>{"actuator", "sensor_delay"}));
  for (const JobRequest& p : parts) EXPECT_TRUE(p.diagnosis.fits_only);
  std::vector<json> docs = RunChunks(parts);
  ASSERT_EQ(docs.size(), parts.size());
  for (const json& d : docs) EXPECT_TRUE(d.contains("fits"));  // not concluded: the client does it
  StatusOr<json> merged = MergeResultDocuments(JobKind::kDiagnose, docs);
  ASSERT_TRUE(merged.ok()) << merged.status();
  EXPECT_EQ((*merged)["fits"].size(), 3u);
  ASSERT_TRUE(ConcludeMerged(req, &*merged).ok());
  EXPECT_EQ(Printed(*merged), DirectJson());
  // Concluding twice (a server that already concluded) leaves the document.
  const std::string once = merged->dump();
  ASSERT_TRUE(ConcludeMerged(req, &*merged).ok());
  EXPECT_EQ(merged->dump(), once);

  // Fits that are not the request's candidates in order, or of another shape: refused
  // (merged with the actuator's chunk first, so the fits are in the request's order).
  for (const auto& [spoil, expect] : std::vector<std::pair<std::function<void(json&)>, std::string>>{
           {[](json& d) { d["fits"][1] = d["fits"][0]; }, "fits[1] = actuator: fitted twice"},
           {[](json& d) { d["fits"][0]["effects"] = json::array({"wall_blockage"}); },
            "fits[2] = wall_blockage: not a candidate of the request"},
           {[](json& d) { d["fits"][2]["values"] = json::array(); }, "fits[2] = structural_damping: not "},
           {[](json& d) { d["fits"][0]["effects"] = json::array(); }, ": not a single-candidate fit"},
           {[](json& d) {
              d["none"]["prediction"]["re"].erase(0);
              d["none"]["prediction"]["im"].erase(0);
            },
            "diagnose: none: 155 predictions for 156 data points"},
       }) {
    json d = MergeResultDocuments(JobKind::kDiagnose, {docs[1], docs[0]}).value();
    spoil(d);
    const Status s = ConcludeMerged(req, &d);
    EXPECT_EQ(s.code(), StatusCode::kInvalidArgument) << s;
    EXPECT_NE(s.message().find(expect), std::string::npos) << s;
  }

  // Chunks of another data set fitted another `none`: refused.
  JobRequest other = parts[1];
  other.measured.back().re *= 1.5;
  StatusOr<json> odd = RunJobDocument(other, nullptr);
  ASSERT_TRUE(odd.ok()) << odd.status();
  StatusOr<json> bad = MergeResultDocuments(JobKind::kDiagnose, {docs[0], *odd});
  EXPECT_EQ(bad.status().code(), StatusCode::kFailedPrecondition) << bad.status();
}

// Chunks balanced by the candidates' fitting cost are not contiguous in the request's
// order (here: the damping alone, the servo with the latency); merged in any chunk
// order and concluded, they are the direct diagnosis with that candidate order.
TEST(DiagnoseJob, CostBalancedChunksInAnyOrderAreTheWholeJob) {
  JobRequest req = testing::SmallDiagnosisRequest();
  req.diagnosis.candidates = {"actuator", "structural_damping", "sensor_delay"};
  diagnosis::DiagnosisOptions o = testing::SmallDiagnosisOptions();
  o.candidates = {diagnosis::Effect::kActuator, diagnosis::Effect::kStructuralDamping, diagnosis::Effect::kSensorDelay};
  auto direct = diagnosis::Diagnose(testing::KthModel(), testing::SmallDiagnosisRows(), o, "data");
  ASSERT_TRUE(direct.ok()) << direct.status();
  const std::vector<JobRequest> parts = SplitJob(req, 2);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].diagnosis.candidates, (std::vector<std::string>{"structural_damping"}));  // the heavier first
  EXPECT_EQ(parts[1].diagnosis.candidates, (std::vector<std::string>{"actuator", "sensor_delay"}));
  std::vector<json> docs = RunChunks(parts);
  ASSERT_EQ(docs.size(), parts.size());
  for (bool reversed : {false, true}) {
    std::vector<json> in = docs;
    if (reversed) std::swap(in[0], in[1]);
    StatusOr<json> merged = MergeResultDocuments(JobKind::kDiagnose, in);
    ASSERT_TRUE(merged.ok()) << merged.status();
    ASSERT_TRUE(ConcludeMerged(req, &*merged).ok());
    EXPECT_EQ(Printed(*merged), DiagnosisJson(*direct).dump()) << "reversed " << reversed;
  }
}

// A candidate whose fit failed on its server travels in the chunk's "failed" list
// and is reported, not dropped: a candidate of probability 0 with the reason, and in
// "failed_fits"; the rest is the direct conclusion without that fit.
TEST(DiagnoseJob, AFailedFitTravelsWithItsChunkAndIsReported) {
  const JobRequest req = testing::SmallDiagnosisRequest();
  std::vector<json> docs = RunChunks(SplitJob(req, 2));
  ASSERT_EQ(docs.size(), 2u);
  for (const json& d : docs) {
    ASSERT_TRUE(d.contains("failed"));
    EXPECT_TRUE(d["failed"].empty());
  }
  const std::string why = "hypothesis structural_damping: the model fails at the starting values";
  ASSERT_EQ(docs[0]["fits"].size(), 1u);  // structural_damping, the heavier chunk
  docs[0]["fits"] = json::array();
  docs[0]["failed"] = json::array({{{"effects", "structural_damping"}, {"error", why}}});
  StatusOr<json> merged = MergeResultDocuments(JobKind::kDiagnose, docs);
  ASSERT_TRUE(merged.ok()) << merged.status();
  ASSERT_TRUE(ConcludeMerged(req, &*merged).ok());
  const json printed = json::parse(Printed(*merged));
  ASSERT_EQ(printed["failed_fits"].size(), 1u);
  EXPECT_EQ(printed["failed_fits"][0]["effects"], "structural_damping");
  EXPECT_EQ(printed["failed_fits"][0]["error"], why);
  double total = 0.0;
  bool listed = false;
  for (const json& c : printed["candidates"]) {
    total += c["probability"].get<double>();
    if (c["effect"] == "structural_damping") {
      listed = true;
      EXPECT_EQ(c["probability"].get<double>(), 0.0);
      EXPECT_TRUE(c["held_out_chi2"].is_null());
      EXPECT_EQ(c["evidence"][0], "the fit failed: " + why);
    }
  }
  EXPECT_TRUE(listed);
  EXPECT_NEAR(total, 1.0, 1e-12);

  // The direct conclusion of the same fits, given the same failure.
  const diagnosis::DiagnosisOptions o = testing::SmallDiagnosisOptions();
  auto setup = diagnosis::SetUpDiagnosis(testing::KthModel(), testing::SmallDiagnosisRows(), o, "data");
  ASSERT_TRUE(setup.ok()) << setup.status();
  auto none = diagnosis::FitNone(*setup, o);
  ASSERT_TRUE(none.ok()) << none.status();
  std::vector<diagnosis::FitResult> fits{*none};
  diagnosis::SingleFits singles = diagnosis::FitSingles(*setup, *none, o, 0, 2);  // actuator, sensor_delay
  ASSERT_EQ(singles.fits.size(), 2u);
  EXPECT_TRUE(singles.failed.empty());
  fits.insert(fits.end(), singles.fits.begin(), singles.fits.end());
  auto direct = diagnosis::ConcludeDiagnosis(*setup, fits, o, {{"structural_damping", why}});
  ASSERT_TRUE(direct.ok()) << direct.status();
  EXPECT_EQ(printed.dump(), DiagnosisJson(*direct).dump());

  // The result document gives the failures back.
  auto back = DiagnosisResultOf(req, *merged);
  ASSERT_TRUE(back.ok()) << back.status();
  ASSERT_EQ(back->failed_fits.size(), 1u);
  EXPECT_EQ(back->failed_fits[0].error, why);

  // A failure that names no candidate effect: refused, naming it.
  docs[0]["failed"][0]["effects"] = "warp_drive";
  json bad = MergeResultDocuments(JobKind::kDiagnose, docs).value();
  const Status s = ConcludeMerged(req, &bad);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument) << s;
  EXPECT_NE(s.message().find("failed[0].effects = \"warp_drive\""), std::string::npos) << s;
}

TEST(DiagnoseJob, FitDocumentsAreExactWithNonFiniteNumbers) {
  diagnosis::FitResult f;
  f.hypothesis.effects = {diagnosis::Effect::kActuator, diagnosis::Effect::kSensorDelay};
  f.values = {{0.1, 1.0 / 3.0}, {-0.0}};
  f.intervals = {{{0.0, std::numeric_limits<double>::infinity()}, {1e-300, 2.5}}, {{-1.0, 1.0}}};
  f.omega_factors = Eigen::VectorXd::Constant(3, 1.0 + 1e-16);
  f.aero_correction.c = Eigen::MatrixXcd::Constant(2, 3, {0.1, -0.2});
  f.aero_correction.c(1, 2) = {std::nan(""), 1e-17};
  f.aero_correction.k_ref = 0.7;
  f.chi2_train = 12.5;
  f.chi2_holdout = std::numeric_limits<double>::quiet_NaN();
  f.n_train = 10;
  f.converged = true;
  f.prediction = {{1.0, 2.0}, {-std::numeric_limits<double>::infinity(), 0.1}};
  const json j = FitJson(f);
  StatusOr<diagnosis::FitResult> back = ReadFit(json::parse(j.dump()));
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(FitJson(*back).dump(), j.dump());
  EXPECT_TRUE(std::signbit(back->values[1][0]));
  EXPECT_TRUE(std::isnan(back->chi2_holdout));
  EXPECT_EQ(back->omega_factors[2], 1.0 + 1e-16);

  json broken = j;
  broken["prediction"]["im"].push_back(1.0);
  EXPECT_NE(ReadFit(broken).status().message().find("fit.prediction: re and im differ"), std::string::npos)
      << ReadFit(broken).status();
}

TEST(DiagnoseJob, BadRequestsNameTheFieldAndTheValue) {
  struct Case {
    std::function<void(JobRequest&)> spoil;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {[](JobRequest& r) { r.diagnosis.averages = 0; }, "diagnosis.averages = 0: must be 1..1000000"},
      {[](JobRequest& r) { r.diagnosis.candidates = {"actuator", "gremlins"}; },
       "diagnosis.candidates[1] = \"gremlins\": not a candidate effect (end_plates, "},
      {[](JobRequest& r) { r.diagnosis.candidates = {"actuator", "actuator"}; },
       "diagnosis.candidates[1] = \"actuator\": listed twice"},
      {[](JobRequest& r) { r.diagnosis.aero_correction = "cubic"; },
       "diagnosis.aero_correction = \"cubic\": must be none, common, per-mode or per-term"},
      {[](JobRequest& r) { r.diagnosis.aero_correction_degree = 7; }, "diagnosis.aero_correction_degree = 7: must be 0..3"},
      {[](JobRequest& r) { r.diagnosis.holdout_speeds_m_s = {9.0, -3.0}; }, "diagnosis.holdout_speeds_m_s[1] = -3"},
      {[](JobRequest& r) { r.diagnosis.measured_flutter_speed_m_s = std::nan(""); },
       "diagnosis.measured_flutter_speed_m_s = nan"},
      {[](JobRequest& r) { r.diagnosis.alpha_points = -1; }, "diagnosis.alpha_points = -1: must be 0..100000"},
      {[](JobRequest& r) { r.diagnosis.flutter_speed_sigma = -0.01; },
       "diagnosis.flutter_speed_sigma = -0.01: must be in [0, 1] (0: not evidence)"},
      {[](JobRequest& r) { r.measured.clear(); }, "diagnose: measured: no data points"},
      {[](JobRequest& r) { r.sensors = {"y1"}; }, "diagnose: sensors: not used"},
      {[](JobRequest& r) { r.speeds_m_s = {10.0, 0.0}; }, "speeds_m_s (flutter)[1] = 0: must be > 0"},
  };
  for (const Case& c : cases) {
    JobRequest r = testing::SmallDiagnosisRequest();
    c.spoil(r);
    const Status s = CheckRequest(r);
    EXPECT_EQ(s.code(), StatusCode::kInvalidArgument) << c.expect;
    EXPECT_EQ(s.message().rfind(c.expect, 0), 0u) << s.message();
    // The executor's intake gives the same message through on_done, never a crash.
    StatusOr<json> run = RunJobDocument(r, nullptr);
    EXPECT_EQ(run.status().message(), s.message());
  }
  // Data errors come from the data set, naming the row.
  JobRequest r = testing::SmallDiagnosisRequest();
  r.measured[4].sensor = "y9";
  const StatusOr<json> run = RunJobDocument(r, nullptr);
  EXPECT_EQ(run.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(run.status().message().find("row 5"), std::string::npos) << run.status();
  EXPECT_NE(run.status().message().find("y9"), std::string::npos) << run.status();
}

}  // namespace
}  // namespace aeromu::jobs
