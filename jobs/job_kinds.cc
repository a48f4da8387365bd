// The table of job kinds. A new kind: its JobKind value (jobs/job.h), its IDL
// literal, its spec beside its computation (declared in job_kinds.h) and its
// line here.
#include "jobs/job_kinds.h"

#include <array>
#include <string>

namespace aeromu::jobs {
namespace {

const std::array<const JobKindSpec*, static_cast<std::size_t>(kLastJobKind) + 1> kTable = {
    &kinds::kModes, &kinds::kFrf, &kinds::kFlutter, &kinds::kMuval, &kinds::kMurs, &kinds::kRobust, &kinds::kMu,
    &kinds::kDiagnose,
};

}  // namespace

StatusOr<const JobKindSpec*> FindKind(JobKind kind) {
  const auto i = static_cast<std::size_t>(kind);
  if (i >= kTable.size() || kTable[i]->kind != kind)
    return InvalidArgument("job kind " + std::to_string(static_cast<int>(kind)) + ": unknown");
  return kTable[i];
}

}  // namespace aeromu::jobs
