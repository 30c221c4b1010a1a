#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test through ctest.
#   scripts/run-tests.sh              Release-with-debug-info build in build/: every test
#   scripts/run-tests.sh --sanitize   AddressSanitizer + UBSan build in build-sanitize/: every test
#                                     but the long numeric sweeps and the generated-code compiles
#                                     (labels slow, plants, codegen), which the release pass ran
#   scripts/run-tests.sh --fuzz [S]   clang build of the libFuzzer targets in build-fuzz/, each run
#                                     for S seconds (default 60) from its seed corpus (tests/fuzz)
# A quick subset: ctest --preset default -L quick.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh

preset=default
configure=()
case "${1:-}" in
  --sanitize) preset=sanitize ;;
  --fuzz)
    preset=fuzz
    configure=(-DLAWGEN_FUZZ_SECONDS="${2:-60}")
    ;;
  "") ;;
  *) echo "usage: $0 [--sanitize | --fuzz [SECONDS]]" >&2; exit 2 ;;
esac
cmake --preset "$preset" "${configure[@]}" >/dev/null
cmake --build --preset "$preset"
ctest --preset "$preset" -j "$(nproc)"
