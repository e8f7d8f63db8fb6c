find_package(GTest REQUIRED)
include(GoogleTest)

# Every tests/**/test_*.cpp joins one GoogleTest binary; each TEST becomes its own CTest entry.
file(GLOB_RECURSE CRATER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_executable(crater_tests ${CRATER_TEST_SOURCES})
target_include_directories(crater_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(crater_tests PRIVATE crater_lib GTest::gtest_main)
target_compile_definitions(crater_tests PRIVATE
  CRATER_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  CRATER_BINARY="$<TARGET_FILE:crater>")
add_dependencies(crater_tests crater)
# ctest runs two tests at once on two cores: one OpenMP thread each (tests that need two set it
# themselves), and passive waiting so an oversubscribed barrier does not spin.
gtest_discover_tests(crater_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 1500 ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")

# The study's Python tools (tools/study/): figures and table from a fake sweep directory,
# run_study.sh --dry-run. Debian's python3 with numpy, matplotlib and h5py.
if(EXISTS /usr/bin/python3)
  add_test(NAME study_tools COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/study/test_figures.py)
  set_tests_properties(study_tools PROPERTIES TIMEOUT 120 ENVIRONMENT "MPLBACKEND=Agg")
  add_test(NAME study_drag_fit COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/study/test_drag_fit.py)
  set_tests_properties(study_drag_fit PROPERTIES TIMEOUT 60)
  add_test(NAME study_resolution COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/study/test_resolution.py)
  set_tests_properties(study_resolution PROPERTIES TIMEOUT 60 ENVIRONMENT "MPLBACKEND=Agg")
  add_test(NAME study_penetration_phases COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/study/test_penetration_phases.py)
  set_tests_properties(study_penetration_phases PROPERTIES TIMEOUT 60)
  add_test(NAME study_hardened_layer COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/study/test_hardened_layer.py)
  set_tests_properties(study_hardened_layer PROPERTIES TIMEOUT 60 ENVIRONMENT "MPLBACKEND=Agg")
endif()
