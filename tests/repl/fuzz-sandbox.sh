#!/bin/sh
# The fuzz targets' sandbox (src/cli/cmd-sandbox.c) through the script
# target built with gcc (BUILD/fuzz-replay/script): the commands that write
# files refuse and write nothing, the ones that read files, wait or run
# many starts refuse, and the starts stop once the session's simulated
# time (15 s) or its simulations (six) are spent.
build=$(dirname "$airstart")
fz=$build/fuzz-replay/script
[ -x "$fz" ] || { echo "no $fz: make test builds it"; exit 1; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-fzsb.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
fail=0
no() { echo "$*"; fail=1; }

cat >in.air <<'AIR'
save out.ini
trace t.csv
record j.txt
debrief d.txt
snapshot save a s.snap
plot speed --svg p.svg
load /dev/stdin
source -
watch
share sock
campaign
air
set sequence.time_limit 3600
set starter.catalogue /dev/zero
start
run
run 3600
status
AIR
FUZZ_SHOW=1 "$fz" in.air >out 2>&1 </dev/null || no "the target failed: $(tail -n 5 out)"
for f in out.ini t.csv j.txt d.txt s.snap p.svg sock; do
	[ -e "$f" ] && no "$f was written"
done
for c in save "trace t.csv" record debrief "snapshot save" "plot --svg" \
	load source watch share campaign air "set sequence.time_limit" \
	"set starter.catalogue"; do
	grep -qF "$c: not run in the fuzz sandbox" out ||
		no "'$c' was not refused: $(cat out)"
done
# the start ran (its first event), then stood at the budget's end
grep -q 'breakaway' out || no "the start did not run: $(cat out)"
t=$(sed -n 's/^t *\([0-9.]*\) s .*/\1/p' out | tail -n 1)
[ -n "$t" ] || no "no status line: $(cat out)"
[ -n "$t" ] && awk -v t="$t" 'BEGIN { exit !(t > 0 && t <= 15.1) }' ||
	no "the session ran to $t s, past its 15 s"

# six simulations, then no more
printf 'start\nstop\n%.0s' 1 2 3 4 5 6 7 >seven.air
FUZZ_SHOW=1 "$fz" seven.air >out 2>&1 </dev/null || no "the target failed on seven starts"
grep -q "the fuzz sandbox's simulations are spent" out ||
	no "a seventh simulation was made: $(cat out)"
exit $fail
