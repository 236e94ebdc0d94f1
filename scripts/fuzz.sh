#!/usr/bin/env bash
# Runs one libFuzzer target for a while: scripts/fuzz.sh NAME SECONDS [extra libFuzzer flags]
# NAME: mesh hull sea_state scenario rao_csv wamit4 (fuzz/<NAME>_fuzz.cpp). Builds the clang
# fuzz tree build/fuzz if needed (ASan + UBSan, the whole project instrumented), fuzzes from
# the seed corpus fuzz/corpus/NAME with the format's dictionary and a 2 GB memory limit, and
# keeps new inputs in build/fuzz/work/NAME (crashers: build/fuzz/work/NAME-crash-*; add a fixed
# one to fuzz/corpus/NAME so the replay test keeps it). docs/fuzzing.md.
set -euo pipefail
name=${1:?usage: scripts/fuzz.sh NAME SECONDS}
secs=${2:?usage: scripts/fuzz.sh NAME SECONDS}
shift 2
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build/fuzz
if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSEAWAY_BUILD_FUZZ=ON -DSEAWAY_BUILD_TESTS=OFF \
    -DSEAWAY_BUILD_BENCH=OFF
fi
cmake --build "$build" --target "seaway_${name}_fuzz"
work=$build/work/$name
mkdir -p "$work"
cd "$build/work"
# third-party leaks seaway cannot free (fuzz/lsan.supp says which and why)
export LSAN_OPTIONS="suppressions=$root/fuzz/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
# bem_file: the libraries run in a child (config/hydrodb/isolated_read.h), whose address-space limit
# ASan cannot have; ASan's allocator refuses > 1 GiB instead (malloc returns NULL, as under the
# limit), so a corrupted file's multi-gigabyte request is the library's error, not an OOM report
if [ "$name" = bem_file ]; then
  export ASAN_OPTIONS="allocator_may_return_null=1:max_allocation_size_mb=1024${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
fi
# bem_file's long runs read in process (coverage-guided) under libFuzzer's fork mode, which goes on
# after the crashes libnetcdf/libhdf5 have on some corrupted files (they are the libraries' own;
# seaway reads in a child and says one line: config/hydrodb/isolated_read.h). Each crash is kept
# as build/fuzz/work/bem_file-crash-* (or in fork mode crash-* in build/fuzz/work) for triage.
if [ "$name" = bem_file ] && [ "${SEAWAY_BEM_FUZZ_IN_PROCESS:-1}" = 1 ]; then
  export SEAWAY_BEM_FUZZ_IN_PROCESS=1
  # libnetcdf's own NC4_open leak (fuzz/lsan.supp) runs through uninstrumented frames that only
  # the slow unwinder sees
  export ASAN_OPTIONS="fast_unwind_on_malloc=0:malloc_context_size=100:$ASAN_OPTIONS"
  set -- -fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1 "$@"
fi
exec "$build/fuzz/seaway_${name}_fuzz" -max_total_time="$secs" -rss_limit_mb=2048 \
  -max_len=65536 -dict="$root/fuzz/dict/$name.dict" -artifact_prefix="$work-" -print_final_stats=1 \
  "$@" "$work" "$root/fuzz/corpus/$name"
