add_executable(aeromu cli/main.cc cli/ranges.cc cli/tables.cc)
target_link_libraries(aeromu PRIVATE aeromu::jobs aeromu::io CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(aeromu PRIVATE ${PROJECT_SOURCE_DIR})
install(TARGETS aeromu RUNTIME DESTINATION bin)
