# lib.sh - what the REPL tests share: a private tmux server, a temporary
# HOME, and waiting for text on the screen by polling (never fixed sleeps).
# Sourced by each test with $airstart set; a test exits 0 (pass), 77
# (skipped) or 1 (failed, with the screen shown).

command -v tmux >/dev/null 2>&1 || { echo "tmux not installed"; exit 77; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-repl.XXXXXX") || exit 1
sock=$tmp/tmux.sock
trap 'tmux -S "$sock" kill-server 2>/dev/null; rm -rf "$tmp"' EXIT INT TERM

# start_repl [ARGS]: airstart at a 100x30 terminal, HOME and state in $tmp
start_repl() {
	tmux -S "$sock" kill-session -t t 2>/dev/null
	tmux -S "$sock" new-session -d -s t -x 100 -y 30 \
		"env HOME=$tmp XDG_STATE_HOME=${XDG_STATE:-$tmp/state} LANG=C.UTF-8 TERM=xterm $airstart $*; sleep 30"
}

keys() { tmux -S "$sock" send-keys -t t "$@"; }
screen() { tmux -S "$sock" capture-pane -p -t t; }

# wait_for REGEX [SECONDS]: poll the screen until a line matches
wait_for() {
	n=0
	lim=$(( ${2:-10} * 20 ))
	while [ $n -lt $lim ]; do
		screen | grep -Eq -- "$1" && return 0
		sleep 0.05
		n=$((n + 1))
	done
	echo "timed out waiting for: $1"
	echo "--- screen:"
	screen
	exit 1
}

fail() {
	echo "$*"
	echo "--- screen:"
	screen
	exit 1
}
