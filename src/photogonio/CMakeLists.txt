# Modules in dependency order; see docs/90-design.md ("Modules") for who may use whom.
photogonio_module(core LIBS Eigen3::Eigen nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus TBB::tbb Threads::Threads
                       ${CMAKE_DL_LIBS})
photogonio_module(colour DEPS core)
photogonio_module(geometry DEPS core)
photogonio_module(imaging DEPS core LIBS photogonio_opencv PkgConfig::LIBRAW)
photogonio_module(brdf DEPS core colour LIBS hwy::hwy)
photogonio_module(measure DEPS core colour geometry imaging brdf)
photogonio_module(fit DEPS core brdf colour measure LIBS NLopt::nlopt_cxx)
photogonio_module(gonio DEPS core colour measure brdf)
photogonio_module(simulate DEPS core brdf colour geometry imaging measure gonio)
photogonio_module(render DEPS core brdf colour imaging geometry)
photogonio_module(report DEPS core brdf colour measure fit gonio render)
photogonio_module(jobs DEPS core colour geometry measure fit gonio simulate render report)

# The plugins (core/plugin.h), loaded on first use: OpenCV's image codecs for imaging, pagmo2's
# global optimisers for fit. The installed library, and whatever links modules through
# photogonio_link_modules (tests, benchmarks, fuzz targets), builds them.
photogonio_plugin(codecs imaging/plugin/codecs_plugin.cpp LIBS photogonio_opencv_codecs)
photogonio_plugin(evolve fit/plugin/evolve_plugin.cpp LIBS Pagmo::pagmo)
# pagmo's algorithms hold Eigen vectors that libpagmo allocates with the system's malloc and the
# plugin's inline destructors free: the plugin frees them the same way in every build (under
# AddressSanitizer Eigen would otherwise switch to its own aligned allocator, whose free does
# not match libpagmo's allocation).
target_compile_definitions(photogonio_evolve PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=1)

# The one installed library: every module's objects.
add_library(photogonio STATIC)
add_library(photogonio::photogonio ALIAS photogonio)
get_property(all_modules GLOBAL PROPERTY PHOTOGONIO_MODULES)
foreach(m IN LISTS all_modules)
  target_sources(photogonio PRIVATE $<TARGET_OBJECTS:photogonio_${m}>)
endforeach()
target_include_directories(photogonio PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
  $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Public: the libraries the installed headers include (Eigen, nlohmann/json, toml++). The rest
# are the implementation's own; a consumer of the static library links them, but never sees
# their headers.
target_link_libraries(photogonio
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus
  PRIVATE TBB::tbb Threads::Threads ${CMAKE_DL_LIBS} NLopt::nlopt_cxx hwy::hwy PkgConfig::LIBRAW photogonio_opencv)
add_dependencies(photogonio photogonio_codecs photogonio_evolve)
# A sanitized library's objects call the sanitizers' runtimes: whatever links it (the installed
# package's consumers too) links them.
if(PHOTOGONIO_SANITIZE)
  target_link_options(photogonio INTERFACE -fsanitize=address,undefined)
endif()
