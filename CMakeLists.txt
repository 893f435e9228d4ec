cmake_minimum_required(VERSION 3.22)
project(hlsm VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HLSM_BUILD_TESTS "Build the unit and integration tests" ON)
option(HLSM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

# ccache makes rebuilds of the heavy (LibTorch) translation units cheap.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(Threads REQUIRED)
find_package(simdjson REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
# LibTorch (Debian's libtorch-dev, CPU): found here so its imported targets are visible to
# every directory that links hlsm_nn, not only src/hlsm/nn.
find_package(Torch REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)

add_subdirectory(src/hlsm)

if(HLSM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HLSM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
