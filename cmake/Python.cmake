# The Python module `import photogonio` (python/, docs/python.md), built by pybind11 for Debian's
# Python (/usr/bin/python3, which has NumPy). On by default when pybind11 and Python's
# development headers are found.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  set(photogonio_python_found ON)
else()
  set(photogonio_python_found OFF)
endif()
option(PHOTOGONIO_BUILD_PYTHON "Build the Python module (needs pybind11 and the Python headers)"
       ${photogonio_python_found})
if(PHOTOGONIO_BUILD_PYTHON AND NOT photogonio_python_found)
  message(FATAL_ERROR "PHOTOGONIO_BUILD_PYTHON is ON but pybind11 or the Python headers were not found "
                      "(Python3_FOUND=${Python3_FOUND}, pybind11_FOUND=${pybind11_FOUND}): install "
                      "pybind11-dev python3-pybind11 python3-dev (scripts/install-deps), or configure "
                      "with -DPHOTOGONIO_BUILD_PYTHON=OFF")
elseif(NOT PHOTOGONIO_BUILD_PYTHON)
  if(photogonio_python_found)
    message(STATUS "photogonio: the Python module is off (PHOTOGONIO_BUILD_PYTHON=OFF)")
  else()
    message(STATUS "photogonio: the Python module is not built: pybind11 or the Python headers are "
                   "missing (install pybind11-dev python3-pybind11 python3-dev: scripts/install-deps)")
  endif()
else()
  # Where `cmake --install` puts the package, relative to the prefix: Debian's own directories
  # for /usr and /usr/local (on sys.path), the standard site-packages for any other prefix.
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c
      "import sys, sysconfig; p = sys.argv[1].rstrip('/'); s = sysconfig.get_scheme_names(); v = sysconfig.get_python_version(); print('lib/python3/dist-packages' if p == '/usr' and 'deb_system' in s else 'lib/python' + v + '/dist-packages' if p == '/usr/local' and 'posix_local' in s else 'lib/python' + v + '/site-packages')"
      ${CMAKE_INSTALL_PREFIX}
    OUTPUT_VARIABLE photogonio_python_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(PHOTOGONIO_PYTHON_INSTALL_DIR ${photogonio_python_dir} CACHE STRING
      "Where cmake --install puts the Python package, relative to the prefix")
  message(STATUS "photogonio: the Python module for ${Python3_EXECUTABLE} (pybind11 ${pybind11_VERSION}), "
                 "installed to <prefix>/${PHOTOGONIO_PYTHON_INSTALL_DIR}")
endif()
