# Thin move-only RAII layer over the Cyclone DDS C API plus the value types and
# their conversions to/from the generated C types.
aeromu_library(NAME wire
  SOURCES cdr_guard.cc cyclone_log.cc dds_error.cc entity.cc participant.cc qos.cc values.cc waitset.cc
  PUBLIC_DEPS aeromu::idl aeromu::contract aeromu::common CycloneDDS::ddsc)
