#include "server/jobs/chunking.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <nlohmann/json.hpp>

namespace aeromu::jobs {
namespace {

using nlohmann::json;

// The whole job's lowest speed and highest frequency, unless an outer split
// (client across servers) already pinned them. Non-finite or non-positive
// values are skipped: the chunk's own checks report them.
void PinEnvelope(JobRequest* r) {
  double u = 0.0, f = 0.0;
  auto speed = [&](double v) {
    if (std::isfinite(v) && v > 0.0 && (u == 0.0 || v < u)) u = v;
  };
  auto frequency = [&](double v) {
    if (std::isfinite(v) && v > f) f = v;
  };
  for (double v : r->speeds_m_s) speed(v);
  for (double v : r->frequencies_hz) frequency(v);
  for (const MeasuredPoint& p : r->measured) {
    speed(p.speed_m_s);
    frequency(p.frequency_hz);
  }
  if (r->envelope_min_speed_m_s == 0.0) r->envelope_min_speed_m_s = u;
  if (r->envelope_max_frequency_hz == 0.0) r->envelope_max_frequency_hz = f;
}

// Contiguous, as even as possible chunks of the list `axis`. Parts are copies
// of a skeleton without that list, so a 10^6-point sweep is not copied once
// per chunk.
template <typename T>
std::vector<JobRequest> SplitAlong(const JobRequest& request, std::vector<T> JobRequest::*axis, int max_chunks) {
  if (max_chunks <= 1 || (request.*axis).size() < 2) return {request};
  JobRequest skeleton = request;
  PinEnvelope(&skeleton);
  const std::vector<T> points = std::move(skeleton.*axis);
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

// A number of a result document, with null (an infinite bound) as +inf.
double Number(const json& v) {
  return v.is_number() ? v.get<double>() : std::numeric_limits<double>::infinity();
}

// muval: the points in order; the minima and the alphas derived from them are
// the ones of the chunk holding the minimum (the first such chunk, as the
// whole job keeps the first point attaining it), so no value is recomputed.
Status MergeMuval(json& merged, json& part, std::size_t c, std::size_t offset) {
  if (Number(part["min_mu_val"]) < Number(merged["min_mu_val"])) {
    merged["min_mu_val"] = part["min_mu_val"];
    merged["alpha_required"] = part["alpha_required"];
    if (part.contains("critical_point") && part["critical_point"].is_number_integer())
      merged["critical_point"] = part["critical_point"].get<std::int64_t>() + static_cast<std::int64_t>(offset);
  }
  if (Number(part["min_mu_val_upper"]) < Number(merged["min_mu_val_upper"])) {
    merged["min_mu_val_upper"] = part["min_mu_val_upper"];
    merged["alpha_required_lower_bound"] = part["alpha_required_lower_bound"];
  }
  if (!merged["points"].is_array() || !part["points"].is_array())
    return InvalidArgument("MergeResults: chunk " + std::to_string(c) + " has no point list");
  for (json& p : part["points"]) merged["points"].push_back(std::move(p));
  return Status::Ok();
}

}  // namespace

bool IsSplittable(JobKind kind) {
  return kind == JobKind::kFrf || kind == JobKind::kMurs || kind == JobKind::kMuval;
}

std::size_t SweepPoints(const JobRequest& r) {
  switch (r.kind) {
    case JobKind::kFrf: return r.frequencies_hz.size();
    case JobKind::kMurs: return r.speeds_m_s.size() * std::max<std::size_t>(r.frequencies_hz.size(), 1);
    case JobKind::kMuval: return r.measured.size();
    default: return 1;
  }
}

std::vector<JobRequest> SplitJob(const JobRequest& request, int max_chunks) {
  switch (request.kind) {
    case JobKind::kFrf: return SplitAlong(request, &JobRequest::frequencies_hz, max_chunks);
    case JobKind::kMurs:
      // Per speed, or per frequency band when it has one speed: either way the
      // chunks' points, concatenated, are the whole job's (speed-major).
      return SplitAlong(request, request.speeds_m_s.size() > 1 ? &JobRequest::speeds_m_s : &JobRequest::frequencies_hz,
                        max_chunks);
    case JobKind::kMuval: {
      // Per measured point, of the selected sensors only (the whole job skips
      // the others, so a chunk without a selected point would fail alone).
      if (request.sensors.empty()) return SplitAlong(request, &JobRequest::measured, max_chunks);
      JobRequest selected = request;
      selected.measured.clear();
      for (const MeasuredPoint& p : request.measured)
        if (std::find(request.sensors.begin(), request.sensors.end(), p.sensor) != request.sensors.end())
          selected.measured.push_back(p);
      if (selected.measured.empty()) return {request};
      return SplitAlong(selected, &JobRequest::measured, max_chunks);
    }
    default: return {request};
  }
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
    } else if (request.kind == JobKind::kMuval) {
      AEROMU_RETURN_IF_ERROR(MergeMuval(merged, part, c, merged["points"].size()));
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
