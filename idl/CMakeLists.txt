# Wire contract (issue 4): aeromu.idl -> C types (aeromu::idl) and the RAII
# layer over the Cyclone DDS C API (aeromu::wire, in wire/). See docs/wire.md.
if(NOT CycloneDDS_FOUND OR NOT COMMAND idlc_generate)
  message(FATAL_ERROR
    "aeromu/idl needs Cyclone DDS 0.10 (C API, idlc and its CMake config). "
    "Install the Debian packages cyclonedds-dev and cyclonedds-tools, or point "
    "CycloneDDS_DIR at a CycloneDDSConfig.cmake.")
endif()

# idlc writes idl/aeromu.{c,h} under this binary dir (BASE_DIR keeps the idl/
# prefix), so users write #include "idl/aeromu.h". All types carry explicit
# extensibility; the implicit-extensibility warning stays on to catch a miss.
idlc_generate(TARGET aeromu_idl_generated
  FILES ${CMAKE_CURRENT_SOURCE_DIR}/aeromu.idl
  BASE_DIR ${PROJECT_SOURCE_DIR})

# idlc_generate's own target is INTERFACE (it would compile aeromu.c into every
# consumer); compile the generated source once into a real library instead.
add_library(aeromu_idl STATIC ${CMAKE_CURRENT_BINARY_DIR}/idl/aeromu.c)
add_library(aeromu::idl ALIAS aeromu_idl)
add_dependencies(aeromu_idl aeromu_idl_generated_generate)
target_include_directories(aeromu_idl PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>)
target_link_libraries(aeromu_idl PUBLIC CycloneDDS::ddsc)
set_target_properties(aeromu_idl PROPERTIES POSITION_INDEPENDENT_CODE ON LINKER_LANGUAGE C)

add_subdirectory(wire)
