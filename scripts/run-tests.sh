#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test through ctest.
#   scripts/run-tests.sh              Release-with-debug-info build in build/
#   scripts/run-tests.sh --sanitize   AddressSanitizer + UBSan build in build-sanitize/
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh

preset=default
[[ "${1:-}" == "--sanitize" ]] && preset=sanitize
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
ctest --preset "$preset" -j "$(nproc)"
