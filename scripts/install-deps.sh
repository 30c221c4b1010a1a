#!/usr/bin/env bash
# Installs, from Debian's packages only, whatever lawgen needs that this machine lacks.
# Idempotent and quiet when everything is present; needs root (or sudo) only when it installs.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config
  libginac-dev libcln-dev      # symbolic engine of the generator
  libeigen3-dev                # runtime linear algebra
  libfmt-dev                   # formatting in generator and runtime
  libcli11-dev                 # command lines of lawgen and lawsim
  libtomlplusplus-dev          # spec, recipe and scenario files
  nlohmann-json3-dev           # lawrun reads lawgen's derivation.json
  libmstch-dev libboost-dev    # mustache templates (mstch needs Boost headers)
  libgtest-dev libgmock-dev    # tests
  libbenchmark-dev             # benchmarks
  gnuplot-nox                  # plots of the default job
  parallel                     # GNU parallel: the sharded-sweep test drives lawrun shards with it
  clang                        # object-code tests: the generated laws compiled by clang too
  libclang-rt-14-dev           # libFuzzer and the sanitizer runtimes for clang (fuzz targets)
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
sudo=""
[[ $(id -u) -eq 0 ]] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
