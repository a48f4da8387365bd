# One GoogleTest executable per *_test.cc (aeromu_test_dir).
aeromu_test_dir(DEPS aeromu::mu)

# Side-by-side check against SLICOT AB13MD (Debian libslicot-dev, Fortran):
# only this test links SLICOT; the mu library itself does not.
if(TARGET mu_ab13md_test)
  target_link_libraries(mu_ab13md_test PRIVATE slicot lapack blas gfortran)
endif()

# The mu benchmark (tests/bench, -DAEROMU_BUILD_BENCHMARKS=ON) also runs AB13MD.
# That folder is processed after this one, so link it once all targets exist.
function(aeromu_mu_link_benchmark)
  if(TARGET mu_benchmark)
    target_link_libraries(mu_benchmark PRIVATE slicot lapack blas gfortran)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL aeromu_mu_link_benchmark)
