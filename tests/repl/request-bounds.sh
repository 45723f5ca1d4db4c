#!/bin/sh
# Requests that end: a script that sources itself three times stops its
# whole chain at the depth limit, -k or not (it ran 3^16 times, 825,000
# error lines); `size --tol' is bounded from below (1e-15 never narrowed);
# a `run' that waits for rest with no friction ends at the documented
# 3600 s of one request, not at the step limit days of simulated time on.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-bounds.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
fail=0
no() { echo "$*"; fail=1; }

printf 'source self.air\nsource self.air\nsource self.air\necho TAIL\n' >self.air
timeout 20 "$airstart" -q -k -f self.air >out 2>err
rc=$?
[ $rc -eq 2 ] || no "self-sourcing script under -k: exit $rc, expected 2"
n=$(grep -c 'nested more than 16 deep' err)
[ "$n" -eq 1 ] || no "self-sourcing script under -k: $n depth errors, expected 1"
grep -q TAIL out && no "the chain went on after the depth error"
# the session that sourced the chain goes on (-k)
timeout 20 "$airstart" -q -k -c 'source self.air; echo NEXT' >out 2>err
grep -q '^NEXT$' out || no "-c after a too-deep chain: the session did not go on"

timeout 20 "$airstart" -q -c 'size 2 --tol 1e-15' >out 2>err
rc=$?
[ $rc -eq 2 ] || no "size 2 --tol 1e-15: exit $rc, expected a refusal (2)"
grep -q 'size: --tol 1e-15 l: .*0.001 l at the finest' err ||
	no "size --tol 1e-15: no bound said: $(head -c 160 err)"
timeout 20 "$airstart" -q -c 'help size' | grep -q 'at least 0.001 l' ||
	no "help size does not give the --tol bound"

timeout 20 "$airstart" -q -c 'set friction.scale 0; start; run 2 s; stop; run' \
	>out 2>err
rc=$?
[ $rc -eq 2 ] || no "zero friction, stop; run: exit $rc, expected 2"
grep -q 'within 3600 s, the most one request covers' err ||
	no "zero friction, stop; run: $(head -c 160 err)"
grep -q 'step limit' err && no "zero friction run ended at the step limit"
exit $fail
