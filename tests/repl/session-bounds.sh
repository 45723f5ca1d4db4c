#!/bin/sh
# What a session keeps is bounded or compact (issue 17, "a long lesson
# stays as fast as its first start"; "the immutable model shared"):
#  - a fresh session's snapshot file is under 40 KB (158 KB when every
#    copy carried the catalogue and engine tables whole), one after a
#    start under 40 KB too (312 KB), and it still loads in a new process;
#  - live starts on one receiver as a lesson goes (start; run; stop; run;
#    refill) grow the peak resident size by the records they keep, not by
#    a copy of all of them in every backtrack point: 800 starts peak less
#    than 12 MB above 200 of them (before: about 42 MB above).
# The peaks come from GNU time; without it that part is skipped.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-bounds.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
fail=0
bad() { echo "$*"; fail=1; }

"$airstart" -q -c 'snapshot a; snapshot save a a.snap' </dev/null >o 2>e ||
	bad "fresh snapshot: $(cat e)"
sz=$(wc -c <a.snap)
[ "$sz" -lt 40960 ] || bad "a fresh session's snapshot is $sz bytes"
"$airstart" -q -c 'start; run; snapshot b; snapshot save b b.snap' \
	</dev/null >o 2>e || bad "snapshot after a start: $(cat e)"
sz=$(wc -c <b.snap)
[ "$sz" -lt 40960 ] || bad "a snapshot after one start is $sz bytes"
"$airstart" -q -c 'snapshot load b.snap; restore b; run 5 s; status; runs' \
	</dev/null >o1 2>e || bad "b.snap in a new process: $(cat e)"
"$airstart" -q -c 'start; run; run 5 s; status; runs' </dev/null >o2 2>e ||
	bad "the start without a snapshot: $(cat e)"
cmp -s o1 o2 || bad "after b.snap the session differs: $(diff o1 o2)"

if [ -x /usr/bin/time ]; then
	for k in 200 800; do
		i=0
		while [ "$i" -lt "$k" ]; do
			printf 'start\nrun\nstop\nrun\nrefill\n'
			i=$((i + 1))
		done >"l$k.air"
		# no quarantine under AddressSanitizer (see long-run.sh)
		ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}quarantine_size_mb=0" \
			/usr/bin/time -f %M -o "m$k" "$airstart" -q -f "l$k.air" \
			>/dev/null 2>e || bad "lesson of $k starts: $(cat e)"
	done
	m2=$(tail -1 m200)
	m8=$(tail -1 m800)
	[ $((m8 - m2)) -lt 12000 ] ||
		bad "800 live starts peak at $m8 kB, 200 at $m2 kB"
fi
exit $fail
