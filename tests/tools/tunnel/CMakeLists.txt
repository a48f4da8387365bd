aeromu_test(NAME tunnel_chain_test SOURCES chain_test.cc DEPS aeromu::tunnel_chain)
aeromu_test(NAME tunnel_truth_test SOURCES truth_test.cc DEPS aeromu::tunnel_truth aeromu::io)
if(TARGET aeromu_dlm)
  aeromu_test(NAME tunnel_dlm_truth_test SOURCES dlm_truth_test.cc DEPS aeromu::tunnel_truth aeromu::io)
endif()
if(AEROMU_BUILD_TESTS)
  add_executable(tunnel_fake_aeromu fake_aeromu.cc)
  target_link_libraries(tunnel_fake_aeromu PRIVATE nlohmann_json::nlohmann_json)
endif()
aeromu_test(NAME tunnel_harness_test SOURCES harness_test.cc
  DEPS aeromu::tunnel_harness aeromu::tunnel_cases aeromu::io)
if(AEROMU_BUILD_TESTS)
  add_dependencies(tunnel_harness_test tunnel_fake_aeromu aeromu)
  target_compile_definitions(tunnel_harness_test PRIVATE
    FAKE_AEROMU="$<TARGET_FILE:tunnel_fake_aeromu>" AEROMU_CLI="$<TARGET_FILE:aeromu>")
endif()
# The CI blind set: four cases through `aeromu diagnose`; skipped (77) while the CLI
# has no diagnose command.
if(AEROMU_BUILD_TESTS)
  add_test(NAME tunnel_blind_ci
    COMMAND aeromu-tunnel blind --set ci --seed 1
      --out ${CMAKE_BINARY_DIR}/tunnel-blind-ci --aeromu $<TARGET_FILE:aeromu>
      --model ${PROJECT_SOURCE_DIR}/models/kth-labwing.toml)
  set_tests_properties(tunnel_blind_ci PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1200 LABELS integration)
  # The same set on a second lab wing (shorter, stiffer, part-span flap, three sensors,
  # flutter at 31 m/s): nothing of the diagnosis may be the KTH wing's.
  add_test(NAME tunnel_blind_ci_other_wing
    COMMAND aeromu-tunnel blind --set ci --seed 1 --speeds 10,15,20,25 --holdout 25
      --out ${CMAKE_BINARY_DIR}/tunnel-blind-ci-other-wing --aeromu $<TARGET_FILE:aeromu>
      --model ${PROJECT_SOURCE_DIR}/tests/data/other-labwing.toml)
  set_tests_properties(tunnel_blind_ci_other_wing PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1200 LABELS integration)
endif()
aeromu_test(NAME tunnel_cases_test SOURCES cases_test.cc DEPS aeromu::tunnel_cases aeromu::io)
