// The spec of every job kind, each defined beside its computation; FindKind
// (job_kinds.cc) lists them in JobKind order. Internal to the job layer.
#pragma once

#include "jobs/job_kind.h"

namespace aeromu::jobs::kinds {

extern const JobKindSpec kModes;    // aeroelastic_jobs.cc
extern const JobKindSpec kFrf;      // aeroelastic_jobs.cc
extern const JobKindSpec kFlutter;  // aeroelastic_jobs.cc
extern const JobKindSpec kMuval;    // robust_jobs.cc
extern const JobKindSpec kMurs;     // robust_jobs.cc
extern const JobKindSpec kRobust;   // robust_jobs.cc
extern const JobKindSpec kMu;       // robust_jobs.cc
extern const JobKindSpec kDiagnose; // diagnose_jobs.cc

}  // namespace aeromu::jobs::kinds
