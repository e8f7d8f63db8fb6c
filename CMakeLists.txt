cmake_minimum_required(VERSION 3.25)
project(crater VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CRATER_BUILD_TESTS "Build the test suite" ON)
option(CRATER_BUILD_BENCHMARKS "Build Google Benchmark micro-benchmarks" ON)
option(CRATER_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only; preset fuzz)" OFF)

find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3.11 REQUIRED)  # reading summary.json (crater sweep)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

file(GLOB_RECURSE CRATER_LIB_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/src/*.cpp)
list(FILTER CRATER_LIB_SOURCES EXCLUDE REGEX ".*/src/app/main\\.cpp$")

add_library(crater_lib STATIC ${CRATER_LIB_SOURCES})
target_include_directories(crater_lib PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_include_directories(crater_lib SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(crater_lib PUBLIC tomlplusplus::tomlplusplus CLI11::CLI11 fmt::fmt
                      ${HDF5_C_LIBRARIES} OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)
# The shipped material library (src/setup/material_library.cpp), also used by the fuzz build.
set(CRATER_MATERIAL_LIBRARY_FILE "${CMAKE_SOURCE_DIR}/materials/library.toml")
target_compile_definitions(crater_lib PUBLIC CRATER_VERSION="${PROJECT_VERSION}"
  CRATER_MATERIAL_LIBRARY="${CRATER_MATERIAL_LIBRARY_FILE}"
  CRATER_TOOLS_DIR="${CMAKE_SOURCE_DIR}/tools")

add_executable(crater src/app/main.cpp)
target_link_libraries(crater PRIVATE crater_lib)

if(CRATER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CRATER_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
if(CRATER_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
