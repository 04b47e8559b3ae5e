# A project embedding granwave from source, as a user would with add_subdirectory or
# FetchContent: GRANWAVE_SOURCE is the granwave source tree.
cmake_minimum_required(VERSION 3.20)
project(granwave_embed LANGUAGES C CXX)
add_subdirectory(${GRANWAVE_SOURCE} granwave)
add_subdirectory(${GRANWAVE_SOURCE}/examples/consumer consumer)
