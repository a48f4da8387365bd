# aeromu::client: the client library (DDS client + embedded server), and the
# aeromu CLI built on it. Install/export rules for find_package(aeromu) are at
# the end.
add_subdirectory(figures)
add_subdirectory(matfile)
aeromu_library(NAME client
  SOURCES client.cc dds_backend.cc local_backend.cc
  PUBLIC_DEPS aeromu::wire aeromu::jobs aeromu::contract aeromu::common Threads::Threads nlohmann_json::nlohmann_json)

add_executable(aeromu cli/main.cc cli/ranges.cc cli/tables.cc cli/progress_bar.cc cli/outputs.cc cli/import_command.cc
  cli/diagnose_command.cc cli/diagnose_report.cc cli/uncertainty_io.cc cli/submit.cc)
target_link_libraries(aeromu PRIVATE aeromu::client aeromu::jobs aeromu::io aeromu::diagnosis aeromu::figures aeromu::matfile
  CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(aeromu PRIVATE ${PROJECT_SOURCE_DIR})
install(TARGETS aeromu RUNTIME DESTINATION bin)

# ---- install/export: find_package(aeromu) -> aeromu::client ------------------
# Component aeromu_dev: the client library, every aeromu library it links
# (collected from the link graph, so new dependencies are exported without
# editing this list), their headers and the package configuration.
function(_aeromu_link_closure target out)
  set(_seen ${${out}})
  get_target_property(_type ${target} TYPE)
  if(_type STREQUAL "INTERFACE_LIBRARY")
    get_target_property(_deps ${target} INTERFACE_LINK_LIBRARIES)
  else()
    get_target_property(_deps ${target} LINK_LIBRARIES)
  endif()
  foreach(_d IN LISTS _deps)
    if(NOT TARGET ${_d})
      continue()
    endif()
    get_target_property(_real ${_d} ALIASED_TARGET)
    if(NOT _real)
      set(_real ${_d})
    endif()
    if(_real MATCHES "^aeromu_" AND NOT _real IN_LIST _seen)
      list(APPEND _seen ${_real})
      _aeromu_link_closure(${_real} _seen)
    endif()
  endforeach()
  set(${out} ${_seen} PARENT_SCOPE)
endfunction()
set(_aeromu_exported aeromu_client)
_aeromu_link_closure(aeromu_client _aeromu_exported)
foreach(_t IN LISTS _aeromu_exported)
  string(REGEX REPLACE "^aeromu_" "" _short ${_t})
  set_target_properties(${_t} PROPERTIES EXPORT_NAME ${_short})
endforeach()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(AEROMU_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/aeromu)
install(TARGETS ${_aeromu_exported} EXPORT aeromuTargets COMPONENT aeromu_dev
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT aeromuTargets NAMESPACE aeromu:: DESTINATION ${AEROMU_INSTALL_CMAKEDIR} COMPONENT aeromu_dev)
# Headers under include/aeromu/<repo path>, as the sources include them.
foreach(_dir core jobs idl/wire)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${_dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aeromu/${_dir}
    COMPONENT aeromu_dev FILES_MATCHING PATTERN "*.h")
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/client/client.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aeromu/client
  COMPONENT aeromu_dev)
install(FILES ${PROJECT_BINARY_DIR}/idl/idl/aeromu.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aeromu/idl
  COMPONENT aeromu_dev)
configure_package_config_file(${PROJECT_SOURCE_DIR}/deploy/cmake/aeromuConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/aeromuConfig.cmake INSTALL_DESTINATION ${AEROMU_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/aeromuConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/aeromuConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/aeromuConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/deploy/cmake/FindSuiteSparse.cmake
  DESTINATION ${AEROMU_INSTALL_CMAKEDIR} COMPONENT aeromu_dev)

# CTest: install component aeromu_dev into a temporary prefix and build and run
# a tiny outside project against it (tests/install/).
if(AEROMU_BUILD_TESTS)
  # With AEROMU_SANITIZE the installed archives are instrumented, so the
  # consumer must link the ASan/UBSan runtimes too (same flags as the top level).
  set(_consumer_link_flags)
  if(AEROMU_SANITIZE)
    set(_consumer_link_flags -DCONSUMER_LINK_FLAGS=-fsanitize=address,undefined)
  endif()
  add_test(NAME InstallConsumer.FindPackageAndLinkClient
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-consumer -DGENERATOR=${CMAKE_GENERATOR}
            ${_consumer_link_flags}
            -P ${PROJECT_SOURCE_DIR}/tests/install/run_consumer_test.cmake)
  set_tests_properties(InstallConsumer.FindPackageAndLinkClient PROPERTIES LABELS unit TIMEOUT 120)
endif()
