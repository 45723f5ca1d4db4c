#!/bin/sh
# `watch' without a terminal presses start and prints a status line per
# simulated second to the outcome, also when a fault was injected before
# any start (inject leaves an engine at rest that was never started, which
# watch used to watch standing still for an hour).  Needs no terminal.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-watch.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
bad=0

for pre in 'inject misfire all' 'inject friction all 1.5' 'echo no fault'; do
	"$airstart" -q -c "$pre; watch" </dev/null >"$tmp/out" 2>"$tmp/err"
	rc=$?
	# status lines at 0, 1, 2 ... s, then the outcome's (a fraction), then
	# the outcome: the whole seconds number floor(t_end) + 1 and the last
	# status line is at t_end (the outcome line reads "outcome WORD: why")
	awk -v pre="$pre" '
		/^t / { n++; t = $2; if (n == 1 && $NF == "READY") r = 1 }
		/^outcome / { o = $2 }
		END {
			if (r) { print pre ": the first line is READY"; exit 1 }
			if (o != "success:" && o != "failure:") {
				print pre ": no outcome line"; exit 1 }
			if (t > 120) { print pre ": ran to t = " t " s"; exit 1 }
			w = int(t) + 1 + (t > int(t) + 1e-9)
			if (n != w) {
				print pre ": " n " status lines to t = " t " s, want " w
				exit 1
			}
		}' "$tmp/out" || bad=1
	[ "$rc" = 0 ] || { echo "$pre: exit $rc"; bad=1; }
	[ -s "$tmp/err" ] && { echo "$pre: stderr:"; cat "$tmp/err"; bad=1; }
done
exit $bad
