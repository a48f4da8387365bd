# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... [-DGENERATOR=...] [-DCONSUMER_LINK_FLAGS=...]
#       -P run_consumer_test.cmake
# Installs component aeromu_dev of BUILD_DIR into WORK_DIR/prefix, then
# configures, builds and runs tests/install/consumer against that prefix.
file(REMOVE_RECURSE ${WORK_DIR})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_out "${out}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix --component aeromu_dev)
set(_gen)
if(GENERATOR)
  set(_gen -G ${GENERATOR})
endif()
set(_link)
if(CONSUMER_LINK_FLAGS)  # e.g. the sanitizer runtimes an instrumented install needs
  set(_link -DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_LINK_FLAGS})
endif()
run(${CMAKE_COMMAND} ${_gen} -S ${SOURCE_DIR}/tests/install/consumer -B ${WORK_DIR}/build
    -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release ${_link})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/consumer ${SOURCE_DIR}/models/goland.toml)
message(STATUS "consumer output: ${last_out}")
if(NOT last_out MATCHES "\"modes\"")
  message(FATAL_ERROR "consumer printed no modes: ${last_out}")
endif()
