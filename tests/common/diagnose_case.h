// A small, fast gap-diagnosis case for the job-layer, client and server tests:
// the KTH lab wing with an 8 ms sensor latency as the truth, measured at 6, 9
// and 12 m/s (12 held out) on 13 lines (2-14 Hz) with seeded Bendat-Piersol
// noise, three candidates that keep the modes and the table (no rebuild), a
// short p-k range and a few alpha_required points. For tests only.
#pragma once

#include <string>
#include <vector>

#include "core/diagnosis/diagnose.h"
#include "jobs/job.h"
#include "tests/common/kth_jobs.h"
#include "tests/common/synthetic_frf.h"

namespace aeromu::testing {

inline std::vector<io::MeasuredFrfRow> SmallDiagnosisRows() {
  aeroelastic::WingModel truth = KthModel();
  for (auto& s : truth.structure.sensors) s.delay_s = 0.008;
  std::vector<double> f;
  for (int i = 0; i <= 12; ++i) f.push_back(2.0 + i);
  return SyntheticFrfRows(truth, {6.0, 9.0, 12.0}, f, 0.95, 29, 5);
}

inline const std::vector<std::string>& SmallDiagnosisCandidates() {
  static const std::vector<std::string> kNames = {"actuator", "sensor_delay", "structural_damping"};
  return kNames;
}

/// The case as options of a direct diagnosis::Diagnose call.
inline diagnosis::DiagnosisOptions SmallDiagnosisOptions() {
  diagnosis::DiagnosisOptions o;
  o.data.averages = 29;
  o.data.holdout_speeds_m_s = {12.0};
  o.forward.hann_window = false;
  o.candidates.clear();
  for (const std::string& n : SmallDiagnosisCandidates()) o.candidates.push_back(*diagnosis::ParseEffect(n));
  o.flutter_speeds_m_s = {10.0, 14.0, 18.0, 22.0, 26.0};
  o.alpha_points = 4;
  return o;
}

/// The same case as a diagnose job request.
inline jobs::JobRequest SmallDiagnosisRequest() {
  jobs::JobRequest r = KthJob(jobs::JobKind::kDiagnose);
  r.model_source = kKthModelPath;
  r.measured = SmallDiagnosisRows();
  r.speeds_m_s = {10.0, 14.0, 18.0, 22.0, 26.0};
  jobs::DiagnosisSpec& d = r.diagnosis;
  d.averages = 29;
  d.holdout_speeds_m_s = {12.0};
  d.hann_window = false;
  d.candidates = SmallDiagnosisCandidates();
  d.alpha_points = 4;
  return r;
}

}  // namespace aeromu::testing
