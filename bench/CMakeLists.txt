find_package(benchmark REQUIRED)

# photogonio_bench(<name> MODULES m...): bench/<name>.cpp with Google Benchmark.
function(photogonio_bench name)
  cmake_parse_arguments(ARG "" "" "MODULES" ${ARGN})
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
    return()
  endif()
  add_executable(bench_${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  photogonio_link_modules(bench_${name} ${ARG_MODULES})
  target_link_libraries(bench_${name} PRIVATE benchmark::benchmark benchmark::benchmark_main photogonio_opencv_codecs)
  set_target_properties(bench_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endfunction()

photogonio_bench(colour MODULES colour)
photogonio_bench(geometry MODULES geometry)
photogonio_bench(brdf MODULES brdf)
photogonio_bench(extract MODULES measure simulate)
photogonio_bench(fit MODULES fit simulate)
photogonio_bench(render MODULES render)
photogonio_bench(imaging MODULES imaging)

# Not a Google Benchmark: a program that only reads image files (scripts/bench-capture's floor).
add_executable(bench_read_images ${CMAKE_CURRENT_SOURCE_DIR}/read_images.cpp)
photogonio_link_modules(bench_read_images imaging)
target_link_libraries(bench_read_images PRIVATE photogonio_opencv_codecs)
set_target_properties(bench_read_images PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
