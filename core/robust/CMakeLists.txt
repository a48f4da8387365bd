add_subdirectory(mu)
file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
aeromu_library(NAME robust SOURCES ${_src}
  PUBLIC_DEPS aeromu::mu aeromu::aeroelastic aeromu::aero aeromu::common Eigen3::Eigen)
