# Tests of idl/ (aeromu::idl, aeromu::wire). Every DDS participant uses the
# loopback configuration through CYCLONEDDS_URI (set below for every case).
set(AEROMU_TEST_DDS_URI "file://${PROJECT_SOURCE_DIR}/tests/data/cyclonedds-loopback.xml")

aeromu_test(NAME idl_values_test SOURCES values_test.cc DEPS aeromu::wire LABELS unit TIMEOUT 60)
aeromu_test(NAME idl_cdr_guard_test SOURCES cdr_guard_test.cc DEPS aeromu::wire LABELS unit TIMEOUT 120)
aeromu_test(NAME idl_config_test SOURCES config_test.cc LABELS unit TIMEOUT 60)
aeromu_test(NAME idl_wire_test SOURCES wire_test.cc DEPS aeromu::wire LABELS integration TIMEOUT 60)

# gtest_discover_tests creates the cases at ctest time and lists their names in
# <target>_TESTS; this include file runs after its own and sets the environment
# on every discovered case of the three executables.
if(AEROMU_BUILD_TESTS)
  set(_env_script "${CMAKE_CURRENT_BINARY_DIR}/idl_test_environment.cmake")
  file(WRITE "${_env_script}"
    "foreach(_list idl_values_test_TESTS idl_config_test_TESTS idl_wire_test_TESTS)\n"
    "  if(\${_list})\n"
    "    set_tests_properties(\${\${_list}} PROPERTIES ENVIRONMENT \"CYCLONEDDS_URI=${AEROMU_TEST_DDS_URI}\")\n"
    "  endif()\n"
    "endforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${_env_script}")
endif()
