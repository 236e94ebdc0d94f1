# Fuzz targets, one per loader: <name>_fuzz.cpp defines LLVMFuzzerTestOneInput; its seed
# corpus is fuzz/corpus/<name>/ and its dictionary fuzz/dict/<name>.dict.
#  - Every build with tests (gcc or clang): fuzz_<name>_replay runs the target once over each
#    corpus file (replay_main.cpp); ctest runs it as fuzz.<name>.corpus (a regression test).
#  - -DSEAWAY_BUILD_FUZZ=ON with clang: seaway_<name>_fuzz, the libFuzzer binary (ASan + UBSan,
#    the whole project instrumented; see the root CMakeLists.txt), and ctest runs a short fixed
#    number of fuzzing runs from the corpus as fuzz.<name>.libfuzzer. Longer runs:
#    scripts/fuzz.sh NAME SECONDS (docs/fuzzing.md).
set(fuzz_targets mesh hull sea_state scenario rao_csv wamit4 dis_pdu wamit bem_file)
set(fuzz_libs_mesh seaway::buoyancy)
set(fuzz_libs_hull seaway::buoyancy seaway::config)
set(fuzz_libs_sea_state seaway::config seaway::ocean)
set(fuzz_libs_scenario seaway::engine seaway::config)
set(fuzz_libs_rao_csv seaway::buoyancy)
set(fuzz_libs_wamit4 seaway::buoyancy)
set(fuzz_libs_dis_pdu seaway::net)             # DIS receive path (net/)
set(fuzz_libs_wamit seaway::config_hydrodb)      # WAMIT .1/.3/.hst importer (config/hydrodb)
set(fuzz_libs_bem_file seaway::config_hydrodb)   # Capytaine NetCDF, BEMIO HDF5 importers

foreach(name ${fuzz_targets})
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(SEAWAY_BUILD_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
      message(FATAL_ERROR "SEAWAY_BUILD_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
    endif()
    set(exe seaway_${name}_fuzz)
    add_executable(${exe} ${name}_fuzz.cpp)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
    if(SEAWAY_BUILD_TESTS)
      set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${name})
      file(MAKE_DIRECTORY ${work})
      set(runs 3000)
      if(name STREQUAL "bem_file")  # two reader processes per input: ~15 runs/s
        set(runs 300)
      endif()
      add_test(NAME fuzz.${name}.libfuzzer
               COMMAND ${exe} -runs=${runs} -rss_limit_mb=2048 -max_len=65536
                       -dict=${CMAKE_CURRENT_SOURCE_DIR}/dict/${name}.dict ${work} ${corpus})
      set(fuzz_env "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
      if(name STREQUAL "bem_file")  # the reader child's memory cap under ASan (scripts/fuzz.sh)
        list(APPEND fuzz_env "ASAN_OPTIONS=allocator_may_return_null=1:max_allocation_size_mb=1024")
      endif()
      set_tests_properties(fuzz.${name}.libfuzzer PROPERTIES LABELS "unit;fuzz"
        ENVIRONMENT "${fuzz_env}")
    endif()
  elseif(SEAWAY_BUILD_TESTS)
    set(exe fuzz_${name}_replay)
    add_executable(${exe} ${name}_fuzz.cpp replay_main.cpp)
    add_test(NAME fuzz.${name}.corpus COMMAND ${exe} ${corpus})
    set_tests_properties(fuzz.${name}.corpus PROPERTIES LABELS "unit;fuzz")
  endif()
  target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${exe} PRIVATE ${fuzz_libs_${name}} seaway::core nlohmann_json::nlohmann_json)
  target_compile_definitions(${exe} PRIVATE SEAWAY_FUZZ_ASSETS="${PROJECT_SOURCE_DIR}/assets")
endforeach()
