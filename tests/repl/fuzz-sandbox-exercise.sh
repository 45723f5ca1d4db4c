#!/bin/sh
# The fuzz sandbox (src/cli/cmd-sandbox.c) runs an exercise's header
# directives, so that the exercise target (fuzz/fuzz_exercise.c) loads a
# header through them, and refuses the exercise's file words: `exercise
# FILE' and `exercise plant FILE' (reads) and `exercise results FILE'; an
# exercise that ends there appends its result to no file, the default one
# included.  Through the
# script target built with gcc (BUILD/fuzz-replay/script).
build=$(dirname "$airstart")
fz=$build/fuzz-replay/script
[ -x "$fz" ] || { echo "no $fz: make test builds it"; exit 1; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-fzex.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
fail=0
no() { echo "$*"; fail=1; }

printf 'exercise title T\nexercise begin\n' >ex.air
cat >in.air <<'AIR'
exercise ex.air
exercise ./ex.air
exercise results r.csv
exercise plant plants
exercise title Sandboxed header
exercise objective keep the receiver above 12 bar
exercise limit bottle >= 12 bar weight 4
exercise time-limit 1 min
exercise begin
exercise end
AIR
FUZZ_SHOW=1 "$fz" in.air >out 2>&1 </dev/null || no "the target failed: $(tail -n 5 out)"
for c in "exercise ex.air" "exercise ./ex.air" "exercise results" "exercise plant"; do
	grep -q "$c: not run in the fuzz sandbox" out || no "'$c' was not refused"
done
grep -q 'exercise begins: Sandboxed header' out || no "the header did not run: $(head -n 5 out)"
grep -q 'exercise ended (exercise end)' out || no "the exercise did not end: $(tail -n 5 out)"
for f in r.csv airstart-results.csv; do
	[ -e "$f" ] && no "$f was written"
done
exit $fail
