#include "server/jobs/chunking.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

namespace aeromu::jobs {
namespace {

using nlohmann::json;

// The list a kind is split along: frf per frequency band, murs per speed, or
// per frequency band when it has one speed. Either way the chunks' points,
// concatenated, are the whole job's points in order (speed-major).
using Axis = std::vector<double> JobRequest::*;

Axis SplitAxis(const JobRequest& r) {
  switch (r.kind) {
    case JobKind::kFrf: return &JobRequest::frequencies_hz;
    case JobKind::kMurs: return r.speeds_m_s.size() > 1 ? &JobRequest::speeds_m_s : &JobRequest::frequencies_hz;
    default: return nullptr;
  }
}

// The whole job's lowest speed and highest frequency, unless an outer split
// (client across servers) already pinned them. Non-finite or non-positive
// values are skipped: the chunk's own list check reports them.
void PinEnvelope(JobRequest* r) {
  if (r->envelope_min_speed_m_s == 0.0) {
    double u = 0.0;
    for (double v : r->speeds_m_s)
      if (std::isfinite(v) && v > 0.0 && (u == 0.0 || v < u)) u = v;
    r->envelope_min_speed_m_s = u;
  }
  if (r->envelope_max_frequency_hz == 0.0) {
    double f = 0.0;
    for (double v : r->frequencies_hz)
      if (std::isfinite(v) && v > f) f = v;
    r->envelope_max_frequency_hz = f;
  }
}

}  // namespace

bool IsSplittable(JobKind kind) { return kind == JobKind::kFrf || kind == JobKind::kMurs; }

std::vector<JobRequest> SplitJob(const JobRequest& request, int max_chunks) {
  const Axis axis = SplitAxis(request);
  if (!axis || max_chunks <= 1 || (request.*axis).size() < 2) return {request};
  // Parts are copies of `skeleton`, which lacks the split list, so a 10^6-point
  // sweep is not copied once per chunk.
  JobRequest skeleton = request;
  PinEnvelope(&skeleton);
  const std::vector<double> points = std::move(skeleton.*axis);
  (skeleton.*axis).clear();
  const std::size_t n = points.size();
  const std::size_t chunks = std::min<std::size_t>(static_cast<std::size_t>(max_chunks), n);
  std::vector<JobRequest> out;
  out.reserve(chunks);
  std::size_t begin = 0;
  for (std::size_t c = 0; c < chunks; ++c) {
    const std::size_t end = begin + n / chunks + (c < n % chunks ? 1 : 0);
    out.push_back(skeleton);
    (out.back().*axis).assign(points.begin() + static_cast<std::ptrdiff_t>(begin),
                              points.begin() + static_cast<std::ptrdiff_t>(end));
    begin = end;
  }
  return out;
}

StatusOr<nlohmann::json> MergeResultDocuments(const JobRequest& request, std::vector<nlohmann::json> chunks) {
  if (chunks.empty()) return InvalidArgument("MergeResults: no chunks");
  if (chunks.size() == 1) return std::move(chunks.front());
  if (!IsSplittable(request.kind))
    return InvalidArgument(std::string("MergeResults: job kind ") + JobKindName(request.kind) +
                           " is not split into chunks");
  json& merged = chunks.front();
  if (!merged.is_object()) return InvalidArgument("MergeResults: chunk 0 is not a JSON object");
  const json no_provenance;
  const json& provenance = merged.contains("provenance") ? merged["provenance"] : no_provenance;
  // A list a chunk's points are appended to; the merged document owns them.
  auto append = [](json& to, json& from, std::size_t c) -> Status {
    if (!to.is_array() || !from.is_array())
      return InvalidArgument("MergeResults: chunk " + std::to_string(c) + " has no point list");
    for (json& p : from) to.push_back(std::move(p));
    return Status::Ok();
  };
  for (std::size_t c = 1; c < chunks.size(); ++c) {
    json& part = chunks[c];
    if (!part.is_object()) return InvalidArgument("MergeResults: chunk " + std::to_string(c) + " is not a JSON object");
    const json& p = part.contains("provenance") ? part["provenance"] : no_provenance;
    if (p != provenance)
      return Status(StatusCode::kFailedPrecondition,
                    "MergeResults: chunk " + std::to_string(c) + " ran with other solver settings (provenance differs)");
    if (request.kind == JobKind::kFrf) {
      // Same sensors in the same order; append each sensor's points.
      if (!part["sensors"].is_array() || part["sensors"].size() != merged["sensors"].size())
        return InvalidArgument("MergeResults: chunk " + std::to_string(c) + " has other sensors");
      for (std::size_t s = 0; s < merged["sensors"].size(); ++s)
        AEROMU_RETURN_IF_ERROR(append(merged["sensors"][s]["points"], part["sensors"][s]["points"], c));
    } else if (request.kind == JobKind::kMurs) {
      AEROMU_RETURN_IF_ERROR(append(merged["points"], part["points"], c));
    }
  }
  return std::move(merged);
}

StatusOr<std::string> MergeResults(const JobRequest& request, const std::vector<std::string>& chunk_json) {
  if (chunk_json.size() == 1) return chunk_json.front();
  std::vector<json> docs;
  docs.reserve(chunk_json.size());
  try {
    for (const std::string& text : chunk_json) docs.push_back(json::parse(text));
    AEROMU_ASSIGN_OR_RETURN(const json merged, MergeResultDocuments(request, std::move(docs)));
    return merged.dump();
  } catch (const json::exception& e) {
    return InvalidArgument(std::string("MergeResults: malformed chunk result: ") + e.what());
  }
}

}  // namespace aeromu::jobs
