// Runs one job on the calling thread with the numerical core. The server's
// workers and the CLI's embedded server both call this.
#pragma once

#include "core/aero/aero_table_cache.h"
#include "server/jobs/job.h"

namespace aeromu::jobs {

/// Never throws: any exception from below becomes a kInternal status.
JobResult RunJob(const JobRequest& request, aero::AeroTableCache* cache);

}  // namespace aeromu::jobs
