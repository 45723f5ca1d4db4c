#!/bin/sh
# bench-lesson.sh - `make bench' part for a long lesson: live starts on one
# receiver as an instructor runs them (start; run; stop; run; refill),
# 300 and then 1200 of them through the command layer, with the session's
# keeping (start records, backtrack points, event log, plot samples) on as
# it is by default.  Prints the wall time per start of each, their ratio
# (a lesson that stays as fast as its first start: 1200 take 4x the time
# of 300) and the peak resident memory.
# Usage: sh tools/bench-lesson.sh BUILD/airstart
airstart=$1
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-lesson.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
gnutime=/usr/bin/time
[ -x "$gnutime" ] || gnutime=

lesson() {   # N: seconds and peak KB ("-" without GNU time) on stdout
	i=0
	while [ "$i" -lt "$1" ]; do
		printf 'start\nrun\nstop\nrun\nrefill\n'
		i=$((i + 1))
	done >"$tmp/l$1.air"
	if [ -n "$gnutime" ]; then
		"$gnutime" -f '%e %M' -o "$tmp/t$1" "$airstart" -q -f "$tmp/l$1.air" \
			>/dev/null 2>&1 || { echo "lesson $1: airstart failed" >&2; exit 1; }
		cat "$tmp/t$1"
	else
		t0=$(date +%s.%N)
		"$airstart" -q -f "$tmp/l$1.air" >/dev/null 2>&1 || exit 1
		echo "$(echo "$(date +%s.%N) - $t0" | bc) -"
	fi
}

read -r s3 m3 <<EOT
$(lesson 300)
EOT
read -r s12 m12 <<EOT
$(lesson 1200)
EOT
echo "lesson: live starts on one receiver (start; run; stop; run; refill)"
awk -v a="$s3" -v b="$s12" -v m3="$m3" -v m12="$m12" 'BEGIN {
	printf "  300 starts: %.2f s, %.2f ms a start, peak %s KB\n", a, a / 300 * 1e3, m3
	printf "  1200 starts: %.2f s, %.2f ms a start, peak %s KB\n", b, b / 1200 * 1e3, m12
	printf "  1200 against 300: %.2fx the time (flat: 4x; limit 5x)\n", b / a
}'
