# The installed package and the embedded source tree, used as a C++ library
# (examples/consumer). Both need every layer built, as after a full build.
find_program(GRANWAVE_CCACHE ccache)
set(_launcher "")
if(GRANWAVE_CCACHE)
  set(_launcher ${GRANWAVE_CCACHE})
endif()

# cmake --install into a fresh prefix; find_package and pkg-config consumers built and run.
# (One to two minutes: two compiles of the consumer.)
add_test(NAME install_and_consume
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_and_consume ${_launcher})
set_tests_properties(install_and_consume PROPERTIES LABELS install TIMEOUT 600 PROCESSORS 2)

# add_subdirectory: the parent's configure and the consumer's compile every time; the full
# build of the library inside the parent (minutes) only when asked for.
option(GRANWAVE_TEST_EMBED_FULL "ctest builds granwave inside a parent project and runs the consumer" OFF)
set(_embed_mode compile)
if(GRANWAVE_TEST_EMBED_FULL)
  set(_embed_mode full)
endif()
add_test(NAME add_subdirectory_consumer
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/embed_consumer.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/embed ${_embed_mode} ${_launcher})
set_tests_properties(add_subdirectory_consumer PROPERTIES LABELS install TIMEOUT 1800 PROCESSORS 2)
