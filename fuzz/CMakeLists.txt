# libFuzzer targets over the deck reader and the SESAME reader (docs/fuzzing.md). Needs clang:
# configure with the `fuzz` preset. The reader code (setup, mesh, materials, state) is compiled
# here a second time, instrumented for coverage and with AddressSanitizer + UBSan, into
# crater_fuzz_core. toml++ and fmt link as Debian's g++-built shared libraries (same libstdc++
# ABI), exactly as crater does: toml++ used header-only would be instrumented too, but its
# internal debug assertions then fire on inputs its release build reports as syntax errors
# (docs/fuzzing.md). HDF5 is not needed.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "CRATER_BUILD_FUZZERS needs clang++ (libFuzzer): use the `fuzz` preset")
endif()

set(CRATER_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                           -fno-omit-frame-pointer)

file(GLOB_RECURSE CRATER_FUZZ_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/src/setup/*.cpp ${CMAKE_SOURCE_DIR}/src/mesh/*.cpp
     ${CMAKE_SOURCE_DIR}/src/materials/*.cpp ${CMAKE_SOURCE_DIR}/src/state/*.cpp)
add_library(crater_fuzz_core STATIC ${CRATER_FUZZ_CORE_SOURCES})
target_include_directories(crater_fuzz_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_definitions(crater_fuzz_core PUBLIC
  CRATER_MATERIAL_LIBRARY="${CRATER_MATERIAL_LIBRARY_FILE}")
target_compile_options(crater_fuzz_core PUBLIC -fsanitize=fuzzer-no-link ${CRATER_FUZZ_SANITIZERS})
target_link_libraries(crater_fuzz_core PUBLIC tomlplusplus::tomlplusplus fmt::fmt
                      OpenMP::OpenMP_CXX)

foreach(target fuzz_deck fuzz_sesame)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE crater_fuzz_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer ${CRATER_FUZZ_SANITIZERS})
endforeach()
