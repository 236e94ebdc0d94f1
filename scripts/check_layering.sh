#!/usr/bin/env bash
# The dependency direction of docs/architecture.md, checked on the sources: a module includes
# only modules below it, and the physics modules (ocean, buoyancy, hydro, engine) read no files
# themselves: no nlohmann/json in their headers and no config/ include anywhere in them (the
# readers live in config/, above them, and hand them plain structs). Prints every violation.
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
  [config]="core ocean buoyancy hydro engine config"
  [net]="core ocean buoyancy hydro engine"
  [render]="core ocean buoyancy"
)
status=0
for m in "${!allowed[@]}"; do
  [ -d "$m" ] || continue
  while IFS= read -r line; do
    file="${line%%:*}"
    dep="$(sed -E 's/.*#include "([a-z_]+)\/.*/\1/' <<<"${line#*:}")"
    [ "$dep" = "$m" ] && continue
    case " ${allowed[$m]} " in *" $dep "*) continue ;; esac
    echo "layering: $file includes $dep/ (a $m file may include: ${allowed[$m]:-nothing})"
    status=1
  done < <(grep -rEo '^#include "[a-z_]+/[^"]+"' --include='*.h' --include='*.cpp' --include='*.inc' "$m" | sed 's/:#/:#/')
done
for m in ocean buoyancy hydro engine; do
  if grep -rl '#include <nlohmann/json' --include='*.h' "$m" >/dev/null; then
    grep -rl '#include <nlohmann/json' --include='*.h' "$m" | sed 's/^/layering: JSON in a physics header: /'
    status=1
  fi
done
exit $status
