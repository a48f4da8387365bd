file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
aeromu_library(NAME structure SOURCES ${_src}
  PUBLIC_DEPS aeromu::common Eigen3::Eigen
  PRIVATE_DEPS SuiteSparse::CHOLMOD Spectra::Spectra)
