# cmake --install: the CLI, the library, its public headers and a CMake package, so that
# another project can find_package(photogonio) and link photogonio::photogonio.
include(CMakePackageConfigHelpers)
set(PHOTOGONIO_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/photogonio)

set_target_properties(photogonio_opencv PROPERTIES EXPORT_NAME opencv)
install(TARGETS photogonio photogonio_opencv EXPORT photogonioTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS photogonio_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The plugins, where the library looks for them (core/plugin.h).
install(TARGETS photogonio_codecs photogonio_evolve LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/photogonio)
# Public headers only: the modules' internal headers (their own helpers, never included by a
# public header) stay out of the installed tree.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/photogonio DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h"
        PATTERN "surface_kernel.h" EXCLUDE PATTERN "toml_fields.h" EXCLUDE
        PATTERN "raw_decode.h" EXCLUDE PATTERN "large_buffer.h" EXCLUDE PATTERN "tiff_format.h" EXCLUDE
        PATTERN "phong_lobe.h" EXCLUDE PATTERN "lobe_math.h" EXCLUDE PATTERN "models.h" EXCLUDE
        PATTERN "codec_table.h" EXCLUDE PATTERN "codecs.h" EXCLUDE PATTERN "evolve_table.h" EXCLUDE)
install(FILES ${CMAKE_BINARY_DIR}/generated/photogonio/core/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/photogonio/core)
install(EXPORT photogonioTargets NAMESPACE photogonio:: DESTINATION ${PHOTOGONIO_CMAKE_DIR})
configure_package_config_file(cmake/photogonioConfig.cmake.in
  ${CMAKE_BINARY_DIR}/photogonioConfig.cmake INSTALL_DESTINATION ${PHOTOGONIO_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/photogonioConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/photogonioConfig.cmake ${CMAKE_BINARY_DIR}/photogonioConfigVersion.cmake
        DESTINATION ${PHOTOGONIO_CMAKE_DIR})
