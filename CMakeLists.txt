cmake_minimum_required(VERSION 3.25)
project(seaway VERSION 0.1.0 LANGUAGES C CXX)

# seaway — marine dynamics sandbox. The module graph (docs/architecture.md; checked by
# scripts/check_layering.sh):
#   core <- ocean <- buoyancy <- hydro <- engine <- sim <- config <- apps
#   render <- ocean ; net <- ocean ; config_hydrodb <- hydro ; apps uses every module
# Each module is one library target; its link line is the only place it may reach.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SEAWAY_WERROR "Treat warnings as errors" OFF)
option(SEAWAY_BUILD_TESTS "Build the test suite" ON)
option(SEAWAY_BUILD_BENCH "Build seaway_bench" ON)
option(SEAWAY_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
set(SEAWAY_SANITIZE "" CACHE STRING "Sanitizers: '', 'address,undefined' or 'thread'")

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)
# GCC 12 reports false -Wrestrict on std::string concatenation at -O3 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)
endif()
if(SEAWAY_WERROR)
  add_compile_options(-Werror)
endif()
if(SEAWAY_SANITIZE)
  add_compile_options(-fsanitize=${SEAWAY_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${SEAWAY_SANITIZE})
  # GCC 12 under -fsanitize at -O2 reports false -Wmaybe-uninitialized inside std::function
  # (std::regex in apps/cmd_run.cpp); the sanitizers check initialisation at run time instead.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

if(SEAWAY_BUILD_FUZZ)
  # libFuzzer build (clang): every module carries the fuzzer's coverage instrumentation and
  # ASan + UBSan; the fuzz targets link -fsanitize=fuzzer (fuzz/CMakeLists.txt)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

include(cmake/seaway_module.cmake)

add_subdirectory(core)
add_subdirectory(ocean)
add_subdirectory(buoyancy)
add_subdirectory(hydro)
add_subdirectory(engine)
add_subdirectory(sim)
add_subdirectory(config)
add_subdirectory(net)
add_subdirectory(render)
add_subdirectory(apps)

if(SEAWAY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SEAWAY_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SEAWAY_BUILD_FUZZ OR SEAWAY_BUILD_TESTS)
  add_subdirectory(fuzz)  # corpus replay in every test build; libFuzzer targets with clang
endif()
