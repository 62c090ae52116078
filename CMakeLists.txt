cmake_minimum_required(VERSION 3.25)
project(skinpose VERSION 0.1.0 LANGUAGES CXX)

option(SKINPOSE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SKINPOSE_BUILD_BENCHMARKS "Build the Google Benchmark target" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(SkinposeDependencies)
include(SkinposeWarnings)

add_subdirectory(src/skinpose)
add_subdirectory(apps/skinpose)

if(SKINPOSE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SKINPOSE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
