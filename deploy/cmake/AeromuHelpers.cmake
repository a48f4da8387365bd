# aeromu_library(NAME name SOURCES ... PUBLIC_DEPS ... PRIVATE_DEPS ...)
# One library per core folder, aliased aeromu::name, headers included from the repo root.
function(aeromu_library)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  if(NOT ARG_SOURCES)  # a folder whose sources are still to come: headers only
    add_library(aeromu_${ARG_NAME} INTERFACE)
    add_library(aeromu::${ARG_NAME} ALIAS aeromu_${ARG_NAME})
    target_include_directories(aeromu_${ARG_NAME} INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
    target_link_libraries(aeromu_${ARG_NAME} INTERFACE ${ARG_PUBLIC_DEPS})
    return()
  endif()
  add_library(aeromu_${ARG_NAME} ${ARG_SOURCES})
  add_library(aeromu::${ARG_NAME} ALIAS aeromu_${ARG_NAME})
  target_compile_features(aeromu_${ARG_NAME} PUBLIC cxx_std_20)
  target_include_directories(aeromu_${ARG_NAME} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/aeromu>)
  target_link_libraries(aeromu_${ARG_NAME} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set_target_properties(aeromu_${ARG_NAME} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# aeromu_test(NAME name SOURCES ... DEPS ... [LABELS ...] [TIMEOUT s])
# One GoogleTest executable per unit; every case is registered with CTest.
function(aeromu_test)
  cmake_parse_arguments(ARG "" "NAME;TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT AEROMU_BUILD_TESTS)
    return()
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_include_directories(${ARG_NAME} PRIVATE ${PROJECT_SOURCE_DIR})  # tests/common/*.h
  target_compile_definitions(${ARG_NAME} PRIVATE
    AEROMU_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${ARG_NAME}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
    DISCOVERY_TIMEOUT 60)
endfunction()
include(AeromuTestDir)
