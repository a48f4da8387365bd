# The aeromu-server process over DDS on loopback (integration). Every DDS participant uses the
# loopback configuration through CYCLONEDDS_URI (set below on every case).
set(AEROMU_TEST_DDS_URI "file://${PROJECT_SOURCE_DIR}/tests/data/cyclonedds-loopback.xml")

aeromu_test(NAME server_process_test SOURCES server_test.cc
  DEPS aeromu::server aeromu::io nlohmann_json::nlohmann_json LABELS integration TIMEOUT 120)
if(TARGET server_process_test)
  add_dependencies(server_process_test aeromu-server)
  target_compile_definitions(server_process_test PRIVATE AEROMU_SERVER_BINARY="$<TARGET_FILE:aeromu-server>")
endif()

# gtest_discover_tests creates the cases at ctest time; this include file sets
# CYCLONEDDS_URI on every discovered case (as tests/idl does).
if(AEROMU_BUILD_TESTS)
  set(_env_script "${CMAKE_CURRENT_BINARY_DIR}/integration_test_environment.cmake")
  file(WRITE "${_env_script}"
    "foreach(_list server_process_test_TESTS client_integration_test_TESTS service_integration_test_TESTS\n"
    "              diagnose_service_test_TESTS)\n"
    "  if(\${_list})\n"
    "    set_tests_properties(\${\${_list}} PROPERTIES ENVIRONMENT \"CYCLONEDDS_URI=${AEROMU_TEST_DDS_URI}\")\n"
    "  endif()\n"
    "endforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${_env_script}")
endif()

# Client library and CLI against aeromu-server processes (client engineer).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/client_test.cc)  # guard (server engineer): configure before the file lands
aeromu_test(NAME client_integration_test SOURCES client_test.cc DEPS aeromu::client aeromu::io LABELS integration TIMEOUT 120)
if(TARGET client_integration_test)
  add_dependencies(client_integration_test aeromu-server aeromu)
  target_compile_definitions(client_integration_test PRIVATE AEROMU_SERVER_BINARY="$<TARGET_FILE:aeromu-server>" AEROMU_CLI="$<TARGET_FILE:aeromu>")
endif()
endif()

# The service under load and failure: many client processes, dead servers,
# per-job bounds, result ownership under DDS Security.
aeromu_test(NAME service_integration_test SOURCES service_test.cc DEPS aeromu::client aeromu::io
  LABELS integration TIMEOUT 240)
if(TARGET service_integration_test)
  add_dependencies(service_integration_test aeromu-server aeromu)
  target_compile_definitions(service_integration_test PRIVATE AEROMU_SERVER_BINARY="$<TARGET_FILE:aeromu-server>" AEROMU_CLI="$<TARGET_FILE:aeromu>")
endif()

# The diagnose job kind on two servers, its bad requests (small case: tests/common/diagnose_case.h).
aeromu_test(NAME diagnose_service_test SOURCES diagnose_service_test.cc DEPS aeromu::client aeromu::io
  LABELS integration TIMEOUT 600)
if(TARGET diagnose_service_test)
  add_dependencies(diagnose_service_test aeromu-server aeromu)
  target_compile_definitions(diagnose_service_test PRIVATE AEROMU_SERVER_BINARY="$<TARGET_FILE:aeromu-server>" AEROMU_CLI="$<TARGET_FILE:aeromu>")
endif()

# A hostile sender of oversize JobRequest samples (an unbounded variant of the
# real type) for the memory-bound test; a test tool, not installed.
if(AEROMU_BUILD_TESTS)
  idlc_generate(TARGET aeromu_oversize_idl FILES ${CMAKE_CURRENT_SOURCE_DIR}/oversize/oversize_request.idl
    BASE_DIR ${PROJECT_SOURCE_DIR})
  add_executable(oversize_sender oversize/oversize_sender.cc ${CMAKE_CURRENT_BINARY_DIR}/tests/integration/oversize/oversize_request.c)
  add_dependencies(oversize_sender aeromu_oversize_idl_generate)
  target_include_directories(oversize_sender PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
  target_link_libraries(oversize_sender PRIVATE CycloneDDS::ddsc)
  if(TARGET service_integration_test)
    add_dependencies(service_integration_test oversize_sender)
    target_compile_definitions(service_integration_test PRIVATE AEROMU_OVERSIZE_SENDER="$<TARGET_FILE:oversize_sender>")
  endif()
endif()
