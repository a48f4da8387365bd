aeromu_test_dir(DEPS aeromu::aero)
