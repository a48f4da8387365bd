# One GoogleTest executable per *_test.cc (aeromu_test_dir).
aeromu_test_dir(DEPS aeromu::mu)

# Side-by-side check against SLICOT AB13MD (Debian libslicot-dev, Fortran):
# only this test links SLICOT; the mu library itself does not.
if(TARGET mu_ab13md_test)
  target_link_libraries(mu_ab13md_test PRIVATE slicot lapack blas gfortran)
endif()
