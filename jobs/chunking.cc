#include "jobs/chunking.h"

#include <algorithm>
#include <exception>

#include "jobs/job_kind.h"

namespace aeromu::jobs {

using nlohmann::json;

bool IsSplittable(JobKind kind) {
  const StatusOr<const JobKindSpec*> spec = FindKind(kind);
  return spec.ok() && (*spec)->split != nullptr && (*spec)->merge != nullptr;
}

std::size_t SweepPoints(const JobRequest& r) {
  const StatusOr<const JobKindSpec*> spec = FindKind(r.kind);
  return spec.ok() ? (*spec)->sweep_points(r) : 1;
}

std::vector<JobRequest> SplitJob(const JobRequest& request, int max_chunks) {
  const StatusOr<const JobKindSpec*> spec = FindKind(request.kind);
  if (!spec.ok() || (*spec)->split == nullptr || max_chunks <= 1) return {request};
  return (*spec)->split(request, max_chunks);
}

std::vector<std::pair<std::size_t, std::size_t>> ChunkRanges(std::size_t n, std::size_t chunks) {
  chunks = std::max<std::size_t>(1, std::min(chunks, n));
  std::vector<std::pair<std::size_t, std::size_t>> out;
  out.reserve(chunks);
  std::size_t begin = 0;
  for (std::size_t c = 0; c < chunks; ++c) {
    const std::size_t end = begin + n / chunks + (c < n % chunks ? 1 : 0);
    out.emplace_back(begin, end);
    begin = end;
  }
  return out;
}

std::vector<std::pair<std::size_t, std::size_t>> CostRanges(const std::vector<double>& cost, std::size_t chunks) {
  const std::size_t n = cost.size();
  chunks = std::max<std::size_t>(1, std::min(chunks, n));
  double total = 0.0;
  for (double c : cost) total += std::max(c, 0.0);
  const double share = total / static_cast<double>(chunks);
  std::vector<std::pair<std::size_t, std::size_t>> out;
  std::size_t begin = 0;
  double load = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double c = std::max(cost[i], 0.0);
    // Close the range before a point that would overfill it, or wherever the chunks left
    // can hold each point left alone (the light tail then evens out the workers' ends);
    // the last takes the rest.
    const std::size_t left = chunks - out.size() - 1;  // chunks after this one
    if (i > begin && left > 0 && (load + c > share || n - i <= left)) {
      out.emplace_back(begin, i);
      begin = i;
      load = 0.0;
    }
    load += c;
  }
  if (begin < n) out.emplace_back(begin, n);
  return out;
}

std::vector<std::vector<std::size_t>> CostBalancedChunks(const std::vector<double>& cost, std::size_t chunks) {
  const std::size_t n = cost.size();
  chunks = std::max<std::size_t>(1, std::min(chunks, n));
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
  std::vector<std::vector<std::size_t>> out(chunks);
  std::vector<double> load(chunks, 0.0);
  for (std::size_t i : order) {
    const std::size_t c = static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    out[c].push_back(i);
    load[c] += cost[i];
  }
  std::vector<std::pair<double, std::vector<std::size_t>>> groups;
  for (std::size_t c = 0; c < chunks; ++c)
    if (!out[c].empty()) {
      std::sort(out[c].begin(), out[c].end());
      groups.push_back({load[c], std::move(out[c])});
    }
  // The heaviest first: workers taking the chunks in turn then end together (one fit
  // far costlier than the rest, queued last, left one worker alone at the end).
  std::sort(groups.begin(), groups.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  std::vector<std::vector<std::size_t>> sorted;
  for (auto& g : groups) sorted.push_back(std::move(g.second));
  return sorted;
}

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

StatusOr<json> MergeResultDocuments(JobKind kind, std::vector<json> chunks) {
  if (chunks.empty()) return InvalidArgument("MergeResults: no chunks");
  if (chunks.size() == 1) return std::move(chunks.front());
  AEROMU_ASSIGN_OR_RETURN(const JobKindSpec* spec, FindKind(kind));
  if (spec->merge == nullptr)
    return InvalidArgument(std::string("MergeResults: job kind ") + JobKindName(kind) + " is not split into chunks");
  json& merged = chunks.front();
  if (!merged.is_object()) return InvalidArgument("MergeResults: chunk 0 is not a JSON object");
  const json no_provenance;
  const json& provenance = merged.contains("provenance") ? merged["provenance"] : no_provenance;
  for (std::size_t c = 1; c < chunks.size(); ++c) {
    json& part = chunks[c];
    const std::string which = "MergeResults: chunk " + std::to_string(c);
    if (!part.is_object()) return InvalidArgument(which + " is not a JSON object");
    const json& p = part.contains("provenance") ? part["provenance"] : no_provenance;
    if (p != provenance)
      return Status(StatusCode::kFailedPrecondition, which + " ran with other solver settings (provenance differs)");
    // The points merged so far: where a later chunk's indices start (muval's critical_point).
    const std::size_t offset = merged.contains("points") && merged["points"].is_array() ? merged["points"].size() : 0;
    const Status s = spec->merge(merged, part, offset);
    if (!s.ok()) return Status(s.code(), which + ": " + s.message());
  }
  return std::move(merged);
}

bool HasConclusion(JobKind kind) {
  const StatusOr<const JobKindSpec*> spec = FindKind(kind);
  return spec.ok() && (*spec)->prepare_conclusion != nullptr;
}

int AutoChunksPerServer(JobKind kind, int usual) {
  const StatusOr<const JobKindSpec*> spec = FindKind(kind);
  return spec.ok() && (*spec)->one_chunk_per_server ? 1 : usual;
}

namespace {

template <typename F>
auto Guarded(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const std::exception& e) {
    return Internal(std::string("unexpected exception: ") + e.what());
  } catch (...) {
    return Internal("unexpected non-standard exception");
  }
}

}  // namespace

StatusOr<std::unique_ptr<const Conclusion>> PrepareConclusion(const JobRequest& request, std::stop_token stop) {
  const StatusOr<const JobKindSpec*> spec = FindKind(request.kind);
  if (!spec.ok() || (*spec)->prepare_conclusion == nullptr) return std::unique_ptr<const Conclusion>();
  return Guarded([&] { return (*spec)->prepare_conclusion(request, stop); });
}

Status Conclude(const Conclusion& conclusion, json* merged, std::stop_token stop) {
  return Guarded([&] { return conclusion.Conclude(*merged, stop); });
}

Status ConcludeMerged(const JobRequest& request, json* merged, std::stop_token stop) {
  AEROMU_ASSIGN_OR_RETURN(const std::unique_ptr<const Conclusion> c, PrepareConclusion(request, stop));
  return c ? Conclude(*c, merged, std::move(stop)) : Status::Ok();
}

StatusOr<std::string> MergeResults(JobKind kind, const std::vector<std::string>& chunk_json) {
  if (chunk_json.size() == 1) return chunk_json.front();
  std::vector<json> docs;
  docs.reserve(chunk_json.size());
  try {
    for (const std::string& text : chunk_json) docs.push_back(json::parse(text));
    AEROMU_ASSIGN_OR_RETURN(const json merged, MergeResultDocuments(kind, std::move(docs)));
    return merged.dump();
  } catch (const json::exception& e) {
    return InvalidArgument(std::string("MergeResults: malformed chunk result: ") + e.what());
  }
}

}  // namespace aeromu::jobs
