# photogonio is one library made of modules (src/photogonio/<module>/). Each module is an
# OBJECT library so that a test can be built from the modules it needs alone; the installed
# library `photogonio` holds the objects of every module.
set_property(GLOBAL PROPERTY PHOTOGONIO_MODULES "")

# The heavy headers most translation units parse (the standard library, Eigen, nlohmann/json,
# toml++), precompiled once for the library (core's precompiled header is reused by every
# other module: same flags) and once for the executables (tests/, apps/).
option(PHOTOGONIO_PCH "Precompile the widely used headers" ON)
set(PHOTOGONIO_PCH_HEADERS
  <algorithm> <cmath> <cstdint> <filesystem> <fstream> <functional> <iostream> <limits> <map>
  <memory> <optional> <sstream> <string> <vector>
  <Eigen/Core> <Eigen/Geometry> <nlohmann/json.hpp> <toml++/toml.h>)

# photogonio_precompile(<target> [REUSE_FROM other] [HEADERS h...]): precompiled headers for a
# target, either its own (the common list plus HEADERS) or reused from a target with the same
# compile flags.
function(photogonio_precompile target)
  cmake_parse_arguments(ARG "" "REUSE_FROM" "HEADERS" ${ARGN})
  if(NOT PHOTOGONIO_PCH)
    return()
  endif()
  if(ARG_REUSE_FROM)
    target_precompile_headers(${target} REUSE_FROM ${ARG_REUSE_FROM})
  else()
    target_precompile_headers(${target} PRIVATE ${PHOTOGONIO_PCH_HEADERS} ${ARG_HEADERS})
  endif()
endfunction()

# photogonio_module(<name> [DEPS module...] [LIBS target...])
function(photogonio_module name)
  cmake_parse_arguments(ARG "" "" "DEPS;LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  # A module's simd/ folder holds its vector kernels (Highway, compiled once per instruction set
  # and dispatched at run time): without the precompiled header (the kernels set the target
  # per function), outside the unity batches (each kernel re-includes itself once per target
  # through hwy/foreach_target.h), and without contraction into fused multiply-adds, so that a
  # kernel rounds as the scalar loop it mirrors. The instruction sets: the baseline, SSE4, AVX2
  # and AVX-512; not SSSE3, whose CPUs without SSE4 (Core 2 before 2008, Atom before 2013) run
  # the baseline kernel, which saves compiling every kernel a fifth time.
  file(GLOB simd_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/simd/*.cpp)
  if(simd_sources)
    set_source_files_properties(${simd_sources} PROPERTIES SKIP_PRECOMPILE_HEADERS ON
                                SKIP_UNITY_BUILD_INCLUSION ON COMPILE_OPTIONS -ffp-contract=off
                                COMPILE_DEFINITIONS HWY_DISABLED_TARGETS=HWY_SSSE3)
    list(APPEND sources ${simd_sources})
  endif()
  set(target photogonio_${name})
  if(sources)
    add_library(${target} OBJECT ${sources})
    set(scope PUBLIC)
  else()
    # A module whose first source file has not been written yet.
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
  endif()
  target_include_directories(${target} ${scope}
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
    $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>)
  foreach(dep IN LISTS ARG_DEPS)
    target_link_libraries(${target} ${scope} photogonio_${dep})
  endforeach()
  target_link_libraries(${target} ${scope} ${ARG_LIBS})
  if(sources)
    set_property(GLOBAL APPEND PROPERTY PHOTOGONIO_MODULES ${name})
    if(name STREQUAL "core")
      photogonio_precompile(${target})
    else()
      photogonio_precompile(${target} REUSE_FROM photogonio_core)
    endif()
  endif()
  set_property(GLOBAL PROPERTY PHOTOGONIO_DEPS_${name} ${ARG_DEPS})
endfunction()

# The module and every module it depends on, transitively.
function(photogonio_module_closure out)
  set(result "")
  set(todo ${ARGN})
  while(todo)
    list(POP_FRONT todo m)
    if(NOT m IN_LIST result)
      list(APPEND result ${m})
      get_property(deps GLOBAL PROPERTY PHOTOGONIO_DEPS_${m})
      list(APPEND todo ${deps})
    endif()
  endwhile()
  set(${out} ${result} PARENT_SCOPE)
endfunction()

# Links the objects of the given modules (and their dependencies) into target.
# The plugins are built with it: a target that links module objects does not wait for the
# modules' own target dependencies, so it names them itself.
function(photogonio_link_modules target)
  photogonio_module_closure(mods ${ARGN})
  foreach(m IN LISTS mods)
    target_link_libraries(${target} PRIVATE photogonio_${m})
  endforeach()
  get_property(plugins GLOBAL PROPERTY PHOTOGONIO_PLUGINS)
  if(plugins)
    add_dependencies(${target} ${plugins})
  endif()
endfunction()

# photogonio_plugin(<name> <source> [LIBS target...]): the plugin libphotogonio_<name>.so
# (core/plugin.h), loaded on first use by the module that needs it. Plugins are built into
# <build>/lib/photogonio (`../lib/photogonio` from the executables in <build>/bin and from the
# tests' folder) and installed into <libdir>/photogonio.
set(PHOTOGONIO_BUILD_PLUGIN_DIR ${CMAKE_BINARY_DIR}/lib/photogonio)
set(PHOTOGONIO_INSTALLED_PLUGIN_DIR ${CMAKE_INSTALL_FULL_LIBDIR}/photogonio)
file(RELATIVE_PATH PHOTOGONIO_PLUGIN_DIR_FROM_BINDIR ${CMAKE_INSTALL_FULL_BINDIR} ${PHOTOGONIO_INSTALLED_PLUGIN_DIR})
function(photogonio_plugin name source)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_library(photogonio_${name} MODULE ${source})
  target_include_directories(photogonio_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(photogonio_${name} PRIVATE ${ARG_LIBS})
  set_target_properties(photogonio_${name} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${PHOTOGONIO_BUILD_PLUGIN_DIR}
    CXX_VISIBILITY_PRESET hidden
    UNITY_BUILD OFF)
  set_property(GLOBAL APPEND PROPERTY PHOTOGONIO_PLUGINS photogonio_${name})
endfunction()
