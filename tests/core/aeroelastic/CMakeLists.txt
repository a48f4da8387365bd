aeromu_test_dir(DEPS aeromu::aeroelastic aeromu::io)
