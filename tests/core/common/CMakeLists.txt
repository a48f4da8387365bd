aeromu_test(NAME status_test SOURCES status_test.cc DEPS aeromu::common)
