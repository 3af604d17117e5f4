# libFuzzer targets for every parser of user input (`make fuzz`: clang, a separate build
# folder, every module built with -fsanitize=fuzzer-no-link,address,undefined). Each target
# is seeded from fuzz/corpus/<target>/.
set(PHOTOGONIO_FUZZ_TARGETS
  manifest:measure setup:geometry sigmas:geometry sample_table:measure model_json:brdf tiff:imaging
  merl:brdf reference_csv:gonio)
foreach(entry IN LISTS PHOTOGONIO_FUZZ_TARGETS)
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 module)
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp)
  photogonio_link_modules(fuzz_${name} ${module})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
