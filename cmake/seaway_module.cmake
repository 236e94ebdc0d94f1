# seaway_module(NAME [DEPS ...] [PRIVATE_DEPS ...])
# One library per module folder: globs NAME/*.cpp; a folder with no sources yet is an
# INTERFACE target, so dependants can link it before it has code.
function(seaway_module name)
  cmake_parse_arguments(M "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  if(srcs)
    add_library(seaway_${name} STATIC ${srcs})
    target_include_directories(seaway_${name} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(seaway_${name} PUBLIC ${M_DEPS} PRIVATE ${M_PRIVATE_DEPS})
    # *_avx2.cpp kernels are compiled for AVX2 + FMA and called only after
    # core::cpu_has_avx2_fma() (core/cpu.h), so the library still runs without them
    set(avx2_srcs ${srcs})
    list(FILTER avx2_srcs INCLUDE REGEX ".*_avx2\\.cpp$")
    if(avx2_srcs)
      set_source_files_properties(${avx2_srcs} PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
    endif()
  else()
    add_library(seaway_${name} INTERFACE)
    target_include_directories(seaway_${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(seaway_${name} INTERFACE ${M_DEPS})
  endif()
  add_library(seaway::${name} ALIAS seaway_${name})
endfunction()
