add_executable(granwave granwave.cpp)
target_link_libraries(granwave PRIVATE granwave_app granwave_parallel)
# The plotting script goes next to the binary so that build/bin is self-contained.
configure_file(granwave-plot ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/granwave-plot COPYONLY)
