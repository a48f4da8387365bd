add_subdirectory(core)
if(AEROMU_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
