#!/usr/bin/env bash
# The dependency direction of docs/architecture.md, checked on the sources:
#  1. a module includes only modules below it (apps, bench and fuzz included);
#  2. inside a module the files form no cycle: with a.h/a.cpp as one concept "a", an include
#     of m/b.h from a is an arrow a → b, and the arrows of a module have no loop (tsort);
#  3. the physics modules (ocean, buoyancy, hydro, engine, sim) read no files themselves: no
#     nlohmann/json in their headers and no config/ include anywhere in them (the readers live
#     in config/, above them, and hand them plain structs); the stepping core and the harness
#     (engine, sim) read and write no files at all: no core/atomic_file.h, no <fstream> (a
#     recording goes to a sim::RecordingSink; config/recording_csv.h is the CSV one);
#  4. no process-wide hook: no module below apps keeps a settable std::function at namespace
#     scope or a set_*_loader/_hook/_provider function (what a vessel needs comes in its design).
# Prints every violation and exits 1 if there is one.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
# module → modules it may include (besides itself)
declare -A allowed=(
  [core]=""
  [ocean]="core"
  [buoyancy]="core ocean"
  [hydro]="core ocean buoyancy"
  [engine]="core ocean buoyancy hydro"
  [sim]="core ocean buoyancy hydro engine"
  [config]="core ocean buoyancy hydro engine sim"
  [net]="core ocean"
  [render]="core ocean buoyancy"
  [apps]="core ocean buoyancy hydro engine sim config net render"
  [bench]="core ocean buoyancy hydro engine sim config net render apps"
  [fuzz]="core ocean buoyancy hydro engine sim config net"
)
status=0
for m in "${!allowed[@]}"; do
  [ -d "$m" ] || continue
  while IFS= read -r line; do
    file="${line%%:*}"
    dep="${line#*#include \"}"  # the module: what the include names before its first /
    dep="${dep%%/*}"
    [ "$dep" = "$m" ] && continue
    case " ${allowed[$m]} " in *" $dep "*) continue ;; esac
    echo "layering: $file includes $dep/ (a $m file may include: ${allowed[$m]:-nothing})"
    status=1
  done < <(grep -rEo '^#include "[a-z_]+/[^"]+"' --include='*.h' --include='*.cpp' --include='*.inc' "$m" | sed 's/:#/:#/')
done

# 2. no cycle inside a module (sub-folders such as config/hydrodb are modules of their own)
for m in core ocean buoyancy hydro engine sim config config/hydrodb net render apps; do
  [ -d "$m" ] || continue
  # one grep for the module's files (file:include) turned into "a b" lines, a ≠ b
  edges="$(grep -EoH "^#include \"$m/[a-z0-9_]+\.(h|inc)\"" "$m"/*.h "$m"/*.cpp "$m"/*.inc 2>/dev/null |
    sed -E "s|^$m/([a-z0-9_]+)\.[a-z]+:#include \"$m/([a-z0-9_]+)\..*|\1 \2|" |
    awk '$1 != $2' | sort -u || true)"
  [ -n "$edges" ] || continue
  if ! out="$(tsort <<<"$edges" 2>&1 >/dev/null)" || [ -n "$out" ]; then
    echo "layering: $m/ has a cycle among its files:"
    sed 's/^tsort: /  /' <<<"$out"
    status=1
  fi
done

# 3. no file formats in the physics modules
for m in ocean buoyancy hydro engine sim; do
  [ -d "$m" ] || continue
  if grep -rl '#include <nlohmann/json' --include='*.h' "$m" >/dev/null; then
    grep -rl '#include <nlohmann/json' --include='*.h' "$m" | sed 's/^/layering: JSON in a physics header: /'
    status=1
  fi
done

for m in engine sim; do
  [ -d "$m" ] || continue
  if grep -rlE '#include ("core/atomic_file.h"|<fstream>)' --include='*.h' --include='*.cpp' "$m" >/dev/null; then
    grep -rlE '#include ("core/atomic_file.h"|<fstream>)' --include='*.h' --include='*.cpp' "$m" |
      sed 's/^/layering: file input or output in the engine or the harness: /'
    status=1
  fi
done

# 4. no process-wide hooks below apps
for m in core ocean buoyancy hydro engine sim config net render; do
  [ -d "$m" ] || continue
  if grep -rnE '^(static )?std::function<[^;]*> *[a-z_]+( *=[^;]*)?;|^[^/]*\bset_[a-z_]*(loader|hook|provider)\(' \
       --include='*.h' --include='*.cpp' "$m"; then
    echo "layering: a process-wide hook in $m/ (above: pass what a vessel needs in its design)"
    status=1
  fi
done
exit $status
