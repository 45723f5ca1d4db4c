#!/bin/sh
# The README's first session is the program's real output: its commands
# are typed at the real prompt in tmux and the screen must read as the
# README does, prompt for prompt and line for line ("..." in the README
# stands for lines left out).  Run from tests/run.sh with $airstart set.
. "$(dirname "$0")/lib.sh"
readme=$(dirname "$0")/../../README.md

# the first indented block under "## A first session", without its indent
awk '/^## A first session/ { on = 1; next }
     on && /^    / { print substr($0, 5); got = 1; next }
     on && got { exit }' "$readme" >"$tmp/want.all"
sed -n '1p' "$tmp/want.all" | grep -q '^\$ airstart$' ||
	fail "README: the first session does not begin with '\$ airstart'"
sed '1d' "$tmp/want.all" >"$tmp/want"
sed -n 's/^[^ ]* [^ ]* [A-Z][A-Z ]* [0-9.]*s> \(.*\)$/\1/p' "$tmp/want" \
	>"$tmp/commands"
[ -s "$tmp/commands" ] || fail "README: no commands in the first session"

old=t$session
session=$((session + 1))
tmux -S "$sock" new-session -d -s "t$session" -x 200 -y 60 \
	"env HOME=$tmp XDG_STATE_HOME=$tmp/state LANG=C.UTF-8 TERM=xterm $airstart; sleep 30"
wait_for 'READY 0\.0s> *$'
n=0
while IFS= read -r cmd; do
	n=$((n + 1))
	keys -l "$cmd"
	keys Enter
	# the next prompt: one more prompt line than before
	k=0
	until [ "$(screen | grep -cE '[0-9]s>( |$)')" -gt "$n" ]; do
		k=$((k + 1))
		[ $k -gt 200 ] && fail "no prompt after '$cmd'"
		sleep 0.05
	done
done <"$tmp/commands"
screen | sed 's/ *$//' | awk 'NF || seen { seen = 1; print }' >"$tmp/got"

# "..." in the README skips screen lines up to the next line it names; at
# the end it accepts whatever follows
awk 'NR == FNR { want[++nw] = $0; next }
     { got[++ng] = $0 }
     END {
	j = 1
	for (i = 1; i <= nw; i++) {
		if (want[i] == "...") {
			if (i == nw) exit 0
			while (j <= ng && got[j] != want[i + 1]) j++
			continue
		}
		if (j > ng || got[j] != want[i]) {
			printf "README line %d: want \"%s\"\n", i, want[i]
			printf "       screen: \"%s\"\n", j <= ng ? got[j] : "(end)"
			exit 1
		}
		j++
	}
	if (j <= ng && got[j] !~ /s>$/) {
		printf "screen goes on past the README: \"%s\"\n", got[j]
		exit 1
	}
     }' "$tmp/want" "$tmp/got" || fail "the README's first session is not what airstart prints"
exit 0
