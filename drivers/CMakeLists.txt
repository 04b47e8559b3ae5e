add_executable(granwave granwave.cpp)
target_link_libraries(granwave PRIVATE granwave_app granwave_parallel)
if(GRANWAVE_SANITIZE)
  # Plugins stay loaded until the leak check at exit (keep_modules_loaded.cpp); exported so
  # that the libraries' calls bind to it rather than to libc's.
  target_sources(granwave PRIVATE keep_modules_loaded.cpp)
  target_link_options(granwave PRIVATE -Wl,--export-dynamic-symbol=dlclose)
endif()
# The plotting script goes next to the binary so that build/bin is self-contained.
configure_file(granwave-plot ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/granwave-plot COPYONLY)
