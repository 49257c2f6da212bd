#!/usr/bin/env bash
# The layering rule (docs/architecture.md): includes run one way only,
#   gear_dynamics (laws) -> models -> controller -> scenarios -> render, cli, bench, tests.
# Also: controller/tuning/ is a generic swarm (it includes nothing of lgsim outside itself), and
# scenarios/run/ never includes scenarios/io/ (it works on loaded scenarios).
# Prints every include that runs back up, as file:line: include, and exits 1 if there is one.
set -uo pipefail
cd "$(dirname "$0")/.."

rank() {
  case "$1" in
    gear_dynamics/*) echo 1 ;;
    models/*) echo 2 ;;
    controller/*) echo 3 ;;
    scenarios/*) echo 4 ;;
    render/*) echo 5 ;;
    cli/* | bench/*) echo 6 ;;
    tests/*) echo 7 ;;
    *) echo 0 ;;
  esac
}

bad=0
while IFS= read -r file; do
  from=$(rank "$file")
  while IFS=: read -r line include; do
    target=$(sed -E 's/.*#include "([^"]+)".*/\1/' <<<"$include")
    to=$(rank "$target")
    [ "$to" = 0 ] && continue  # not a project header
    why=""
    if [ "$to" -gt "$from" ]; then why="a lower layer includes a higher one"; fi
    case "$file" in
      controller/tuning/*) case "$target" in controller/tuning/*) ;; *) why="controller/tuning/ includes lgsim outside itself" ;; esac ;;
      scenarios/run/*) case "$target" in scenarios/io/*) why="scenarios/run/ includes scenarios/io/" ;; esac ;;
    esac
    if [ -n "$why" ]; then
      echo "$file:$line: $include   ($why)"
      bad=1
    fi
  done < <(grep -n '^[[:space:]]*#include "' "$file")
done < <(git ls-files '*.hpp' '*.cpp' 2>/dev/null || find gear_dynamics models controller scenarios render cli bench tests -name '*.[hc]pp')

if [ "$bad" = 0 ]; then echo "layers: every include runs downward"; fi
exit "$bad"
