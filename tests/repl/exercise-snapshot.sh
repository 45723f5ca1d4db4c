#!/bin/sh
# exercise-snapshot.sh - an exercise's record read back from a snapshot
# file is checked before use: a crafted count of objectives, faults,
# limits, blow-throughs or remarks, a current blow-through past the kept
# ones and an unterminated title are each refused with the file's name
# and the EXER record, where the count once read past its table.  The
# file's layout is found from the record's tag, the field by its offset
# in the value (the same build wrote it).  Needs python3, no terminal.
command -v python3 >/dev/null 2>&1 || { echo "python3 not installed"; exit 77; }
top=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-exsnap.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
fail=0
bad() { echo "$*"; fail=1; }

"$airstart" -q -c "exercise results off; exercise $top/scenarios/exercises/failed-ignition.air
ack all; purge; run; remark fine; snapshot a; snapshot save a ex.snap" \
	</dev/null >/dev/null 2>e0 || { echo "the session: $(cat e0)"; exit 1; }
"$airstart" -q -c "snapshot load ex.snap z; restore z; remark; exercise" \
	</dev/null >o1 2>e1 || bad "the file as written: $(cat e1)"
grep -q '^remark 1 at .*: fine$' o1 || bad "the remark was not read back: $(cat o1)"

# patch FIELD VALUE OUT: the int at the field's offset in the EXER record
# (offsets of a cmd_exercise on this ABI: 3 ints, file[256], title[128],
# objective[6][128], then nobjectives)
patch() {
	python3 - "$1" "$2" "$3" <<'PY'
import struct, sys
field, value, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
b = bytearray(open("ex.snap", "rb").read())
i = b.find(b"EXER")
assert i >= 0, "no EXER record"
base = i + 12
off = {"state": 0, "nobjectives": 12 + 256 + 128 + 6 * 128}
if field == "title":
    b[base + 12 + 256: base + 12 + 256 + 128] = b"T" * 128
else:
    struct.pack_into("<i", b, base + off[field], value)
open(out, "wb").write(b)
PY
}
for c in "nobjectives 1000000" "nobjectives -1" "state 7" "title 0"; do
	set -- $c
	patch "$1" "$2" x.snap || { bad "cannot patch $1"; continue; }
	"$airstart" -q -c "snapshot load x.snap z; restore z; exercise" \
		</dev/null >o2 2>e2
	st=$?
	[ $st = 2 ] && grep -q "x.snap.*record EXER: " e2 ||
		bad "$1 $2: exit $st: $(head -c 300 e2)"
done
exit $fail
