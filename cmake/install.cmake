# cmake --install --prefix P: bin/granwave and the plotting tools, include/granwave (with the
# generated build_info.hpp), lib/libgranwave_*.a, lib/cmake/granwave (granwaveConfig.cmake,
# the exported targets granwave::granwave and granwave::<layer>) and lib/pkgconfig/granwave.pc.
# The python/ package adds its own rule in python/CMakeLists.txt.
include(CMakePackageConfigHelpers)

get_property(_granwave_layers GLOBAL PROPERTY GRANWAVE_LAYERS)
set(GRANWAVE_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/granwave)

install(TARGETS ${_granwave_layers} granwave_library EXPORT granwaveTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS granwave RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The plotting tools: granwave-plot and the Python modules beside it in drivers/ (which it
# may import from its own directory).
file(GLOB _granwave_plot_tools ${PROJECT_SOURCE_DIR}/drivers/granwave-plot*
     ${PROJECT_SOURCE_DIR}/drivers/*.py)
install(PROGRAMS ${_granwave_plot_tools} DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/granwave DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${GRANWAVE_GENERATED_INCLUDE}/granwave/build_info.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/granwave)

install(EXPORT granwaveTargets NAMESPACE granwave:: DESTINATION ${GRANWAVE_CMAKE_INSTALL_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/granwaveConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/granwaveConfig.cmake
                              INSTALL_DESTINATION ${GRANWAVE_CMAKE_INSTALL_DIR})
# 0.x: a minor release may change the API, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/granwaveConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/granwaveConfig.cmake
              ${PROJECT_BINARY_DIR}/granwaveConfigVersion.cmake
        DESTINATION ${GRANWAVE_CMAKE_INSTALL_DIR})

include(${CMAKE_CURRENT_LIST_DIR}/pkgconfig.cmake)
