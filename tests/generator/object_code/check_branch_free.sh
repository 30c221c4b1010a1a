#!/usr/bin/env bash
# Checks that the generated code is branch-free in machine code, not only in its source: compiles
# every generated function (instantiate_generated.cpp: plant rhs, law eval, monitors, ctrl_init,
# design maps) with one compiler for one Scalar at -O0, -O2 and -O3, disassembles the object code
# and fails on any conditional jump (jcc, loop*, j*cxz) inside a function of lawgen_generated.
#
#   check_branch_free.sh CXX GENERATED_DIR SCALAR INSTANTIATE_CPP
#
# Two builds per level (see generator/emit/cxx_printer.hpp):
#   -fno-math-errno   the documented flags for branch-free object code: no jump at all;
#   default flags     only the errno guard of an inlined sqrt may jump: at most one conditional
#                     jump per sqrt instruction of the function (GCC and clang emit exactly that).
# Calls (into libm, or to libstdc++'s float wrappers at -O0) are not branches of the law.
# Exit 77 (skipped) on a machine that is not x86-64, whose mnemonics this script knows.
set -euo pipefail

if [[ $# -ne 4 ]]; then
  echo "usage: $0 CXX GENERATED_DIR SCALAR INSTANTIATE_CPP" >&2
  exit 2
fi
cxx=$1 dir=$2 scalar=$3 source=$4

if [[ "$(uname -m)" != x86_64 ]]; then
  echo "SKIP: the jump mnemonics checked are x86-64's; this machine is $(uname -m)"
  exit 77
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Every function the registry promises, as namespace::function (the expected symbols: a function
# missing from the object code would otherwise pass unchecked).
registry_names() {  # macro
  sed -n "s/^#define $1(X) //p" "$dir/registry.hpp" | grep -o 'X([A-Za-z0-9_]*)' | sed 's/^X(//; s/)$//'
}
{
  for ns in $(registry_names LAWGEN_GENERATED_PLANTS); do echo "$ns::rhs"; done
  for ns in $(registry_names LAWGEN_GENERATED_LAWS); do printf '%s\n' "$ns::eval" "$ns::monitors" "$ns::ctrl_init"; done
  for ns in $(registry_names LAWGEN_GENERATED_DESIGN_MAPS); do
    printf '%s\n' "$ns::design_state_from_plant" "$ns::plant_state_from_design"
  done
} | sort >"$tmp/expected"
if [[ ! -s "$tmp/expected" ]]; then
  echo "FAIL: no plant or law found in $dir/registry.hpp" >&2
  exit 1
fi

# Per function of lawgen_generated: "ns::function jumps sqrts mnemonic@offset...".
summarize() {
  awk '
    function flush() { if (fn != "") print fn, jumps, sqrts, list; }
    /^[0-9a-f]+ <.*>:$/ {
      flush(); fn = ""; jumps = 0; sqrts = 0; list = ""
      if (match($0, /lawgen_generated::[A-Za-z0-9_]+::[A-Za-z0-9_]+</)) fn = substr($0, RSTART + 18, RLENGTH - 19)
      next
    }
    fn != "" && /^ +[0-9a-f]+:\t/ {
      split($0, field, "\t"); n = split(field[2], word, " "); m = word[1]
      if (m ~ /^(rep|repz|repe|repnz|repne|bnd|notrack|lock|ds|cs|data16|addr32)$/ && n > 1) m = word[2]
      if ((m ~ /^j/ && m !~ /^jmp/) || m ~ /^loop/) { jumps++; off = field[1]; gsub(/[ :]/, "", off); list = list " " m "@0x" off }
      if (m ~ /^v?sqrts[sd]$/) sqrts++
    }
    END { flush() }'
}

failures=0
for level in O0 O2 O3; do
  for mode in strict default; do
    flags=()
    [[ $mode == strict ]] && flags=(-fno-math-errno)
    what="$cxx -$level ${flags[*]:-(default flags)} Scalar=$scalar"
    "$cxx" -std=c++17 "-$level" "${flags[@]}" -c -DLAWGEN_TEST_SCALAR="$scalar" -I"$dir" "$source" -o "$tmp/law.o"
    objdump -d -C --no-show-raw-insn "$tmp/law.o" | summarize >"$tmp/summary"
    cut -d' ' -f1 "$tmp/summary" | sort -u >"$tmp/found"
    if ! missing=$(comm -23 "$tmp/expected" "$tmp/found") || [[ -n "$missing" ]]; then
      echo "FAIL $what: not in the object code: $(echo $missing)"
      failures=$((failures + 1))
    fi
    while read -r fn jumps sqrts list; do
      allowed=0
      [[ $mode == default ]] && allowed=$sqrts
      if ((jumps > allowed)); then
        echo "FAIL $what: $fn has $jumps conditional jump(s) (allowed $allowed):$list"
        failures=$((failures + 1))
      fi
    done <"$tmp/summary"
    echo "checked $what: $(wc -l <"$tmp/summary") functions"
  done
done
if ((failures > 0)); then
  echo "$failures failure(s): generated code in $dir is not branch-free in machine code"
  exit 1
fi
echo "OK: no conditional jump in any generated function of $dir"
