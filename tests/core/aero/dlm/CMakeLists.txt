# kernel_test integrates the kernel independently with Boost.Math's Gauss-Kronrod (header only).
find_package(Boost 1.74 REQUIRED)
aeromu_test_dir(DEPS aeromu::dlm aeromu::aero Boost::headers)
