#!/usr/bin/env bash
# The longest production files and functions (app/, synth/, tts_bridge/, ui/), longest first:
# the house's rooms are kept under 600 lines and its functions under 80.
#   tools/longest.sh [N]     (N lines of each list, default 10; exit 1 when a limit is passed)
# Functions are measured by Universal Ctags (lambdas count as the function they stand in).
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-10}
maxFile=600
maxFunction=80
mapfile -t files < <(git ls-files app synth tts_bridge ui | grep -E '\.(cpp|hpp|h)$')
echo "files (lines):"
wc -l "${files[@]}" | grep -v ' total$' | sort -rn | head -n "$n"
echo "functions (lines, file:line, name):"
ctags -x --_xformat='%{end} %n %N %F' --kinds-c++=f --fields=+e "${files[@]}" |
    awk '$1 ~ /^[0-9]+$/ { print $1 - $2 + 1, $4 ":" $2, $3 }' | sort -rn >"${TMPDIR:-/tmp}/longest.$$"
head -n "$n" "${TMPDIR:-/tmp}/longest.$$"
longFiles=$(wc -l "${files[@]}" | grep -v ' total$' | awk -v m=$maxFile '$1 > m' | wc -l)
longFunctions=$(awk -v m=$maxFunction '$1 > m' "${TMPDIR:-/tmp}/longest.$$" | wc -l)
rm -f "${TMPDIR:-/tmp}/longest.$$"
echo "over the limits: $longFiles files > $maxFile lines, $longFunctions functions > $maxFunction lines"
((longFiles == 0 && longFunctions == 0))
