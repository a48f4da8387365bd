#include "server/jobs/chunking.h"

#include <algorithm>

#include <nlohmann/json.hpp>

namespace aeromu::jobs {
namespace {

using nlohmann::json;

// The list a kind is split along.
std::vector<double>* SplitAxis(JobRequest& r) {
  switch (r.kind) {
    case JobKind::kFrf: return &r.frequencies_hz;
    case JobKind::kMurs: return &r.speeds_m_s;
    default: return nullptr;
  }
}

}  // namespace

bool IsSplittable(JobKind kind) { return kind == JobKind::kFrf || kind == JobKind::kMurs; }

std::vector<JobRequest> SplitJob(const JobRequest& request, int max_chunks) {
  JobRequest copy = request;
  std::vector<double>* axis = SplitAxis(copy);
  if (!axis || max_chunks <= 1 || axis->size() < 2) return {request};
  const std::size_t n = axis->size();
  const std::size_t chunks = std::min<std::size_t>(static_cast<std::size_t>(max_chunks), n);
  std::vector<JobRequest> out;
  std::size_t begin = 0;
  for (std::size_t c = 0; c < chunks; ++c) {
    const std::size_t end = begin + n / chunks + (c < n % chunks ? 1 : 0);
    JobRequest part = request;
    *SplitAxis(part) = std::vector<double>(axis->begin() + static_cast<std::ptrdiff_t>(begin),
                                           axis->begin() + static_cast<std::ptrdiff_t>(end));
    out.push_back(std::move(part));
    begin = end;
  }
  return out;
}

StatusOr<std::string> MergeResults(const JobRequest& request, const std::vector<std::string>& chunk_json) {
  if (chunk_json.empty()) return InvalidArgument("MergeResults: no chunks");
  if (chunk_json.size() == 1) return chunk_json.front();
  if (!IsSplittable(request.kind))
    return InvalidArgument(std::string("MergeResults: job kind ") + JobKindName(request.kind) +
                           " is not split into chunks");
  try {
    json merged = json::parse(chunk_json.front());
    for (std::size_t c = 1; c < chunk_json.size(); ++c) {
      const json part = json::parse(chunk_json[c]);
      if (request.kind == JobKind::kFrf) {
        // Same sensors in the same order; append each sensor's points.
        if (part["sensors"].size() != merged["sensors"].size())
          return InvalidArgument("MergeResults: chunk " + std::to_string(c) + " has other sensors");
        for (std::size_t s = 0; s < merged["sensors"].size(); ++s)
          for (const json& p : part["sensors"][s]["points"]) merged["sensors"][s]["points"].push_back(p);
      } else if (request.kind == JobKind::kMurs) {
        for (const json& p : part["points"]) merged["points"].push_back(p);
      }
    }
    return merged.dump();
  } catch (const json::exception& e) {
    return InvalidArgument(std::string("MergeResults: malformed chunk result: ") + e.what());
  }
}

}  // namespace aeromu::jobs
