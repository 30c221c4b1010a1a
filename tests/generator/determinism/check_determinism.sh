#!/usr/bin/env bash
# Generation is byte-identical whatever the environment: runs the real lawgen on one spec under
# each variation below, into a fresh folder each, and compares every file with the checked-in
# generated folder (the files of its MANIFEST, no more, no fewer).
#
#   check_determinism.sh LAWGEN SPEC GENERATED_FOLDER PRECREATE_LIBRARY
#
# Variations: the working directory and relative or absolute paths; the locale (C, C.UTF-8, and
# de_DE.UTF-8 with its decimal comma when installed); MALLOC_PERTURB_ (freed and fresh heap
# filled with a byte); ASLR off (setarch -R) as well as on; and the GiNaC symbols' serial numbers,
# shifted by creating symbols before lawgen's (PRECREATE_LIBRARY preloaded, see
# precreate_symbols.cpp): GiNaC orders terms by a hash of the serial and of an address, so a
# shift, or ASLR, changes its term order, which lawgen must not print.
set -euo pipefail

if [[ $# -ne 4 ]]; then
  echo "usage: $0 LAWGEN SPEC GENERATED_FOLDER PRECREATE_LIBRARY" >&2
  exit 2
fi
lawgen=$(realpath "$1") spec=$(realpath "$2") folder=$(realpath "$3") precreate=$(realpath "$4")

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# The files a generation writes: the checked-in MANIFEST's list, and the MANIFEST itself.
expected_files=$( (echo MANIFEST; grep -v '^#' "$folder/MANIFEST") | sort)

failures=0 runs=0
fail() {
  echo "FAIL [$1]: $2"
  failures=$((failures + 1))
}

# variant LABEL CWD SPEC_ARG OUT_ARG OUT_DIR [COMMAND PREFIX...]: one generation, compared.
variant() {
  local label=$1 cwd=$2 spec_arg=$3 out_arg=$4 out=$5
  shift 5
  runs=$((runs + 1))
  local failures_before=$failures
  if ! (cd "$cwd" && "$@" "$lawgen" generate "$spec_arg" --out "$out_arg") >"$tmp/log" 2>&1; then
    fail "$label" "lawgen failed: $(tail -3 "$tmp/log")"
    return
  fi
  local actual
  actual=$(cd "$out" && find . -type f | sed 's|^\./||' | sort)
  if [[ "$actual" != "$expected_files" ]]; then
    fail "$label" "other files than the MANIFEST's: $(diff <(echo "$expected_files") <(echo "$actual") | grep '^[<>]' | tr '\n' ' ')"
  fi
  local f
  while read -r f; do
    if [[ -f "$out/$f" ]] && ! cmp -s "$folder/$f" "$out/$f"; then
      fail "$label" "$f differs from the checked-in one:"
      diff -u "$folder/$f" "$out/$f" | head -20 || true
    fi
  done <<<"$expected_files"
  ((failures > failures_before)) || echo "ok   [$label]"
}

fresh() {  # a new empty output folder
  local d
  d=$(mktemp -d "$tmp/out.XXXXXX")
  echo "$d"
}

spec_dir=$(dirname "$spec")
work=$tmp/work
mkdir -p "$work"

out=$(fresh)
variant "cwd /, absolute paths" / "$spec" "$out" "$out"
out=$(fresh)
variant "cwd the spec's folder, relative spec and output paths" "$spec_dir" "$(basename "$spec")" \
  "$(realpath --relative-to="$spec_dir" "$out")" "$out"
out=$(fresh)
variant "cwd an empty folder, output path relative" "$work" "$spec" "../$(basename "$out")" "$out"

available_locales=$(locale -a 2>/dev/null | tr 'A-Z' 'a-z' | sed 's/utf-8/utf8/')
for loc in C C.UTF-8 de_DE.UTF-8; do
  normalized=$(echo "$loc" | tr 'A-Z' 'a-z' | sed 's/utf-8/utf8/')
  if [[ $loc != C ]] && ! grep -qx "$normalized" <<<"$available_locales"; then
    echo "note [LC_ALL=$loc]: locale not installed, not tested"
    continue
  fi
  out=$(fresh)
  variant "LC_ALL=$loc" "$work" "$spec" "$out" "$out" env LC_ALL="$loc" LANG="$loc"
done

for byte in 165 90; do
  out=$(fresh)
  variant "MALLOC_PERTURB_=$byte" "$work" "$spec" "$out" "$out" env MALLOC_PERTURB_=$byte
done

aslr=(env)
if setarch "$(uname -m)" -R true 2>/dev/null; then
  aslr=(setarch "$(uname -m)" -R)
  out=$(fresh)
  variant "ASLR off (setarch -R)" "$work" "$spec" "$out" "$out" "${aslr[@]}"
else
  echo "note [ASLR off]: setarch -R is not permitted here, not tested"
fi
echo "note: ASLR is $( [[ $(cat /proc/sys/kernel/randomize_va_space 2>/dev/null || echo 0) != 0 ]] && echo on || echo off) for the other runs"

# The preloaded library says on stderr how many symbols it made; without that line the variant
# would pass without having shifted anything.
precreated() {  # LABEL COUNT NAMES
  local label=$1 count=$2 names=$3
  out=$(fresh)
  variant "$label" "$work" "$spec" "$out" "$out" "${aslr[@]}" env LD_PRELOAD="$precreate" \
    ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0" \
    LAWGEN_TEST_PRECREATE_COUNT="$count" LAWGEN_TEST_PRECREATE_SYMBOLS="$names"
  grep -q "precreate_symbols: .* GiNaC symbols created" "$tmp/log" || fail "$label" "the preloaded library did not run"
}
precreated "1 GiNaC symbol created first" 1 ""
precreated "997 GiNaC symbols created first" 997 ""
precreated "the PVTOL's names created first, in reverse order" 0 "omega theta vy y vx x eps g J m"

if ((failures > 0)); then
  echo "$failures failure(s) in $runs generations of $spec"
  exit 1
fi
echo "OK: $runs generations of $spec byte-identical to $folder"
