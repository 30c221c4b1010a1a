#!/usr/bin/env bash
# The C99 headers of one generation (lawgen generate --lang c99) under the strictest warnings:
# each header alone (self-contained), then all of them in one translation unit (the plant and its
# laws coexist), compiled to object code at -O2 as C99 by CC and as C++17 by CXX (the headers
# promise both). Every function has a double and a float variant, so one compile checks both.
#
#   check_c99_headers.sh CC CXX DIR [LAWGEN SPEC]
#
# With LAWGEN and SPEC, DIR is first generated afresh from SPEC (a project not checked in).
set -euo pipefail

if [[ $# -ne 3 && $# -ne 5 ]]; then
  echo "usage: $0 CC CXX DIR [LAWGEN SPEC]" >&2
  exit 2
fi
cc=$1 cxx=$2 dir=$3

if [[ $# -eq 5 ]]; then
  rm -rf "$dir"
  "$4" generate --lang c99 "$5" --out "$dir" >/dev/null
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
c_flags=(-std=c99 -Wall -Wextra -Wpedantic -Werror -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion
         -Wstrict-prototypes -Wmissing-prototypes -Wundef -Wcast-qual -Wfloat-equal)
cxx_flags=(-std=c++17 -Wall -Wextra -Wpedantic -Werror -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion
           -Wundef -Wcast-qual)  # C casts are C: no -Wold-style-cast

mapfile -t headers < <(cd "$dir" && find . -name '*.h' | sort)
if [[ ${#headers[@]} -eq 0 ]]; then
  echo "FAIL: no C header in $dir" >&2
  exit 1
fi
for h in "${headers[@]}"; do
  printf '#include "%s"\n' "$h" >"$tmp/one.c"
  "$cc" "${c_flags[@]}" -fsyntax-only -I"$dir" "$tmp/one.c" || { echo "FAIL: $h alone" >&2; exit 1; }
done
printf '#include "%s"\n' "${headers[@]}" >"$tmp/all.c"
"$cc" "${c_flags[@]}" -O2 -c -I"$dir" "$tmp/all.c" -o "$tmp/all_c.o"
"$cxx" -x c++ "${cxx_flags[@]}" -O2 -c -I"$dir" "$tmp/all.c" -o "$tmp/all_cxx.o"
echo "OK: ${#headers[@]} header(s) of $dir with $cc and $cxx"
