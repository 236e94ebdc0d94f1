#!/usr/bin/env bash
# seaway quick start.
#   ./seaway.sh            install what is missing, build (Release), run the main job
#   ./seaway.sh test       install, build, run the whole test suite (ctest)
#   ./seaway.sh ARGS...    install, build, run `seaway ARGS...`
# Environment: SEAWAY_PRESET (default release), SEAWAY_CTEST_ARGS (extra ctest arguments).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$here"
preset="${SEAWAY_PRESET:-release}"

"$here/scripts/install-deps.sh"
cmake --preset "$preset" >/dev/null
# the CLI alone for the main job and other commands (a newcomer's first run builds no tests or
# benchmarks); everything — tests, benchmarks, sanitizer variants — for `test`
if [ "${1:-}" = "test" ]; then
  cmake --build --preset "$preset" -- -j"$(nproc)" >&2
else
  cmake --build --preset "$preset" --target seaway -- -j"$(nproc)" >&2
fi
bin="$here/build/$preset/apps/seaway"

if [ "$#" -eq 0 ]; then
  # main job: the RAO check of the bundled Wigley III hull (physics towing tank against the
  # linear model and the closed form), written to out/rao, and one rendered frame beside it
  mkdir -p "$here/out"
  "$bin" rao --hull wigley3 --out "$here/out/rao"
  exec "$bin" snapshot --time 30 --camera orbit --out "$here/out/rao/snapshot.png"
elif [ "$1" = "test" ]; then
  shift
  # shellcheck disable=SC2086
  exec ctest --preset "$preset" ${SEAWAY_CTEST_ARGS:-} "$@"
else
  exec "$bin" "$@"
fi
