# The Python module `import photogonio` (docs/python.md): the package python/photogonio/ and its
# extension photogonio._core, bindings of the library (python/src/, one file per area). In the
# build tree the package is build/python/photogonio/ (PYTHONPATH=build/python).
set(PHOTOGONIO_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/photogonio)

file(GLOB binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimisation (the library it links is not built for it) and no strip.
pybind11_add_module(photogonio_python MODULE NO_EXTRAS ${binding_sources})
set_target_properties(photogonio_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${PHOTOGONIO_PYTHON_PACKAGE_DIR})
target_link_libraries(photogonio_python PRIVATE photogonio)

# The package's Python files, copied beside the extension.
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/photogonio/*.py)
set(copied_files "")
foreach(f IN LISTS package_files)
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${PHOTOGONIO_PYTHON_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${PHOTOGONIO_PYTHON_PACKAGE_DIR}/${name}
                     DEPENDS ${f})
  list(APPEND copied_files ${PHOTOGONIO_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(photogonio_python_package ALL DEPENDS ${copied_files})
add_dependencies(photogonio_python photogonio_python_package)

install(TARGETS photogonio_python LIBRARY DESTINATION ${PHOTOGONIO_PYTHON_INSTALL_DIR}/photogonio)
install(FILES ${package_files} DESTINATION ${PHOTOGONIO_PYTHON_INSTALL_DIR}/photogonio)

# The Python tests (python/tests/test_<area>.py), one ctest `python_<area>` per file, run by
# Debian's pytest against the build tree's package, each well under 2 s of CPU (label fast).
# pytest's exit code 5 (no test collected) counts as skipped; a test whose optional requirement
# (pandas) is missing skips itself inside pytest.
if(PHOTOGONIO_BUILD_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE no_pytest
                  OUTPUT_QUIET ERROR_QUIET)
  if(no_pytest)
    message(STATUS "photogonio: the Python tests are not registered: pytest is missing (python3-pytest)")
  else()
    file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
    set(python_test_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PHOTOGONIO_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
    if(PHOTOGONIO_SANITIZE)
      # An instrumented module in an uninstrumented interpreter: the AddressSanitizer runtime must
      # be the first library loaded, with the C++ runtime beside it (its exception interceptors
      # look for the real __cxa_throw when it starts), and the interpreter's own allocations,
      # which it frees at exit or never, are not the module's leaks.
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                      OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
                      OUTPUT_VARIABLE cxx_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
      string(APPEND python_test_env ";LD_PRELOAD=${asan_runtime}:${cxx_runtime};ASAN_OPTIONS=detect_leaks=0")
    endif()
    foreach(t IN LISTS python_tests)
      get_filename_component(stem ${t} NAME_WE)
      string(REGEX REPLACE "^test_" "" area ${stem})
      add_test(NAME python_${area}
               COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t})
      set_tests_properties(python_${area} PROPERTIES
        LABELS fast
        TIMEOUT 900
        SKIP_RETURN_CODE 5
        ENVIRONMENT "${python_test_env}")
    endforeach()
  endif()
endif()
