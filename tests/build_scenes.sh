#!/usr/bin/env bash
# The scenes.build CTest test, setup of the hlsm_scenes fixture: compiles the 120 floor plans
# once into the scene cache the integration tests share (HLSM_TEST_SCENES).
# Usage: build_scenes.sh HLSM_PROGRAM SHARED_DIR CACHE_DIR
# Rebuilt from nothing when the program is newer than the last build, since a changed builder
# may give other scenes for the same inputs; otherwise `hlsm sim build` reuses the cache
# while the inputs are unchanged. Without the shared data it exits 77, which CTest reports
# as skipped, and the tests needing the scenes skip as they do.
set -euo pipefail
hlsm=$1
shared=$2
cache=${3:?cache directory}
if [ ! -d "$shared/alfred/json_2.1.0" ]; then
  echo "scenes.build: shared data not found at $shared (set HLSM_SHARED when configuring): skipped"
  exit 77
fi
built="$cache/built_by_hlsm"
if [ ! -e "$built" ] || [ "$hlsm" -nt "$built" ]; then
  rm -rf "$cache"
fi
"$hlsm" sim build --data "$shared" --cache "$cache"
touch "$built"
