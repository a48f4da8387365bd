# aeromu::client: the client library (DDS client + embedded server), and the
# aeromu CLI built on it. Install/export rules for find_package(aeromu) are at
# the end.
aeromu_library(NAME client
  SOURCES client.cc dds_backend.cc local_backend.cc request_codec.cc
  PUBLIC_DEPS aeromu::wire aeromu::jobs aeromu::common Threads::Threads
  PRIVATE_DEPS aeromu::service nlohmann_json::nlohmann_json)

add_executable(aeromu cli/main.cc cli/ranges.cc cli/tables.cc cli/progress_bar.cc)
target_link_libraries(aeromu PRIVATE aeromu::client aeromu::jobs aeromu::io CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(aeromu PRIVATE ${PROJECT_SOURCE_DIR})
install(TARGETS aeromu RUNTIME DESTINATION bin)
