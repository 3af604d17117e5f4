# Every dependency is a Debian package (scripts/install-deps installs them).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(TBB REQUIRED)
# Debian ships two NLoptConfig.cmake (C in cmake/nlopt, C++ in cmake/nlopt_cxx); we want the C++ one.
set(NLopt_DIR /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx CACHE PATH "NLopt C++ package" FORCE)
find_package(NLopt REQUIRED CONFIG)
find_package(pagmo REQUIRED)
find_package(hwy 1.0 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBRAW REQUIRED IMPORTED_TARGET libraw_r)

# Debian splits OpenCV into per-module packages; only libopencv-dev (which pulls in every
# module, VTK included) ships OpenCVConfig.cmake. We need four modules, so find them directly.
# imgcodecs (which loads GDAL, GDCM and about 130 other libraries) is its own target: only the
# codec plugin (core/plugin.h), the tests and the benchmarks link it.
find_path(OpenCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
add_library(photogonio_opencv INTERFACE)
target_include_directories(photogonio_opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIR})
foreach(part core imgproc photo)
  find_library(OpenCV_${part}_LIBRARY opencv_${part} REQUIRED)
  target_link_libraries(photogonio_opencv INTERFACE ${OpenCV_${part}_LIBRARY})
endforeach()
find_library(OpenCV_imgcodecs_LIBRARY opencv_imgcodecs REQUIRED)
add_library(photogonio_opencv_codecs INTERFACE)
target_link_libraries(photogonio_opencv_codecs INTERFACE photogonio_opencv ${OpenCV_imgcodecs_LIBRARY})

find_package(Threads REQUIRED)
