# Server tests (server engineer): conversions (unit) and the aeromu-server
# process over DDS on loopback (integration). Every DDS participant uses the
# loopback configuration through CYCLONEDDS_URI (set below on every case).
set(AEROMU_TEST_DDS_URI "file://${PROJECT_SOURCE_DIR}/tests/data/cyclonedds-loopback.xml")

aeromu_test(NAME server_convert_test SOURCES convert_test.cc DEPS aeromu::service LABELS unit TIMEOUT 60)
