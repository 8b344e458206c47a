# libFuzzer targets, one per reader (GAZELAB_BUILD_FUZZERS=ON with clang; scripts/fuzz.sh).
foreach(target fuzz_lab_file fuzz_protocol fuzz_calibration_file fuzz_session_csv fuzz_image_file)
  add_executable(${target} ${target}.cc)
  target_link_libraries(${target} PRIVATE gazelab_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
