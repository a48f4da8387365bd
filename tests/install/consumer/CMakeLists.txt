# An outside project that uses an installed aeromu: find_package + aeromu::client.
cmake_minimum_required(VERSION 3.20)
project(aeromu_consumer LANGUAGES C CXX)
find_package(aeromu 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE aeromu::client)
