#!/bin/sh
# `record' on a full disk: the write that fails ends the session's
# status with 2 (a script stops there unless -k), and the journal is cut
# back to its last whole command, so it ends in a newline and `replay'
# plays it through without a difference.  Needs a small tmpfs (root);
# skipped (77) otherwise.
[ "$(id -u)" = 0 ] || { echo "not root: no tmpfs to fill"; exit 77; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-jfull.XXXXXX") || exit 1
mkdir "$tmp/full" || exit 1
mount -t tmpfs -o size=64k tmpfs "$tmp/full" 2>/dev/null ||
	{ rm -rf "$tmp"; echo "cannot mount a tmpfs"; exit 77; }
trap 'umount "$tmp/full" 2>/dev/null; rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
fail=0
no() { echo "$*"; fail=1; }

{ echo "record full/j.txt"
  for _ in $(seq 300); do printf 'start\nrun\nstop\nrun\nrefill\n'; done
  echo "echo NOT-REACHED"; } >fill.air
for k in "" -k; do
	rm -f full/j.txt full/j.txt.snap
	timeout 120 "$airstart" -q $k -f fill.air >out 2>err
	rc=$?
	[ $rc -eq 2 ] || no "record $k on a full disk: exit $rc, expected 2"
	grep -q 'a journal line could not be written (No space left' err ||
		no "record $k on a full disk: no message: $(head -c 160 err)"
	[ "$(tail -c 1 full/j.txt | od -An -c | tr -d ' ')" = '\n' ] ||
		no "record $k on a full disk: the journal ends mid-line"
	[ "$(tail -n 1 full/j.txt | cut -f 1)" = status ] ||
		no "record $k on a full disk: the journal ends inside a command"
	[ -z "$k" ] && grep -q NOT-REACHED out &&
		no "record on a full disk: the script went on"
	[ "$k" = -k ] && ! grep -q NOT-REACHED out &&
		no "record -k on a full disk: the script stopped"
	# what was kept replays cleanly (on a disk with room)
	mkdir -p room/full
	cp full/j.txt full/j.txt.snap room/full/ || no "no journal kept"
	(cd room && timeout 120 "$airstart" -q -c 'replay full/j.txt') \
		>out 2>err
	rc=$?
	[ $rc -eq 0 ] || no "replay of the cut journal: exit $rc: $(head -c 200 err)"
	rm -rf room
done
exit $fail
