cmake_minimum_required(VERSION 3.25)
project(photogonio VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Image-based BRDF measurement of flexible samples on a cylinder")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PHOTOGONIO_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(PHOTOGONIO_BUILD_TESTS "Build the tests" ON)
option(PHOTOGONIO_BUILD_BENCH "Build the benchmarks (make bench turns them on)" OFF)
# A unity build compiles each target's sources in batches of PHOTOGONIO_UNITY_BATCH files (0: the
# whole target in one), so the headers every file includes are parsed, instantiated and optimised
# once per batch rather than once per file. One batch per target takes 12 % less CPU than eight
# files a batch, but Ninja (1.11) starts the edges in the order of its manifest, and the command
# line's one large batch then ends `make build-cli` alone on one core (docs/benchmarks.md).
# Off for quick incremental work on one file (-DPHOTOGONIO_UNITY=OFF).
option(PHOTOGONIO_UNITY "Compile each target's sources in batches (unity build)" ON)
set(PHOTOGONIO_UNITY_BATCH 8 CACHE STRING "Source files per unity batch (0: one batch per target)")
if(PHOTOGONIO_UNITY)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE ${PHOTOGONIO_UNITY_BATCH})
endif()
option(PHOTOGONIO_FUZZ "Build the libFuzzer targets of fuzz/ (clang; make fuzz turns them on)" OFF)

include(GNUInstallDirs)
include(cmake/Dependencies.cmake)
include(cmake/Modules.cmake)
include(cmake/Python.cmake)

add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 reports -Wrestrict on ordinary std::string concatenation (GCC bug 105329). With
# precompiled headers it also loses the system-header status of libstdc++'s inlined code and
# reports the same false positives of its middle end (-Wstringop-overflow, -Warray-bounds; GCC
# bug 105651) there: those two are left to the build without precompiled headers (make sanitize).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
  if(PHOTOGONIO_PCH)
    add_compile_options(-Wno-stringop-overflow -Wno-array-bounds)
  endif()
endif()
# Link only the shared libraries a binary really uses: a lighter start-up for every command.
add_link_options(LINKER:--as-needed)
if(PHOTOGONIO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PHOTOGONIO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PHOTOGONIO_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

configure_file(cmake/version.h.in ${CMAKE_BINARY_DIR}/generated/photogonio/core/version.h @ONLY)
configure_file(cmake/plugin_dirs.h.in ${CMAKE_BINARY_DIR}/generated/photogonio/core/plugin_dirs.h @ONLY)

add_subdirectory(src/photogonio)
add_subdirectory(apps/photogonio)

if(PHOTOGONIO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PHOTOGONIO_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(PHOTOGONIO_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(PHOTOGONIO_FUZZ)
  add_subdirectory(fuzz)
endif()

include(cmake/Install.cmake)
