aeromu_library(NAME common SOURCES status.cc)
