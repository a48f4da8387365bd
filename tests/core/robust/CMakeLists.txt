add_subdirectory(mu)
aeromu_test_dir(DEPS aeromu::robust aeromu::io)
