#!/bin/sh
# bench-dash.sh - `make bench' part for the dashboard: frames per second
# while a start runs at 1x, and CPU while idle (no start) and paused, from
# the dashboard's own counters (AIRSTART_DASH_STATS) and the process's CPU
# time in /proc.  Usage: sh tools/bench-dash.sh BUILD/airstart
airstart=$1
command -v tmux >/dev/null 2>&1 || { echo "dashboard: tmux missing, skipped"; exit 0; }
sock=airstart-bench-$$
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-bench.XXXXXX") || exit 2
trap 'tmux -L $sock kill-server 2>/dev/null; rm -rf "$tmp"' EXIT
tmx() { tmux -L "$sock" -f /dev/null "$@"; }

cpu() {   # utime + stime of pid $1 in clock ticks
	awk '{ print $14 + $15 }' "/proc/$1/stat"
}

# phase NAME KEYS SECONDS: open, press KEYS, measure for SECONDS, leave
phase() {
	tmx new-session -d -s b -x 120 -y 40 \
		"env HOME=$tmp LANG=C.UTF-8 AIRSTART_DASH_STATS=$tmp/stats $airstart -q -c watch"
	sleep 1.5
	pid=$(tmx list-panes -t b -F '#{pane_pid}')
	[ -n "$2" ] && tmx send-keys -t b $2
	sleep 0.2
	c0=$(cpu "$pid")
	sleep "$3"
	c1=$(cpu "$pid")
	tmx send-keys -t b q
	while tmx has-session -t b 2>/dev/null; do sleep 0.1; done
	hz=$(getconf CLK_TCK)
	awk -v n="$1" -v c0="$c0" -v c1="$c1" -v hz="$hz" -v s="$3" '
		/^frames/ { printf "dashboard %-8s %5.1f frames/s over the session, CPU %.1f %% of one core\n",
		  n, $2 / $4, 100 * (c1 - c0) / hz / s }' "$tmp/stats"
}

phase running "s" 5
phase idle "" 4
phase paused "s p" 4
