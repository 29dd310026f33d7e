# Coverage-guided fuzzing with clang's libFuzzer (issue 8): configure with the `fuzz`
# preset (clang, ASan + UBSan, coverage on every file) and run fuzz/run-fuzz.sh.
foreach(target IN ITEMS fuzz_scene fuzz_result_file)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE soilfabric_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
