# Job execution shared by the server's workers and the CLI's embedded server.
aeromu_library(NAME jobs SOURCES jobs/run_job.cc jobs/chunking.cc
  PUBLIC_DEPS aeromu::aeroelastic aeromu::aero aeromu::common
  PRIVATE_DEPS aeromu::io nlohmann_json::nlohmann_json)

# ---- service layer (server engineer): wire <-> jobs conversions, the server,
# and the aeromu-server executable. -----------------------------------------
aeromu_library(NAME service SOURCES convert.cc
  PUBLIC_DEPS aeromu::jobs aeromu::wire)
