// Value <-> C conversion of every aeromu topic type (idl/wire/values.h):
// round trips (empty, typical, max-size, NaN bit patterns) and the bounds
// checks that reject oversize fields by name. No DDS traffic.
#include "idl/wire/values.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <utility>
#include <string>
#include <vector>

namespace aeromu::wire {
namespace {

// Bitwise equality, so that NaN payloads and -0.0 must survive exactly.
bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool SameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

const double kQuietNan = std::numeric_limits<double>::quiet_NaN();
double PayloadNan() {  // a NaN with a non-default payload
  uint64_t bits = 0x7ff8000000c0ffeeULL;
  double d;
  std::memcpy(&d, &bits, sizeof d);
  return d;
}

void ExpectSame(const JobRequestValue& va, const JobRequestValue& vb) {
  const jobs::JobRequest& a = va.job;
  const jobs::JobRequest& b = vb.job;
  EXPECT_EQ(va.header, vb.header);
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.model_toml, b.model_toml);
  EXPECT_EQ(a.model_hash, b.model_hash);
  EXPECT_TRUE(SameBits(a.speeds_m_s, b.speeds_m_s));
  EXPECT_TRUE(SameBits(a.frequencies_hz, b.frequencies_hz));
  EXPECT_EQ(a.sensors, b.sensors);
  EXPECT_EQ(a.theory, b.theory);
  EXPECT_EQ(a.uncertainty.set, b.uncertainty.set);
  ASSERT_EQ(a.uncertainty.coefficients.size(), b.uncertainty.coefficients.size());
  for (size_t i = 0; i < a.uncertainty.coefficients.size(); ++i) {
    const jobs::CoefficientRange &x = a.uncertainty.coefficients[i], &y = b.uncertainty.coefficients[i];
    EXPECT_EQ(x.mode, y.mode);
    EXPECT_EQ(x.first_term, y.first_term);
    EXPECT_EQ(x.last_term, y.last_term);
    EXPECT_TRUE(SameBits(x.weight, y.weight)) << i;
  }
  EXPECT_EQ(a.uncertainty.structure, b.uncertainty.structure);
  EXPECT_TRUE(SameBits(a.uncertainty.alpha, b.uncertainty.alpha));
  EXPECT_EQ(a.uncertainty.realisation, b.uncertainty.realisation);
  ASSERT_EQ(a.uncertainty.alpha_table.size(), b.uncertainty.alpha_table.size());
  for (size_t i = 0; i < a.uncertainty.alpha_table.size(); ++i) {
    EXPECT_TRUE(SameBits(a.uncertainty.alpha_table[i].first, b.uncertainty.alpha_table[i].first)) << i;
    EXPECT_TRUE(SameBits(a.uncertainty.alpha_table[i].second, b.uncertainty.alpha_table[i].second)) << i;
  }
  EXPECT_EQ(a.uncertainty.validated_model_hash, b.uncertainty.validated_model_hash);
  const jobs::ValidationSpec &x = a.validation, &y = b.validation;
  EXPECT_EQ(x.noise, y.noise);
  EXPECT_EQ(x.averages, y.averages);
  EXPECT_TRUE(SameBits(x.confidence, y.confidence));
  EXPECT_TRUE(SameBits(x.band_min_hz, y.band_min_hz));
  EXPECT_TRUE(SameBits(x.band_max_hz, y.band_max_hz));
  EXPECT_EQ(x.alpha_intervals, y.alpha_intervals);
  EXPECT_EQ(x.estimate_weights, y.estimate_weights);
  EXPECT_EQ(x.weight_grouping, y.weight_grouping);
  EXPECT_EQ(x.points_total, y.points_total);
  ASSERT_EQ(a.measured.size(), b.measured.size());
  for (size_t i = 0; i < a.measured.size(); ++i) {
    EXPECT_TRUE(SameBits(a.measured[i].speed_m_s, b.measured[i].speed_m_s));
    EXPECT_TRUE(SameBits(a.measured[i].frequency_hz, b.measured[i].frequency_hz));
    EXPECT_EQ(a.measured[i].sensor, b.measured[i].sensor);
    EXPECT_TRUE(SameBits(a.measured[i].re, b.measured[i].re));
    EXPECT_TRUE(SameBits(a.measured[i].im, b.measured[i].im)) << i;
    ASSERT_EQ(a.measured[i].coherence.has_value(), b.measured[i].coherence.has_value()) << i;
    if (a.measured[i].coherence) {
      EXPECT_TRUE(SameBits(*a.measured[i].coherence, *b.measured[i].coherence)) << i;
    }
  }
  EXPECT_EQ(va.chunk, vb.chunk);
  EXPECT_TRUE(SameBits(a.envelope_min_speed_m_s, b.envelope_min_speed_m_s));
  EXPECT_TRUE(SameBits(a.envelope_max_frequency_hz, b.envelope_max_frequency_hz));
  EXPECT_EQ(a.model_source, b.model_source);
  const jobs::DiagnosisSpec &p = a.diagnosis, &q = b.diagnosis;
  EXPECT_EQ(p.averages, q.averages);
  EXPECT_TRUE(SameBits(p.holdout_speeds_m_s, q.holdout_speeds_m_s));
  EXPECT_EQ(p.candidates, q.candidates);
  EXPECT_EQ(p.hann_window, q.hann_window);
  EXPECT_EQ(p.aero_correction, q.aero_correction);
  EXPECT_EQ(p.aero_correction_degree, q.aero_correction_degree);
  EXPECT_EQ(p.aero_correction_motion_only, q.aero_correction_motion_only);
  ASSERT_EQ(p.measured_flutter_speed_m_s.has_value(), q.measured_flutter_speed_m_s.has_value());
  if (p.measured_flutter_speed_m_s) {
    EXPECT_TRUE(SameBits(*p.measured_flutter_speed_m_s, *q.measured_flutter_speed_m_s));
  }
  EXPECT_TRUE(SameBits(p.measured_flutter_frequency_hz, q.measured_flutter_frequency_hz));
  EXPECT_EQ(p.measured_flutter_kind, q.measured_flutter_kind);
  EXPECT_EQ(p.alpha_points, q.alpha_points);
  EXPECT_EQ(p.data_source, q.data_source);
  EXPECT_EQ(p.fits_only, q.fits_only);
  EXPECT_TRUE(SameBits(p.flutter_speed_sigma, q.flutter_speed_sigma));
}

void ExpectSame(const JobResultValue& a, const JobResultValue& b) {
  EXPECT_EQ(a.header, b.header);
  EXPECT_EQ(a.server_id, b.server_id);
  EXPECT_EQ(a.chunk, b.chunk);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.message, b.message);
  EXPECT_EQ(a.result_json, b.result_json);
  ASSERT_EQ(a.arrays.size(), b.arrays.size());
  for (size_t i = 0; i < a.arrays.size(); ++i) {
    EXPECT_EQ(a.arrays[i].name, b.arrays[i].name);
    EXPECT_EQ(a.arrays[i].rows, b.arrays[i].rows);
    EXPECT_EQ(a.arrays[i].cols, b.arrays[i].cols);
    EXPECT_TRUE(SameBits(a.arrays[i].data, b.arrays[i].data)) << i;
  }
}

// Stores `raw` in a C enum field as a foreign writer would: a static_cast to a
// value outside the enum's range is undefined in C++, a byte copy is not.
template <typename C>
void SetRaw(C& field, uint32_t raw) {
  static_assert(sizeof field == sizeof raw);
  std::memcpy(&field, &raw, sizeof raw);
}

template <typename V>
V RoundTrip(const V& value) {
  CSample<typename WireTraits<V>::CType> c;
  const Status st = ToC(value, &c);
  EXPECT_TRUE(st.ok()) << st;
  StatusOr<V> back = FromC(c.c());
  EXPECT_TRUE(back.ok()) << back.status();
  return back.ok() ? *back : V{};
}

JobRequestValue TypicalRequest() {
  JobRequestValue v;
  jobs::JobRequest& j = v.job;
  v.header = {"host-1234-abcdef", 42, "server-a"};
  j.kind = jobs::JobKind::kMuval;
  j.model_toml = "[structure]\nsemispan = 1.2\n# ünïcode and an embedded \0 NUL byte";
  j.model_toml.push_back('\0');
  j.model_hash = "sha256:0123456789abcdef";
  j.speeds_m_s = {10.0, 10.5, kQuietNan, -0.0, std::numeric_limits<double>::infinity()};
  j.frequencies_hz = {1.0, PayloadNan(), 20.0};
  j.sensors = {"y1", "y2", ""};
  j.theory = aero::Theory::kLiftingLine;
  j.uncertainty.set = jobs::CoefficientSet::kListed;
  j.uncertainty.coefficients = {{1, 1, 3, 1.0}, {jobs::CoefficientRange::kFlap, 2, jobs::CoefficientRange::kLastTerm, PayloadNan()}};
  j.uncertainty.structure = robust::UncertaintyStructure::kModalParticipation;
  j.uncertainty.alpha = 0.13;
  j.uncertainty.realisation = robust::LftRealisation::kPaper;
  j.uncertainty.alpha_table = {{0.05, 0.2}, {0.5, PayloadNan()}, {-0.0, kQuietNan}};  // any bits: checked by the job
  j.uncertainty.validated_model_hash = "00ff00ff00ff00ff";
  j.validation = {robust::NoiseModel::kCoherence, 29, 0.99, 1.0, PayloadNan(), 12, true,
                  robust::WeightGrouping::kMode, 3600};
  j.measured = {{15.0, 1.0, "y1", 1.23e-3, -4.5e-4, 0.97}, {15.0, 1.05, "y2", PayloadNan(), kQuietNan, std::nullopt}};
  v.chunk = {40, 2, 5};
  j.envelope_min_speed_m_s = 12.5;
  j.envelope_max_frequency_hz = PayloadNan();  // the wire layer carries any bits; the job layer checks them
  j.model_source = "models/goland wing ünï.toml";
  j.diagnosis.averages = -3;  // any value: checked by the job
  j.diagnosis.holdout_speeds_m_s = {14.0, PayloadNan()};
  j.diagnosis.candidates = {"actuator", "sensor_delay", "not-an-effect"};
  j.diagnosis.hann_window = false;
  j.diagnosis.aero_correction = "per-term";
  j.diagnosis.aero_correction_degree = 2;
  j.diagnosis.aero_correction_motion_only = true;
  j.diagnosis.measured_flutter_speed_m_s = -0.0;
  j.diagnosis.measured_flutter_frequency_hz = kQuietNan;
  j.diagnosis.measured_flutter_kind = "offset";
  j.diagnosis.alpha_points = 7;
  j.diagnosis.data_source = "data/ünï tunnel.csv";
  j.diagnosis.fits_only = true;
  j.diagnosis.flutter_speed_sigma = 0.03;
  return v;
}

// 0 (the flutter point not evidence) travels as its own flag: a 0 on the wire without
// it is an older client's, which gets the default.
TEST(WireValues, FlutterSigmaZeroIsNotEvidenceNotTheDefault) {
  JobRequestValue v = TypicalRequest();
  v.job.diagnosis.flutter_speed_sigma = 0.0;
  EXPECT_EQ(RoundTrip(v).job.diagnosis.flutter_speed_sigma, 0.0);
  v.job.diagnosis.flutter_speed_sigma = jobs::DiagnosisSpec{}.flutter_speed_sigma;
  EXPECT_EQ(RoundTrip(v).job.diagnosis.flutter_speed_sigma, 0.015);
  // An older client's sample lacks both members: they read as zero and false.
  CSample<aeromu_JobRequest> c;
  ASSERT_TRUE(ToC(v, &c).ok());
  c.c().diagnosis_flutter_speed_sigma = 0.0;
  c.c().diagnosis_flutter_not_evidence = false;
  StatusOr<JobRequestValue> back = FromC(c.c());
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->job.diagnosis.flutter_speed_sigma, 0.015);
}

TEST(WireValues, JobRequestTypicalRoundTripPreservesNanBits) {
  const JobRequestValue v = TypicalRequest();
  ExpectSame(v, RoundTrip(v));
}

TEST(WireValues, JobRequestDefaultRoundTrip) {
  JobRequestValue v;  // every sequence and string empty, every setting its default
  v.job.model_source.clear();
  const JobRequestValue back = RoundTrip(v);
  EXPECT_TRUE(back.job.speeds_m_s.empty());
  EXPECT_TRUE(back.job.model_toml.empty());
  EXPECT_FALSE(back.job.theory.has_value());
  EXPECT_EQ(back.job.uncertainty, jobs::UncertaintySpec{});
  EXPECT_EQ(back.job.validation, jobs::ValidationSpec{});
  EXPECT_EQ(back.job.diagnosis, jobs::DiagnosisSpec{});
  EXPECT_EQ(back.job.model_source, "model_document");  // the wire's "" (not given)
}

TEST(WireValues, JobRequestMaxSizeRoundTrip) {
  JobRequestValue v;
  jobs::JobRequest& j = v.job;
  v.header = {std::string(kMaxIdLength, 'c'), UINT64_MAX, std::string(kMaxIdLength, 's')};
  j.kind = jobs::JobKind::kMu;
  j.model_toml.assign(kMaxModelBytes, 'm');
  j.model_hash.assign(kMaxHashLength, 'h');
  j.speeds_m_s.resize(kMaxSweepPoints);
  j.frequencies_hz.resize(kMaxSweepPoints);
  for (size_t i = 0; i < kMaxSweepPoints; ++i) {
    j.speeds_m_s[i] = (i % 97 == 0) ? PayloadNan() : 0.5 * static_cast<double>(i);
    j.frequencies_hz[i] = 1e-3 * static_cast<double>(i);
  }
  j.sensors.assign(kMaxSensors, std::string(kMaxNameLength, 'y'));
  j.uncertainty.set = jobs::CoefficientSet::kListed;
  j.uncertainty.coefficients.assign(kMaxCoefficients, jobs::CoefficientRange{INT32_MAX, INT32_MIN, -1, kQuietNan});
  j.uncertainty.structure = robust::UncertaintyStructure::kModalParticipation;
  j.uncertainty.alpha = kQuietNan;
  j.uncertainty.realisation = robust::LftRealisation::kPaper;
  j.uncertainty.alpha_table.assign(kMaxAlphaNodes, {PayloadNan(), std::numeric_limits<double>::max()});
  j.uncertainty.validated_model_hash.assign(kMaxHashLength, 'v');
  j.validation = {robust::NoiseModel::kCoherence, INT32_MIN, -1.0, -0.0, kQuietNan, INT32_MAX, true,
                  robust::WeightGrouping::kMode, UINT64_MAX};
  j.measured.assign(kMaxMeasuredRows, jobs::MeasuredPoint{1.0, 2.0, std::string(kMaxNameLength, 'z'), 3.0, PayloadNan()});
  v.chunk = {UINT64_MAX, UINT32_MAX, UINT32_MAX};
  j.envelope_min_speed_m_s = std::numeric_limits<double>::max();
  j.envelope_max_frequency_hz = -0.0;
  j.model_source.assign(kMaxSourceLength, 's');
  ExpectSame(v, RoundTrip(v));
}

TEST(WireValues, EveryContractEnumMapsToItsLiteralAndBack) {
  const std::optional<aero::Theory> theories[] = {std::nullopt, aero::Theory::kStrip, aero::Theory::kLiftingLine,
                                                  aero::Theory::kDlm};
  const aeromu_Theory theory_literals[] = {aeromu_THEORY_MODEL_DEFAULT, aeromu_THEORY_STRIP, aeromu_THEORY_LIFTING_LINE,
                                           aeromu_THEORY_DLM};
  const std::optional<robust::UncertaintyStructure> structures[] = {
      std::nullopt, robust::UncertaintyStructure::kPerCoefficient, robust::UncertaintyStructure::kModalParticipation};
  const aeromu_UncertaintyStructure structure_literals[] = {aeromu_STRUCTURE_DEFAULT, aeromu_STRUCTURE_PER_COEFFICIENT,
                                                            aeromu_STRUCTURE_MODAL_PARTICIPATION};
  const robust::LftRealisation realisations[] = {robust::LftRealisation::kMinimal, robust::LftRealisation::kPaper};
  const aeromu_LftRealisation realisation_literals[] = {aeromu_LFT_MINIMAL, aeromu_LFT_PAPER};
  for (int t = 0; t < 4; ++t)
    for (int s = 0; s < 3; ++s)
      for (int r = 0; r < 2; ++r)
        for (auto set : {jobs::CoefficientSet::kPaper, jobs::CoefficientSet::kAll, jobs::CoefficientSet::kListed}) {
          JobRequestValue v = TypicalRequest();
          v.job.theory = theories[t];
          v.job.uncertainty.structure = structures[s];
          v.job.uncertainty.realisation = realisations[r];
          v.job.uncertainty.set = set;
          CSample<aeromu_JobRequest> c;
          ASSERT_TRUE(ToC(v, &c).ok());
          EXPECT_EQ(c.c().theory, theory_literals[t]);
          EXPECT_EQ(c.c().uncertainty.structure, structure_literals[s]);
          EXPECT_EQ(c.c().uncertainty.realisation, realisation_literals[r]);
          EXPECT_EQ(static_cast<int>(c.c().uncertainty.coefficient_set), static_cast<int>(set));
          EXPECT_EQ(c.c().uncertainty.coefficients._length, 0u);  // reserved: never written
          ExpectSame(v, RoundTrip(v));
        }
}

TEST(WireValues, ValidationEnumsMapToTheirLiteralsAndBack) {
  const std::pair<robust::NoiseModel, aeromu_NoiseModel> noises[] = {{robust::NoiseModel::kNone, aeromu_NOISE_NONE},
                                                                     {robust::NoiseModel::kCoherence, aeromu_NOISE_COHERENCE}};
  const std::pair<robust::WeightGrouping, aeromu_WeightGrouping> groupings[] = {
      {robust::WeightGrouping::kCoefficient, aeromu_WEIGHTS_PER_COEFFICIENT},
      {robust::WeightGrouping::kMode, aeromu_WEIGHTS_PER_MODE}};
  for (const auto& [noise, noise_literal] : noises)
    for (const auto& [grouping, grouping_literal] : groupings) {
      JobRequestValue v = TypicalRequest();
      v.job.validation.noise = noise;
      v.job.validation.weight_grouping = grouping;
      CSample<aeromu_JobRequest> c;
      ASSERT_TRUE(ToC(v, &c).ok());
      EXPECT_EQ(c.c().validation.noise, noise_literal);
      EXPECT_EQ(c.c().validation.weight_grouping, grouping_literal);
      EXPECT_EQ(c.c().uncertainty.alpha_table._length, 3u);
      ExpectSame(v, RoundTrip(v));
    }
}

TEST(WireValues, IdlDefaultsBecomeTheContractDefaults) {
  // What an older or foreign writer that leaves the settings zero sends.
  const JobRequestValue typical = TypicalRequest();  // the sample borrows from it: keep it alive
  CSample<aeromu_JobRequest> c;
  ASSERT_TRUE(ToC(typical, &c).ok());
  c.c().uncertainty.structure = aeromu_STRUCTURE_DEFAULT;
  c.c().uncertainty.realisation = aeromu_LFT_DEFAULT;
  c.c().uncertainty.alpha = 0.0;
  c.c().model_source[0] = '\0';
  c.c().uncertainty.alpha_table = {};
  c.c().uncertainty.validated_model_hash[0] = '\0';
  c.c().validation = {};  // an older client: no validation member
  StatusOr<JobRequestValue> v = FromC(c.c());
  ASSERT_TRUE(v.ok()) << v.status();
  EXPECT_TRUE(v->job.uncertainty.alpha_table.empty());
  EXPECT_TRUE(v->job.uncertainty.validated_model_hash.empty());
  jobs::ValidationSpec old;  // the paper's test, a constant-alpha validation only
  old.alpha_intervals = 0;
  EXPECT_EQ(v->job.validation, old);
  EXPECT_FALSE(v->job.uncertainty.structure.has_value());  // the theory's default
  EXPECT_EQ(v->job.uncertainty.realisation, robust::LftRealisation::kMinimal);
  EXPECT_EQ(v->job.uncertainty.alpha, 1.0);
  EXPECT_EQ(v->job.model_source, "model_document");
}

// A boolean byte other than 0 or 1 (Cyclone DDS 0.10 passes it through; found by
// fuzz_wire) is refused by name, never loaded as a bool (undefined behaviour).
TEST(WireValues, ABooleanByteOtherThanZeroOrOneIsRefusedByName) {
  const JobRequestValue typical = TypicalRequest();
  const unsigned char eight = 8;
  {
    CSample<aeromu_JobRequest> c;
    ASSERT_TRUE(ToC(typical, &c).ok());
    std::memcpy(&c.c().validation.estimate_weights, &eight, 1);
    const StatusOr<JobRequestValue> v = FromC(c.c());
    ASSERT_FALSE(v.ok());
    EXPECT_NE(v.status().message().find("JobRequest.validation.estimate_weights = 8: a boolean is 0 or 1"),
              std::string::npos)
        << v.status();
  }
  {
    CSample<aeromu_JobRequest> c;
    ASSERT_TRUE(ToC(typical, &c).ok());
    std::memcpy(&c.c().diagnosis_fits_only, &eight, 1);
    const StatusOr<JobRequestValue> v = FromC(c.c());
    ASSERT_FALSE(v.ok());
    EXPECT_NE(v.status().message().find("JobRequest.diagnosis_fits_only = 8"), std::string::npos) << v.status();
  }
  CSample<aeromu_JobRequest> c;
  ASSERT_TRUE(ToC(typical, &c).ok());
  const unsigned char one = 1;
  std::memcpy(&c.c().diagnosis_hann_window, &one, 1);
  const StatusOr<JobRequestValue> v = FromC(c.c());
  ASSERT_TRUE(v.ok()) << v.status();
  EXPECT_TRUE(v->job.diagnosis.hann_window);
}

TEST(WireValues, ReservedLiteralsAndMembersAreRefusedByName) {
  // Literals and members of an older contract that no aeromu writer produces:
  // FromC refuses them (the Reader drops such a sample and logs why).
  const JobRequestValue typical = TypicalRequest();
  const std::pair<aeromu_UncertaintyStructure, std::string> reserved[] = {
      {aeromu_STRUCTURE_REPEATED_COMPLEX, "STRUCTURE_REPEATED_COMPLEX (1)"},
      {aeromu_STRUCTURE_REPEATED_REAL, "STRUCTURE_REPEATED_REAL (2)"},
      {aeromu_STRUCTURE_FULL_COMPLEX, "STRUCTURE_FULL_COMPLEX (3)"}};
  for (const auto& [literal, name] : reserved) {
    CSample<aeromu_JobRequest> c;
    ASSERT_TRUE(ToC(typical, &c).ok());
    c.c().uncertainty.structure = literal;
    const StatusOr<JobRequestValue> v = FromC(c.c());
    ASSERT_FALSE(v.ok()) << name;
    EXPECT_EQ(v.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(v.status().message().find("JobRequest.uncertainty.structure: " + name + " is reserved"),
              std::string::npos)
        << v.status();
  }
  CSample<aeromu_JobRequest> c;
  ASSERT_TRUE(ToC(typical, &c).ok());
  aeromu_Name name{};
  std::memcpy(name, "1:1-3", 6);
  c.c().uncertainty.coefficients = {1, 1, &name, false};
  const StatusOr<JobRequestValue> v = FromC(c.c());
  ASSERT_FALSE(v.ok());
  EXPECT_NE(v.status().message().find("JobRequest.uncertainty.coefficients: 1 coefficient names, a reserved member"),
            std::string::npos)
      << v.status();
}

TEST(WireValues, ModelSourceIsCutNotRefused) {
  // A long path only names the model in messages: cut at a UTF-8 boundary.
  JobRequestValue v;
  v.job.model_source = std::string(kMaxSourceLength - 1, 'd') + "\xC3\xA9.toml";
  EXPECT_EQ(RoundTrip(v).job.model_source, std::string(kMaxSourceLength - 1, 'd'));
  v.job.model_source = std::string("a\0b.toml", 8);
  EXPECT_EQ(RoundTrip(v).job.model_source, "a?b.toml");
}

TEST(WireValues, BoundedTextCutsAtUtf8Boundary) {
  const std::string s = "ab\xC3\xA9";  // "abé"
  EXPECT_EQ(BoundedText(s, 3), "ab");
  EXPECT_EQ(BoundedText(s, 4), s);
  EXPECT_EQ(BoundedText(std::string("a\0b", 3), 10), "a?b");
}

TEST(WireValues, JobProgressRoundTrip) {
  for (const JobProgressValue& v :
       {JobProgressValue{}, JobProgressValue{{"c", 7, ""}, "server-b", 3, 10, "p-k speed 13/191"},
        JobProgressValue{{std::string(kMaxIdLength, 'c'), 1, ""}, std::string(kMaxIdLength, 's'), UINT64_MAX,
                         UINT64_MAX, std::string(kMaxMessageLength, 'x')}}) {
    EXPECT_EQ(v, RoundTrip(v));
  }
}

TEST(WireValues, JobResultRoundTripEmptyTypicalAndMax) {
  ExpectSame(JobResultValue{}, RoundTrip(JobResultValue{}));

  JobResultValue typical;
  typical.header = {"client", 9, "server-a"};
  typical.server_id = "server-a";
  typical.chunk = {9, 0, 1};
  typical.status = StatusCode::kNotConverged;
  typical.message = "SolvePk: branch 3 did not converge at 137 m/s";
  typical.result_json = R"({"flutter":[{"speed_m_s":137.0,"frequency_hz":11.2,"branch":2,"kind":"onset"}]})";
  typical.arrays = {{"empty", 0, 0, {}}, {"Phi", 2, 3, {1, 2, 3, kQuietNan, 5, PayloadNan()}}};
  ExpectSame(typical, RoundTrip(typical));

  JobResultValue max;
  max.header = {std::string(kMaxIdLength, 'c'), UINT64_MAX, std::string(kMaxIdLength, 't')};
  max.server_id.assign(kMaxIdLength, 's');
  max.status = StatusCode::kInternal;
  max.message.assign(kMaxMessageLength, 'e');
  max.result_json.assign(kMaxResultJsonBytes, '{');
  max.arrays.assign(kMaxResultArrays, NamedArrayValue{std::string(kMaxNameLength, 'n'), 1, 2, {kQuietNan, -0.0}});
  max.arrays[0].rows = static_cast<uint32_t>(kMaxArrayDoubles);
  max.arrays[0].cols = 1;
  max.arrays[0].data.assign(kMaxArrayDoubles, PayloadNan());
  ExpectSame(max, RoundTrip(max));
}

TEST(WireValues, ServerStatusRoundTrip) {
  for (const ServerStatusValue& v :
       {ServerStatusValue{}, ServerStatusValue{"server-a", "0.1.0", ServerState::kBusy, 2, 16, 16, 3, 12.5, 99},
        ServerStatusValue{std::string(kMaxIdLength, 's'), std::string(kMaxNameLength, 'v'), ServerState::kStopping,
                          UINT32_MAX, UINT32_MAX, UINT32_MAX, UINT32_MAX, 1e9, UINT64_MAX}}) {
    EXPECT_EQ(v, RoundTrip(v));
  }
  ServerStatusValue nan_uptime;
  nan_uptime.uptime_s = PayloadNan();
  EXPECT_TRUE(SameBits(RoundTrip(nan_uptime).uptime_s, PayloadNan()));
}

TEST(WireValues, StatusCodesMapOneToOne) {
  for (int i = 0; i <= static_cast<int>(StatusCode::kInternal); ++i) {
    JobResultValue v;
    v.status = static_cast<StatusCode>(i);
    v.message = StatusCodeName(v.status);
    EXPECT_EQ(RoundTrip(v).ToStatus(), v.ToStatus()) << v.message;
  }
}

// Expects ToC to fail with kInvalidArgument and a message starting with `field`.
template <typename V>
void ExpectRejected(const V& value, const std::string& field) {
  CSample<typename WireTraits<V>::CType> c;
  const Status st = ToC(value, &c);
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument) << st;
  EXPECT_EQ(st.message().rfind(field + ":", 0), 0u) << "message '" << st.message() << "' should name " << field;
}

TEST(WireValues, OversizeFieldsAreRejectedByName) {
  {
    JobRequestValue v = TypicalRequest();
    v.job.uncertainty.alpha_table.assign(kMaxAlphaNodes + 1, {0.1, 0.2});
    ExpectRejected(v, "JobRequest.uncertainty.alpha_table");
    v = TypicalRequest();
    v.job.uncertainty.validated_model_hash.assign(kMaxHashLength + 1, 'h');
    ExpectRejected(v, "JobRequest.uncertainty.validated_model_hash");
    v = TypicalRequest();
    v.job.validation.noise = static_cast<robust::NoiseModel>(7);
    ExpectRejected(v, "JobRequest.validation.noise");
    v = TypicalRequest();
    v.job.validation.weight_grouping = static_cast<robust::WeightGrouping>(-3);
    ExpectRejected(v, "JobRequest.validation.weight_grouping");
  }
  {
    JobRequestValue v = TypicalRequest();
    v.job.model_toml.assign(kMaxModelBytes + 1, 'm');
    ExpectRejected(v, "JobRequest.model_document");
    CSample<aeromu_JobRequest> c;
    const Status st = ToC(v, &c);
    EXPECT_NE(st.message().find("4194305 bytes exceeds the limit of 4194304"), std::string::npos) << st;
  }
  {
    JobRequestValue v = TypicalRequest();
    v.header.client_id.assign(kMaxIdLength + 1, 'c');
    ExpectRejected(v, "JobRequest.header.client_id");
  }
  {
    JobRequestValue v = TypicalRequest();
    v.header.target_server.assign(kMaxIdLength + 1, 't');
    ExpectRejected(v, "JobRequest.header.target_server");
  }
  {
    JobRequestValue v = TypicalRequest();
    v.job.model_hash.assign(kMaxHashLength + 1, 'h');
    ExpectRejected(v, "JobRequest.model_hash");
  }
  {
    JobRequestValue v = TypicalRequest();
    v.job.speeds_m_s.resize(kMaxSweepPoints + 1);
    ExpectRejected(v, "JobRequest.speeds_m_s");
  }
  {
    JobRequestValue v = TypicalRequest();
    v.job.frequencies_hz.resize(kMaxSweepPoints + 1);
    ExpectRejected(v, "JobRequest.frequencies_hz");
  }
  {
    JobRequestValue v = TypicalRequest();
    v.job.sensors.resize(kMaxSensors + 1);
    ExpectRejected(v, "JobRequest.sensors");
    v.job.sensors = {"y1", std::string(kMaxNameLength + 1, 'y')};
    ExpectRejected(v, "JobRequest.sensors[1]");
    v.job.sensors = {std::string("y\0z", 3)};
    ExpectRejected(v, "JobRequest.sensors[0]");
  }
  {
    JobRequestValue v = TypicalRequest();
    v.job.uncertainty.coefficients.resize(kMaxCoefficients + 1);
    ExpectRejected(v, "JobRequest.uncertainty.coefficient_ranges");
  }
  {
    JobRequestValue v = TypicalRequest();
    v.job.model_hash = std::string("a\0b", 3);
    ExpectRejected(v, "JobRequest.model_hash");
  }
  {
    JobRequestValue v = TypicalRequest();
    v.job.measured.resize(kMaxMeasuredRows + 1);
    ExpectRejected(v, "JobRequest.measured");
    v.job.measured.resize(3);
    v.job.measured[2].sensor.assign(kMaxNameLength + 1, 's');
    ExpectRejected(v, "JobRequest.measured[2].sensor");
  }
  {
    JobProgressValue v;
    v.message.assign(kMaxMessageLength + 1, 'x');
    ExpectRejected(v, "JobProgress.message");
    v.message.clear();
    v.server_id.assign(kMaxIdLength + 1, 's');
    ExpectRejected(v, "JobProgress.server_id");
  }
  {
    JobResultValue v;
    v.result_json.assign(kMaxResultJsonBytes + 1, ' ');
    ExpectRejected(v, "JobResult.result_json");
    v.result_json.clear();
    v.arrays.resize(kMaxResultArrays + 1);
    ExpectRejected(v, "JobResult.arrays");
    v.arrays.assign(2, NamedArrayValue{});
    v.arrays[1] = {"big", static_cast<uint32_t>(kMaxArrayDoubles + 1), 1, std::vector<double>(kMaxArrayDoubles + 1)};
    ExpectRejected(v, "JobResult.arrays[1].data");
    v.arrays[1] = {"shape", 2, 2, {1, 2, 3}};
    ExpectRejected(v, "JobResult.arrays[1].data");
    v.arrays[1] = {std::string(kMaxNameLength + 1, 'n'), 0, 0, {}};
    ExpectRejected(v, "JobResult.arrays[1].name");
    v.arrays.clear();
    v.message.assign(kMaxMessageLength + 1, 'm');
    ExpectRejected(v, "JobResult.message");
  }
  {
    ServerStatusValue v;
    v.server_id.assign(kMaxIdLength + 1, 's');
    ExpectRejected(v, "ServerStatus.server_id");
    v.server_id = "s";
    v.version.assign(kMaxNameLength + 1, 'v');
    ExpectRejected(v, "ServerStatus.version");
  }
}

TEST(WireValues, FromCRejectsUnknownEnumByName) {
  const JobRequestValue typical = TypicalRequest();  // the sample borrows from it: keep it alive
  CSample<aeromu_JobRequest> c;
  ASSERT_TRUE(ToC(typical, &c).ok());
  SetRaw(c.c().kind, 99);
  StatusOr<JobRequestValue> v = FromC(c.c());
  ASSERT_FALSE(v.ok());
  EXPECT_EQ(v.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(v.status().message().find("JobRequest.kind: unknown value 99"), std::string::npos) << v.status();

  CSample<aeromu_JobResult> r;
  ASSERT_TRUE(ToC(JobResultValue{}, &r).ok());
  SetRaw(r.c().status, 10);
  EXPECT_NE(FromC(r.c()).status().message().find("JobResult.status: unknown value 10"), std::string::npos);
}

// Sets one enum field of a valid C sample to `value`; FromC must refuse it naming the field and value.
template <typename C, typename Set>
void ExpectFromCRejects(CSample<C>& c, Set set, int64_t value, const std::string& field) {
  set(c.c(), value);
  const auto v = FromC(c.c());
  ASSERT_FALSE(v.ok()) << field << " = " << value;
  EXPECT_EQ(v.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(v.status().message().find(field + ": unknown value " + std::to_string(value)), std::string::npos)
      << v.status();
}

TEST(WireValues, FromCRangeChecksEveryEnum) {
  // One past the last literal and the largest 32-bit value (-1 as an XCDR2
  // enum; the C enums are unsigned) are refused; the last literal is accepted.
  const JobRequestValue typical = TypicalRequest();  // the sample borrows from it: keep it alive
  CSample<aeromu_JobRequest> req;
  ASSERT_TRUE(ToC(typical, &req).ok());
  for (int64_t bad : {int64_t{aeromu_JOB_DIAGNOSE} + 1, int64_t{UINT32_MAX}}) {
    ExpectFromCRejects(req, [](aeromu_JobRequest& c, int64_t x) { SetRaw(c.kind, static_cast<uint32_t>(x)); }, bad,
                       "JobRequest.kind");
  }
  req.c().kind = aeromu_JOB_DIAGNOSE;
  for (int64_t bad : {int64_t{aeromu_THEORY_DLM} + 1, int64_t{UINT32_MAX}}) {
    ExpectFromCRejects(req, [](aeromu_JobRequest& c, int64_t x) { SetRaw(c.theory, static_cast<uint32_t>(x)); }, bad,
                       "JobRequest.theory");
  }
  req.c().theory = aeromu_THEORY_DLM;
  for (int64_t bad : {int64_t{aeromu_STRUCTURE_MODAL_PARTICIPATION} + 1, int64_t{UINT32_MAX}}) {
    ExpectFromCRejects(
        req,
        [](aeromu_JobRequest& c, int64_t x) { SetRaw(c.uncertainty.structure, static_cast<uint32_t>(x)); },
        bad, "JobRequest.uncertainty.structure");
  }
  req.c().uncertainty.structure = aeromu_STRUCTURE_MODAL_PARTICIPATION;
  for (int64_t bad : {int64_t{aeromu_LFT_PAPER} + 1, int64_t{UINT32_MAX}}) {
    ExpectFromCRejects(
        req, [](aeromu_JobRequest& c, int64_t x) { SetRaw(c.uncertainty.realisation, static_cast<uint32_t>(x)); },
        bad, "JobRequest.uncertainty.realisation");
  }
  req.c().uncertainty.realisation = aeromu_LFT_PAPER;
  for (int64_t bad : {int64_t{aeromu_COEFFICIENTS_LISTED} + 1, int64_t{UINT32_MAX}}) {
    ExpectFromCRejects(
        req, [](aeromu_JobRequest& c, int64_t x) { SetRaw(c.uncertainty.coefficient_set, static_cast<uint32_t>(x)); },
        bad, "JobRequest.uncertainty.coefficient_set");
  }
  req.c().uncertainty.coefficient_set = aeromu_COEFFICIENTS_LISTED;
  for (int64_t bad : {int64_t{aeromu_NOISE_COHERENCE} + 1, int64_t{UINT32_MAX}}) {
    ExpectFromCRejects(
        req, [](aeromu_JobRequest& c, int64_t x) { SetRaw(c.validation.noise, static_cast<uint32_t>(x)); }, bad,
        "JobRequest.validation.noise");
  }
  req.c().validation.noise = aeromu_NOISE_COHERENCE;
  for (int64_t bad : {int64_t{aeromu_WEIGHTS_PER_MODE} + 1, int64_t{UINT32_MAX}}) {
    ExpectFromCRejects(
        req, [](aeromu_JobRequest& c, int64_t x) { SetRaw(c.validation.weight_grouping, static_cast<uint32_t>(x)); },
        bad, "JobRequest.validation.weight_grouping");
  }
  req.c().validation.weight_grouping = aeromu_WEIGHTS_PER_MODE;
  StatusOr<JobRequestValue> last = FromC(req.c());
  ASSERT_TRUE(last.ok()) << last.status();
  EXPECT_EQ(last->job.kind, jobs::JobKind::kDiagnose);
  EXPECT_EQ(last->job.theory, aero::Theory::kDlm);
  EXPECT_EQ(last->job.uncertainty.structure, robust::UncertaintyStructure::kModalParticipation);
  EXPECT_EQ(last->job.uncertainty.realisation, robust::LftRealisation::kPaper);
  EXPECT_EQ(last->job.uncertainty.set, jobs::CoefficientSet::kListed);
  EXPECT_EQ(last->job.validation.noise, robust::NoiseModel::kCoherence);
  EXPECT_EQ(last->job.validation.weight_grouping, robust::WeightGrouping::kMode);

  CSample<aeromu_JobResult> res;
  ASSERT_TRUE(ToC(JobResultValue{}, &res).ok());
  for (int64_t bad : {int64_t{aeromu_STATUS_INTERNAL} + 1, int64_t{UINT32_MAX}}) {
    ExpectFromCRejects(res, [](aeromu_JobResult& c, int64_t x) { SetRaw(c.status, static_cast<uint32_t>(x)); }, bad,
                       "JobResult.status");
  }
  CSample<aeromu_ServerStatus> st;
  ASSERT_TRUE(ToC(ServerStatusValue{}, &st).ok());
  for (int64_t bad : {int64_t{aeromu_SERVER_STOPPING} + 1, int64_t{UINT32_MAX}}) {
    ExpectFromCRejects(st, [](aeromu_ServerStatus& c, int64_t x) { SetRaw(c.state, static_cast<uint32_t>(x)); },
                       bad, "ServerStatus.state");
  }
}

TEST(WireValues, ToCRefusesOutOfRangeEnumsByName) {
  // A static_cast'ed C++ enum outside the IDL literals is refused with its
  // field and value, not handed to Cyclone.
  const auto expect = [](const Status& st, const std::string& what) {
    EXPECT_EQ(st.code(), StatusCode::kInvalidArgument) << st;
    EXPECT_EQ(st.message().rfind(what, 0), 0u) << st;
  };
  {
    JobRequestValue v = TypicalRequest();
    v.job.kind = static_cast<jobs::JobKind>(8);
    CSample<aeromu_JobRequest> c;
    expect(ToC(v, &c), "JobRequest.kind: unknown value 8");
  }
  {
    JobRequestValue v = TypicalRequest();
    v.job.theory = static_cast<aero::Theory>(-1);
    CSample<aeromu_JobRequest> c;
    expect(ToC(v, &c), "JobRequest.theory: unknown value -1");
  }
  {
    JobRequestValue v = TypicalRequest();
    v.job.uncertainty.structure = static_cast<robust::UncertaintyStructure>(6);
    CSample<aeromu_JobRequest> c;
    expect(ToC(v, &c), "JobRequest.uncertainty.structure: unknown value 6");
  }
  {
    JobRequestValue v = TypicalRequest();
    v.job.uncertainty.realisation = static_cast<robust::LftRealisation>(3);
    CSample<aeromu_JobRequest> c;
    expect(ToC(v, &c), "JobRequest.uncertainty.realisation: unknown value 3");
  }
  {
    JobRequestValue v = TypicalRequest();
    v.job.uncertainty.set = static_cast<jobs::CoefficientSet>(3);
    CSample<aeromu_JobRequest> c;
    expect(ToC(v, &c), "JobRequest.uncertainty.coefficient_set: unknown value 3");
  }
  {
    JobResultValue v;
    v.status = static_cast<StatusCode>(10);
    CSample<aeromu_JobResult> c;
    expect(ToC(v, &c), "JobResult.status: unknown value 10");
  }
  {
    ServerStatusValue v;
    v.state = static_cast<ServerState>(5);
    CSample<aeromu_ServerStatus> c;
    expect(ToC(v, &c), "ServerStatus.state: unknown value 5");
  }
}

TEST(WireValues, ToCFailingLateFreesWhatItKept) {
  // ToC fails after sensors and coefficient ranges (and, for i = 1, the measured
  // rows) are already kept in the sample's storage: the sample still frees
  // them (the ASan/LSan build reports a leak otherwise).
  for (int i = 0; i < 3; ++i) {
    JobRequestValue v = TypicalRequest();
    v.job.sensors.assign(kMaxSensors, "y");
    v.job.measured.assign(1000, jobs::MeasuredPoint{1.0, 2.0, "y1", 3.0, 4.0});
    if (i == 0) v.job.measured.resize(kMaxMeasuredRows + 1);
    if (i == 1) v.job.measured.back().sensor.assign(kMaxNameLength + 1, 'z');
    if (i == 2) v.job.uncertainty.realisation = static_cast<robust::LftRealisation>(99);
    CSample<aeromu_JobRequest> c;
    EXPECT_EQ(ToC(v, &c).code(), StatusCode::kInvalidArgument) << i;
    CSample<aeromu_JobRequest> moved = std::move(c);  // still owned after a move
    (void)moved;
  }
}

TEST(WireValues, ToCBorrowsBulkDataWithoutCopy) {
  // docs/wire.md, Loans: dds_write serialises synchronously, so doubles are lent, not copied,
  // and nothing is marked for Cyclone to free.
  const JobRequestValue v = TypicalRequest();
  CSample<aeromu_JobRequest> c;
  ASSERT_TRUE(ToC(v, &c).ok());
  EXPECT_EQ(c.c().speeds_m_s._buffer, v.job.speeds_m_s.data());
  EXPECT_FALSE(c.c().speeds_m_s._release);
  EXPECT_FALSE(c.c().model_document._release);
  EXPECT_FALSE(c.c().sensors._release);
  EXPECT_FALSE(c.c().measured._release);
  CSample<aeromu_JobRequest> moved = std::move(c);  // storage stays put across a move
  EXPECT_EQ(std::string(moved.c().sensors._buffer[1]), "y2");
}

}  // namespace
}  // namespace aeromu::wire
