# libFuzzer targets, one per input reader (IRME_BUILD_FUZZERS=ON, clang only; scripts/fuzz.sh).
# The irme libraries are compiled with -fsanitize=fuzzer-no-link,address,undefined by the
# top-level CMakeLists.txt when this option is on; each target links -fsanitize=fuzzer.
set(irme_fuzz_targets fuzz_project_json fuzz_respond_json fuzz_material_json fuzz_lab_csv
                      fuzz_measured_csv fuzz_traffic_temperature_csv fuzz_set_values
                      fuzz_weather_csv fuzz_climate_tables fuzz_traffic_json fuzz_design_project)
foreach(target ${irme_fuzz_targets})
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE irme::irme)
  target_compile_definitions(${target} PRIVATE IRME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  irme_warnings(${target})
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
add_custom_target(irme_fuzzers DEPENDS ${irme_fuzz_targets})
