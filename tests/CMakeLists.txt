# Test sources *_test.cpp, mirrored by module folder, built into one executable per module and
# label set (below). Labels come from a line
# in the file itself:   // ctest-labels: unit physics
# (unit, physics, render, slow). The whole suite is discovered with gtest_discover_tests.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# One precompiled header for every test executable (GoogleTest, Eigen, nlohmann-json and the
# standard headers most tests include): parsing them was half of a test's compile time.
set(test_defs
  SEAWAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SEAWAY_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/assets/reference"
  SEAWAY_BINARY="$<TARGET_FILE:seaway>")
add_library(seaway_test_pch OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/pch.cpp)
target_link_libraries(seaway_test_pch PRIVATE seaway_apps GTest::gtest)
target_compile_definitions(seaway_test_pch PRIVATE ${test_defs})
# GCC 12 reports false -Wstringop-overflow and -Warray-bounds inside std::char_traits
# (std::string at -O3, the family of GCC bug 105329) in some tests once those headers come
# through the precompiled header; the asan preset checks the tests' bounds for real.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(test_opts -Wno-stringop-overflow -Wno-array-bounds)
endif()
# The test sources at -O1: most of a test file's compile time is the optimiser's on GoogleTest's
# expansions (-ftime-report: 60 %), and the code a test exercises is in the libraries, at -O3.
list(APPEND test_opts -O1)
target_compile_options(seaway_test_pch PRIVATE ${test_opts})
target_precompile_headers(seaway_test_pch PRIVATE
  <gtest/gtest.h> <Eigen/Core> <Eigen/Geometry> <nlohmann/json.hpp>
  <algorithm> <cmath> <cstdio> <cstdlib> <filesystem> <fstream> <functional> <map> <memory>
  <sstream> <string> <vector>)
# Group the files by module and label set; each group is one executable (linking ~190
# executables, one per file, was a fifth of CI's build). A file that replaces the global
# operator new (an allocation-counting test) keeps an executable of its own, so its allocator
# counts only its own tests. The CTest names stay <module>.<Suite>.<Test>.
set(test_groups "")
foreach(src ${test_srcs})
  get_filename_component(name ${src} NAME_WE)
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${src})
  get_filename_component(module ${rel} DIRECTORY)
  file(STRINGS ${src} label_line REGEX "^// ctest-labels:" LIMIT_COUNT 1)
  set(labels unit)
  if(label_line)
    string(REGEX REPLACE "^// ctest-labels:[ ]*" "" labels "${label_line}")
    separate_arguments(labels)
  endif()
  list(SORT labels)
  list(REMOVE_DUPLICATES labels)
  string(REPLACE ";" "_" label_key "${labels}")
  file(STRINGS ${src} own_new REGEX "operator new\\(|counting_new[.]h" LIMIT_COUNT 1)
  if(own_new)
    set(group ${module}_${name})
  else()
    set(group ${module}_tests_${label_key})
  endif()
  if(NOT group IN_LIST test_groups)
    list(APPEND test_groups ${group})
    set(group_module_${group} ${module})
    set(group_labels_${group} ${labels})
  endif()
  list(APPEND group_srcs_${group} ${src})
endforeach()
foreach(target ${test_groups})
  set(module ${group_module_${target}})
  set(labels ${group_labels_${target}})
  add_executable(${target} ${group_srcs_${target}})
  add_dependencies(${target} seaway)  # CLI tests run the built binary
  target_link_libraries(${target} PRIVATE seaway_apps GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE ${test_defs})
  target_compile_options(${target} PRIVATE ${test_opts})
  target_precompile_headers(${target} REUSE_FROM seaway_test_pch)
  gtest_discover_tests(${target} TEST_PREFIX "${module}." DISCOVERY_TIMEOUT 60
                       TEST_LIST ${target}_TESTS)
  # Labels are set by a script that ctest includes after the discovered tests (a list cannot
  # pass through gtest_discover_tests' PROPERTIES); ${target}_TESTS is set by the discovery.
  # The slow tests get a high COST so that a parallel ctest without timings from an earlier run
  # (CI's clean clone) starts them first instead of leaving the longest for the end.
  set(cost 1)
  if("slow" IN_LIST labels)
    set(cost 100)
  endif()
  set(label_script ${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake)
  file(WRITE ${label_script}
       "if(DEFINED ${target}_TESTS)\n"
       "  set_tests_properties(\${${target}_TESTS} PROPERTIES LABELS \"${labels}\" COST ${cost})\n"
       "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${label_script})
endforeach()

# --- ThreadSanitizer build of the triple-buffer test (ocean/ocean_surface.h) ------------------
# The main suite is a Release build without sanitizers. So that `ctest --preset release` (what
# CI runs) also checks OceanSurface's release/acquire publication under ThreadSanitizer, the
# writer/reader test is built a second time together with the ocean and core sources it runs,
# all compiled with -fsanitize=thread (a race in an uninstrumented library would go unseen).
# Skipped in sanitizer presets: `cmake --preset tsan` builds the whole suite with TSan anyway.
if(NOT SEAWAY_SANITIZE)
  file(GLOB tsan_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/ocean/*.cpp
       ${PROJECT_SOURCE_DIR}/core/*.cpp)
  add_executable(ocean_ocean_surface_threads_tsan ocean/ocean_surface_threads_test.cpp
                 ${tsan_srcs})
  target_include_directories(ocean_ocean_surface_threads_tsan PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(ocean_ocean_surface_threads_tsan PRIVATE -fsanitize=thread -g -O1)
  target_link_options(ocean_ocean_surface_threads_tsan PRIVATE -fsanitize=thread)
  target_link_libraries(ocean_ocean_surface_threads_tsan PRIVATE Eigen3::Eigen GTest::gtest
                        GTest::gtest_main Threads::Threads)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/ocean/wave_kernel_avx2.cpp
                              PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  add_test(NAME ocean.OceanSurfaceThreads.tsan COMMAND ocean_ocean_surface_threads_tsan)
  # halt_on_error: the first race report fails the test
  set_tests_properties(ocean.OceanSurfaceThreads.tsan PROPERTIES LABELS "unit;tsan"
                       ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1")
endif()

# The modules' dependency direction (docs/architecture.md) and "no file reading in the physics
# modules" (issue 13), checked on the sources; it fails naming every offending include.
add_test(NAME layering.DependencyDirection COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_layering.sh)
set_tests_properties(layering.DependencyDirection PROPERTIES LABELS "unit")
