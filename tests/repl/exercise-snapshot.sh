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
# objective[6][128], then nobjectives).  A record is its tag, its length
# (8 bytes) and the value with its runs of zeros squeezed out
# (airstart/zrun.h: raw length, FNV-1a sum, then groups of literal count,
# literal, zero count); the patched value is written back whole with its
# sum made again, as a crafted file would be, so only the check of the
# value's fields can refuse it.
patch() {
	python3 - "$1" "$2" "$3" <<'PY'
import struct, sys
field, value, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
b = bytearray(open("ex.snap", "rb").read())
i = b.find(b"EXER")
assert i >= 0, "no EXER record"
(elen,) = struct.unpack_from("<Q", b, i + 4)
enc = b[i + 12: i + 12 + elen]

def varint(buf, k):
    v = shift = 0
    while True:
        c = buf[k]; k += 1
        v |= (c & 0x7f) << shift; shift += 7
        if not c & 0x80:
            return v, k

def put_varint(v):
    o = bytearray()
    while True:
        c = v & 0x7f; v >>= 7
        o.append(c | (0x80 if v else 0))
        if not v:
            return o

def fnv1a(data):
    h = 1469598103934665603
    for c in data:
        h = ((h ^ c) * 1099511628211) & 0xffffffffffffffff
    return h

(raw,) = struct.unpack_from("<Q", enc, 0)
val, k = bytearray(), 16
while k < len(enc):
    lit, k = varint(enc, k)
    val += enc[k:k + lit]; k += lit
    z, k = varint(enc, k)
    val += bytes(z)
assert len(val) == raw, "EXER record did not decode"
off = {"state": 0, "nobjectives": 12 + 256 + 128 + 6 * 128}
if field == "title":
    val[12 + 256: 12 + 256 + 128] = b"T" * 128
else:
    struct.pack_into("<i", val, off[field], value)
enc = struct.pack("<QQ", len(val), fnv1a(val)) + put_varint(len(val)) + val + put_varint(0)
b[i + 4: i + 12 + elen] = struct.pack("<Q", len(enc)) + enc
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
