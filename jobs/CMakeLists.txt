# The job contract (job.h): the typed request and result vocabulary shared by
# idl/wire, the job kinds, the server, the client and the CLI.
aeromu_library(NAME contract SOURCES job.cc
  PUBLIC_DEPS aeromu::aero aeromu::robust aeromu::io aeromu::common)

# The job kinds on the numerical core (one table: job_kinds.cc) and the
# executor that runs them, shared by aeromu-server and the client's embedded mode.
aeromu_library(NAME jobs
  SOURCES job_kinds.cc aeroelastic_jobs.cc robust_jobs.cc diagnose_jobs.cc diagnose_document.cc job_common.cc
    chunking.cc run_job.cc executor.cc job_limits.cc
  PUBLIC_DEPS aeromu::contract aeromu::aeroelastic aeromu::aero aeromu::diagnosis aeromu::common
    nlohmann_json::nlohmann_json
    Threads::Threads
  PRIVATE_DEPS aeromu::robust aeromu::io)
