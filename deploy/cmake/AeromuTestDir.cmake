# aeromu_test_dir(DEPS ...): one GoogleTest executable per *_test.cc in this folder.
function(aeromu_test_dir)
  cmake_parse_arguments(ARG "" "TIMEOUT" "DEPS;LABELS" ${ARGN})
  file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
  foreach(_t ${_tests})
    get_filename_component(_name ${_t} NAME_WE)
    aeromu_test(NAME ${_name} SOURCES ${_t} DEPS ${ARG_DEPS} LABELS ${ARG_LABELS} TIMEOUT ${ARG_TIMEOUT})
  endforeach()
endfunction()
