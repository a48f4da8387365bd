// Helpers shared by the job kinds: request checks, model preparation.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/aeroelastic/wing_model.h"
#include "core/structure/modal_model.h"
#include "server/jobs/job.h"

namespace aeromu::jobs {

struct Prepared {
  aeroelastic::WingModel model;
  std::string hash;  ///< io::ModelContentHash
  std::optional<aero::Theory> theory;
};

/// Size limit, model parse, content hash, theory override.
StatusOr<Prepared> Prepare(const JobRequest& r);

/// Non-empty, at most `max` finite values (> 0 if `positive`, else >= 0).
Status CheckList(const std::vector<double>& v, const char* name, std::size_t max, bool positive);

/// Rows of C for sensor names (all when `names` is empty).
StatusOr<std::vector<int>> SensorRows(const structure::ModalModel& modal, const std::vector<std::string>& names);

}  // namespace aeromu::jobs
