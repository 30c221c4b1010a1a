#!/usr/bin/env bash
# The C99 generation is branch-free in machine code too (object_code/check_branch_free.sh does
# the same for the C++ templates): every function of the headers in DIR, given external linkage
# (LAWGEN_GENERATED_C_API empty), compiled by CC at -O0, -O2 and -O3 with -fno-math-errno (the
# documented flag: without it an inlined sqrt is guarded by a jump that sets errno), disassembled;
# any conditional jump (jcc, loop*, j*cxz) inside a function fails. Calls into libm are not
# branches. Exit 77 (skipped) on a machine that is not x86-64.
#
#   check_c99_branch_free.sh CC DIR
set -euo pipefail

if [[ $# -ne 2 ]]; then
  echo "usage: $0 CC DIR" >&2
  exit 2
fi
cc=$1 dir=$2
if [[ "$(uname -m)" != x86_64 ]]; then
  echo "SKIP: the jump mnemonics checked are x86-64's; this machine is $(uname -m)"
  exit 77
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

mapfile -t headers < <(cd "$dir" && find . -name '*.h' | sort)
{
  echo '#define LAWGEN_GENERATED_C_API'
  printf '#include "%s"\n' "${headers[@]}"
} >"$tmp/all.c"
# Every function the headers define: the expected symbols (one missing would pass unchecked).
cat "${headers[@]/#/$dir/}" | sed -n 's/^LAWGEN_GENERATED_C_API void \([A-Za-z0-9_]*\)(.*/\1/p' | sort >"$tmp/expected"

failures=0
for level in O0 O2 O3; do
  "$cc" -std=c99 "-$level" -fno-math-errno -c -I"$dir" "$tmp/all.c" -o "$tmp/all.o"
  objdump -d --no-show-raw-insn "$tmp/all.o" | awk '
    function flush() { if (fn != "") print fn, jumps, list; }
    /^[0-9a-f]+ <.*>:$/ { flush(); fn = ""; jumps = 0; list = ""
      if (match($0, /<lawgen_generated_[A-Za-z0-9_]+>/)) fn = substr($0, RSTART + 1, RLENGTH - 2); next }
    fn != "" && /^ +[0-9a-f]+:\t/ {
      split($0, field, "\t"); n = split(field[2], word, " "); m = word[1]
      if (m ~ /^(rep|repz|repe|repnz|repne|bnd|notrack|lock|ds|cs|data16|addr32)$/ && n > 1) m = word[2]
      if ((m ~ /^j/ && m !~ /^jmp/) || m ~ /^loop/) { jumps++; list = list " " m } }
    END { flush() }' >"$tmp/summary"
  if ! cmp -s "$tmp/expected" <(cut -d' ' -f1 "$tmp/summary" | sort); then
    echo "FAIL $cc -$level: the object code's functions are not the headers': $(diff "$tmp/expected" <(cut -d' ' -f1 "$tmp/summary" | sort) | grep '^[<>]' | head -5 | tr '\n' ' ')"
    failures=$((failures + 1))
  fi
  while read -r fn jumps list; do
    if ((jumps > 0)); then
      echo "FAIL $cc -$level: $fn has $jumps conditional jump(s):$list"
      failures=$((failures + 1))
    fi
  done <"$tmp/summary"
  echo "checked $cc -$level -fno-math-errno: $(wc -l <"$tmp/summary") functions"
done
if ((failures > 0)); then exit 1; fi
echo "OK: no conditional jump in any C99 function of $dir"
