// Wire <-> job-layer conversions (server/convert.h): every field both ways,
// enum mapping, invalid values named.
#include "server/convert.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace aeromu::service {
namespace {

wire::JobRequestValue FullWireRequest() {
  wire::JobRequestValue w;
  w.header = {"host-1-abc", 42, "srv-a"};
  w.kind = wire::JobKind::kMuval;
  w.model_document = "[model]\nname = \"x\"\n";
  w.model_hash = "sha256:0123";
  w.speeds_m_s = {10.0, 12.5};
  w.frequencies_hz = {1.0, -0.0, 3.0};
  w.sensors = {"y1", "y2"};
  w.theory = wire::Theory::kLiftingLine;
  w.uncertainty.coefficients = {"all"};
  w.uncertainty.structure = wire::UncertaintyStructure::kRepeatedReal;
  w.uncertainty.alpha = 0.13;
  w.measured = {{12.0, 3.5, "y1", 1e-3, -2e-3}};
  w.chunk = {42, 0, 1};
  return w;
}

TEST(Convert, RequestRoundTripKeepsEveryField) {
  const wire::JobRequestValue w = FullWireRequest();
  StatusOr<jobs::JobRequest> r = ToJobRequest(w);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->kind, jobs::JobKind::kMuval);
  EXPECT_EQ(r->model_toml, w.model_document);
  EXPECT_EQ(r->model_hash, w.model_hash);
  EXPECT_EQ(r->theory, std::optional<std::string>("lifting-line"));
  EXPECT_EQ(r->speeds_m_s, w.speeds_m_s);
  EXPECT_TRUE(std::signbit(r->frequencies_hz[1]));
  EXPECT_EQ(r->sensors, w.sensors);
  EXPECT_EQ(r->alpha, 0.13);
  EXPECT_EQ(r->uncertain_coefficients, w.uncertainty.coefficients);
  EXPECT_EQ(r->uncertainty_structure, "repeated-real");
  ASSERT_EQ(r->measured.size(), 1u);
  EXPECT_EQ(r->measured[0].sensor, "y1");
  EXPECT_EQ(r->measured[0].im, -2e-3);
  StatusOr<wire::JobRequestValue> back = ToWireRequest(*r, w.header, w.chunk);
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(*back, w);
}

TEST(Convert, EveryKindTheoryAndStructureMapsBothWays) {
  for (jobs::JobKind k : {jobs::JobKind::kModes, jobs::JobKind::kFrf, jobs::JobKind::kFlutter,
                          jobs::JobKind::kMuval, jobs::JobKind::kMurs, jobs::JobKind::kRobust,
                          jobs::JobKind::kMu}) {
    StatusOr<jobs::JobKind> again = ToJobKind(ToWireKind(k));
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(*again, k);
  }
  for (wire::Theory t : {wire::Theory::kModelDefault, wire::Theory::kStrip, wire::Theory::kLiftingLine}) {
    auto j = ToJobTheory(t);
    ASSERT_TRUE(j.ok());
    auto again = ToWireTheory(*j);
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(*again, t);
  }
  for (wire::UncertaintyStructure s :
       {wire::UncertaintyStructure::kDefault, wire::UncertaintyStructure::kRepeatedComplex,
        wire::UncertaintyStructure::kRepeatedReal, wire::UncertaintyStructure::kFullComplex}) {
    auto j = ToJobStructure(s);
    ASSERT_TRUE(j.ok());
    auto again = ToWireStructure(*j);
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(*again, s);
  }
}

TEST(Convert, InvalidValuesNameTheField) {
  wire::JobRequestValue w = FullWireRequest();
  w.kind = static_cast<wire::JobKind>(99);
  auto r = ToJobRequest(w);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("JobRequest.kind: unknown value 99"), std::string::npos);

  w = FullWireRequest();
  w.theory = static_cast<wire::Theory>(7);
  r = ToJobRequest(w);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("JobRequest.theory"), std::string::npos);

  w = FullWireRequest();
  w.uncertainty.structure = static_cast<wire::UncertaintyStructure>(7);
  r = ToJobRequest(w);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("JobRequest.uncertainty.structure"), std::string::npos);

  w = FullWireRequest();
  w.uncertainty.alpha = std::numeric_limits<double>::quiet_NaN();
  r = ToJobRequest(w);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("JobRequest.uncertainty.alpha"), std::string::npos);

  jobs::JobRequest j;
  j.theory = "vortex-lattice";
  auto wr = ToWireRequest(j, {});
  ASSERT_FALSE(wr.ok());
  EXPECT_NE(wr.status().message().find("JobRequest.theory"), std::string::npos);
  j.theory.reset();
  j.uncertainty_structure = "diagonal";
  wr = ToWireRequest(j, {});
  ASSERT_FALSE(wr.ok());
  EXPECT_NE(wr.status().message().find("JobRequest.uncertainty.structure"), std::string::npos);
}

TEST(Convert, AlphaZeroMeansTheJobDefault) {
  wire::JobRequestValue w = FullWireRequest();
  w.uncertainty.alpha = 0.0;
  auto r = ToJobRequest(w);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->alpha, jobs::JobRequest{}.alpha);
}

TEST(Convert, ResultRoundTripAndBounds) {
  jobs::JobResult ok;
  ok.json = R"({"a":1})";
  const wire::RequestHeaderValue h{"c", 7, "s"};
  const wire::ChunkInfoValue ch{5, 1, 3};
  wire::JobResultValue w = ToWireResult(ok, h, ch, "srv");
  EXPECT_EQ(w.header, h);
  EXPECT_EQ(w.chunk, ch);
  EXPECT_EQ(w.server_id, "srv");
  EXPECT_EQ(w.status, StatusCode::kOk);
  EXPECT_EQ(w.result_json, ok.json);
  jobs::JobResult back = ToJobResult(w);
  EXPECT_TRUE(back.status.ok());
  EXPECT_EQ(back.json, ok.json);

  jobs::JobResult err;
  err.status = Status(StatusCode::kNotConverged, std::string(3000, 'x') + std::string(1, '\0'));
  err.json = "ignored";
  w = ToWireResult(err, h, ch, "srv");
  EXPECT_EQ(w.status, StatusCode::kNotConverged);
  EXPECT_LE(w.message.size(), wire::kMaxMessageLength);
  EXPECT_TRUE(w.result_json.empty());
  back = ToJobResult(w);
  EXPECT_EQ(back.status.code(), StatusCode::kNotConverged);
  EXPECT_TRUE(back.json.empty());
}

TEST(Convert, BoundedTextCutsAtUtf8Boundary) {
  const std::string s = "ab\xC3\xA9";  // "abé"
  EXPECT_EQ(BoundedText(s, 3), "ab");
  EXPECT_EQ(BoundedText(s, 4), s);
  EXPECT_EQ(BoundedText(std::string("a\0b", 3), 10), "a?b");
}

}  // namespace
}  // namespace aeromu::service
