#include "jobs/run_job.h"

#include <exception>

#include "jobs/job_common.h"

namespace aeromu::jobs {
namespace {

// Runs `f`, turning an exception from below into kInternal.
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

Status CheckRequest(const JobRequest& request) {
  return Guarded([&]() -> Status {
    AEROMU_ASSIGN_OR_RETURN(const JobKindSpec* spec, FindKind(request.kind));
    return spec->check(request);
  });
}

StatusOr<std::unique_ptr<const PreparedJob>> PrepareJob(const JobRequest& request, aero::AeroTableCache* cache) {
  return Guarded([&]() -> StatusOr<std::unique_ptr<const PreparedJob>> {
    AEROMU_ASSIGN_OR_RETURN(const JobKindSpec* spec, FindKind(request.kind));
    return spec->prepare(request, cache);
  });
}

StatusOr<nlohmann::json> RunJobDocument(const JobRequest& request, aero::AeroTableCache* cache, std::stop_token stop,
                                        const PointProgress& on_point) {
  if (stop.stop_requested()) return Cancelled("cancelled before it started");
  AEROMU_ASSIGN_OR_RETURN(const std::unique_ptr<const PreparedJob> job, PrepareJob(request, cache));
  StatusOr<nlohmann::json> doc = Guarded([&]() -> StatusOr<nlohmann::json> {
    AEROMU_ASSIGN_OR_RETURN(nlohmann::json d, job->Run(0, job->points(), stop, on_point));
    AEROMU_RETURN_IF_ERROR(job->Conclude(d, stop));
    return d;
  });
  if (doc.ok()) AddVersion(&*doc);
  return doc;
}

JobResult RunJob(const JobRequest& request, aero::AeroTableCache* cache, std::stop_token stop) {
  JobResult result;
  StatusOr<nlohmann::json> out = RunJobDocument(request, cache, std::move(stop));
  if (!out.ok()) {
    result.status = out.status();
    return result;
  }
  result.status = PrintDocument(*out, &result.json);
  return result;
}

Status PrintDocument(const nlohmann::json& doc, std::string* text) {
  try {
    *text = doc.dump();
    return Status::Ok();
  } catch (const std::exception& e) {  // invalid UTF-8 in a name the request carried
    text->clear();
    return Internal(std::string("printing the result: ") + e.what());
  }
}

}  // namespace aeromu::jobs
