#include "server/jobs/job_common.h"

#include <cmath>

#include "core/io/model_file.h"

namespace aeromu::jobs {

StatusOr<Prepared> Prepare(const JobRequest& r) {
  if (r.model_toml.size() > kMaxModelBytes)
    return InvalidArgument("model: " + std::to_string(r.model_toml.size()) + " bytes exceeds the " +
                           std::to_string(kMaxModelBytes) + "-byte limit");
  Prepared p;
  AEROMU_ASSIGN_OR_RETURN(p.model, io::ParseModel(r.model_toml, r.model_source));
  p.hash = io::ModelContentHash(p.model);
  if (r.theory) {
    AEROMU_ASSIGN_OR_RETURN(const aero::Theory t, aero::ParseTheory(*r.theory));
    p.theory = t;
  }
  return p;
}

Status CheckList(const std::vector<double>& v, const char* name, std::size_t max, bool positive) {
  if (v.empty()) return InvalidArgument(std::string(name) + ": at least one value is required");
  if (v.size() > max)
    return InvalidArgument(std::string(name) + ": " + std::to_string(v.size()) +
                           " points exceed the limit of " + std::to_string(max));
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]) || (positive ? v[i] <= 0.0 : v[i] < 0.0))
      return InvalidArgument(std::string(name) + "[" + std::to_string(i) + "] = " +
                             std::to_string(v[i]) + (positive ? ": must be > 0" : ": must be >= 0"));
  return Status::Ok();
}

StatusOr<std::vector<int>> SensorRows(const structure::ModalModel& modal,
                                      const std::vector<std::string>& names) {
  std::vector<int> rows;
  for (const std::string& n : names) {
    int found = -1;
    for (std::size_t s = 0; s < modal.sensor_names.size(); ++s)
      if (modal.sensor_names[s] == n) found = static_cast<int>(s);
    if (found < 0) return InvalidArgument("sensor \"" + n + "\": not defined in the model");
    rows.push_back(found);
  }
  if (modal.sensor_names.empty()) return InvalidArgument("frf: the model defines no [[sensors]]");
  return rows;
}

}  // namespace aeromu::jobs
