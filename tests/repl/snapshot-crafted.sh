#!/bin/sh
# A snapshot file changed on purpose, its record's checksum made good
# again (as a crafted file would be), is refused by `snapshot load' and by
# `replay' of a journal whose session file it is, with the file's name,
# the record and what is wrong; never a crash.  The records patched are
# META (snap_meta: t, starts, state, events shown, campaigns) and the
# simulation's image (its time, at its place in as_sim on this ABI, checked
# against the META record's copy).  Needs python3, no terminal.
command -v python3 >/dev/null 2>&1 || { echo "python3 not installed"; exit 77; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-snapcraft.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
fail=0
bad() { echo "$*"; fail=1; }

"$airstart" -q -c "start; run 1 s; record j.txt; run 1 s; record off
snapshot a; snapshot save a a.snap" </dev/null >/dev/null 2>e0 ||
	{ echo "the session: $(cat e0)"; exit 1; }

# patch FILE TAG WHAT VALUE: one field of record TAG rewritten, its zero-run
# block (airstart/zrun.h: raw length, FNV-1a sum, then groups of literal
# count, literal, zero count) decoded, changed and encoded again whole
patch() {
	python3 - "$@" <<'PY'
import struct, sys
path, tag, what, value = sys.argv[1], sys.argv[2].encode(), sys.argv[3], sys.argv[4]
b = bytearray(open(path, "rb").read())
i = b.find(tag)
assert i >= 0, "no record " + tag.decode()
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

def fnv1a(data, h=1469598103934665603):
    for c in data:
        h = ((h ^ c) * 1099511628211) & 0xffffffffffffffff
    return h

raw, k = bytearray(), 16
while k < len(enc):
    n, k = varint(enc, k); raw += enc[k:k + n]; k += n
    z, k = varint(enc, k); raw += bytes(z)
if what == "state":
    struct.pack_into("<i", raw, 12, int(value))
elif what == "shown":
    struct.pack_into("<i", raw, 16, int(value))
elif what == "runtext":
    # the first start record's scenario name (after its number), unended
    raw[4:68] = b"x" * 64
elif what == "time":
    # the image's time: the first double after its header that is the
    # META record's time (the simulation's clock when saved)
    m = b.find(b"META"); (ml,) = struct.unpack_from("<Q", b, m + 4)
    menc = b[m + 12: m + 12 + ml]; mraw, q = bytearray(), 16
    while q < len(menc):
        n, q = varint(menc, q); mraw += menc[q:q + n]; q += n
        z, q = varint(menc, q); mraw += bytes(z)
    # as_sim: the model pointer, as_params (1440 bytes on this ABI), the
    # scenario's name (64), the state's size (an int, padded), the time
    at = 80 + 8 + 1440 + 64 + 8
    assert raw[at:at + 8] == mraw[0:8], "no time where the image keeps it"
    raw[at:at + 8] = struct.pack("<d", float(value))
    # the image header's own sum: everything after its 80 bytes
    struct.pack_into("<Q", raw, 72, fnv1a(raw[80:]))
out = bytearray(struct.pack("<QQ", len(raw), fnv1a(raw)))
out += put_varint(len(raw)) + raw + put_varint(0)
b[i + 4:i + 12 + elen] = struct.pack("<Q", len(out)) + out
open(path, "wb").write(b)
PY
}

check() {   # FILE EXPECT: snapshot load refuses FILE with EXPECT
	"$airstart" -q -k -c "snapshot load $1 z; restore z; faults; run 1 s" \
		</dev/null >/dev/null 2>e; rc=$?
	[ $rc -le 2 ] || bad "$1: exit $rc (a crash?): $(tail -n 2 e)"
	grep -q "snapshot load: $1: $2" e || bad "$1: not refused with '$2': $(cat e)"
}

cp a.snap st.snap && patch st.snap META state 99 &&
	check st.snap 'record META: sequence state 99 (allowed 0 .. 7)'
cp a.snap sh.snap && patch sh.snap META shown -5 &&
	check sh.snap 'record META: -5 events shown (allowed 0 .. '
"$airstart" -q -c "start; run; snapshot b; snapshot save b b.snap" </dev/null \
	>/dev/null 2>e0 || bad "the session with a start recorded: $(cat e0)"
cp b.snap rt.snap && patch rt.snap RUNR runtext x &&
	check rt.snap 'record RUNR: start 1: a text runs past its buffer'
cp a.snap tn.snap && patch tn.snap SIMU time nan &&
	check tn.snap 'record SIMU: the simulation image: time (s) is nan (allowed '

# replay reads the journal's session file through the same reader
cp j.txt.snap good.snap
patch j.txt.snap META shown -5
"$airstart" -q -k -c 'replay j.txt' </dev/null >/dev/null 2>e; rc=$?
[ $rc -le 2 ] || bad "replay: exit $rc (a crash?): $(tail -n 2 e)"
grep -q 'replay: j.txt:[0-9]*: the recorded session: j.txt.snap: record META: -5 events shown' e ||
	bad "replay: the crafted session file not refused: $(cat e)"
cp good.snap j.txt.snap
"$airstart" -q -c 'replay j.txt' </dev/null >o 2>e || bad "replay of the file as written: $(cat e)"
exit $fail
