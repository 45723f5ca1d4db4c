/*
 * fuzz_snap.c - a snapshot file (snapshot_file.c) read as `snapshot load'
 * reads it and, when it loads, restored into the sandboxed context (ctx.h)
 * and looked at and run a little: the trainee's view, the faults, the
 * score, a start and a run, with a fraction of a second of simulated time.
 *
 * The input is the file itself (it begins "airstart snapshot"), or a mode
 * byte and the file:
 *   even  the file as it is: random bytes meet the records' checksums
 *         and stop there, as a damaged file does;
 *   odd   the file as an adversary hands it over: every record decoded
 *         (its checksum and length ignored), the engine image's own sum
 *         recomputed, and the record encoded again with a good checksum
 *         by the project's encoder, so a change reaches the checks of
 *         each field (image_check.c, exercise_valid, runs_from_flat).
 * The seeds are files the real binary writes (tools/fuzz-corpus.sh).
 */
#include "fuzz.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/zrun.h"
#include "cli/script.h"
#include "cli/snapshot.h"
#include "sim/image.h"
#include "sim/model.h"
#include "sim/scenario_impl.h"

#define FZ_SNAP_SAMPLES 30     /* 0.3 s of simulated time */
#define FZ_SNAP_SIMS 2
#define FZ_SNAP_MAGIC "airstart snapshot"
#define FZ_SNAP_HEAD 20        /* the magic line's bytes (snapshot_file.c) */
/* A record decoded, at most (bytes): the largest a seed has is some
 * 30 KB; a mutated zero count past this is cut here, not filled out to
 * megabytes that every later step would copy, sum and encode again. */
#define FZ_REC_MAX (256u << 10)

/* What a restored session is asked: every view of the state read back,
 * then a run on it, and a start (fz_snap_start) when the scenario's least
 * starting pressure is known: a fresh simulation searches it otherwise,
 * many whole starts of a scenario the mutation made (the scenario target
 * covers those), seconds an input that would starve the fuzzer. */
static const char fz_snap_cmds[] =
	"view trainee; faults; score; alarms; report; runs; snapshots; "
	"view instructor; faults; run 0.5 s; status";
static const char fz_snap_start[] = "stop; run 0.1 s; start; run 1 s";

/* A growing buffer. */
typedef struct fz_buf {
	unsigned char *p;
	size_t n, cap;
} fz_buf;

static int fz_put(fz_buf *b, const void *p, size_t n)
{
	if (b->n + n > b->cap) {
		size_t cap = b->cap ? b->cap : 65536;
		unsigned char *nb;

		while (cap < b->n + n)
			cap *= 2;
		if ((nb = realloc(b->p, cap)) == NULL)
			return -1;
		b->p = nb;
		b->cap = cap;
	}
	if (n > 0)
		memcpy(b->p + b->n, p, n);
	b->n += n;
	return 0;
}

static int fz_zeros(fz_buf *b, size_t n)
{
	static const unsigned char z[256];

	while (n > 0) {
		size_t k = n < sizeof z ? n : sizeof z;

		if (fz_put(b, z, k) != 0)
			return -1;
		n -= k;
	}
	return 0;
}

/* A varint at *p; 0, or -1 cut short. */
static int fz_varint(const unsigned char **p, const unsigned char *end,
                     size_t *v)
{
	size_t r = 0;

	for (int shift = 0; shift < 64 && *p < end; shift += 7) {
		unsigned char c = *(*p)++;

		r |= (size_t)(c & 0x7f) << shift;
		if (!(c & 0x80)) {
			*v = r;
			return 0;
		}
	}
	return -1;
}

/* The zero-run groups after the record's header decoded as far as they
 * go (the header's length and sum are not looked at: the point is to
 * make them right again). */
static int fz_decode(const unsigned char *in, size_t n, fz_buf *out)
{
	const unsigned char *p = in + (n < 16 ? n : 16), *end = in + n;

	while (p < end) {
		size_t lit, z;

		if (fz_varint(&p, end, &lit) != 0)
			break;
		if (lit > (size_t)(end - p))
			lit = (size_t)(end - p);
		if (lit > FZ_REC_MAX - out->n)
			lit = FZ_REC_MAX - out->n;
		if (fz_put(out, p, lit) != 0)
			return -1;
		p += lit;
		if (fz_varint(&p, end, &z) != 0)
			break;
		if (z > FZ_REC_MAX - out->n)
			z = FZ_REC_MAX - out->n;
		if (fz_zeros(out, z) != 0)
			return -1;
		if (out->n == FZ_REC_MAX)
			break;
	}
	return 0;
}

/* One record of tag at rec (n bytes as the file has them) put into out
 * with good sums: its own, and an engine image's. */
static int fz_fix_record(const char tag[4], const unsigned char *rec,
                         size_t n, fz_buf *out)
{
	fz_buf raw = { NULL, 0, 0 };
	unsigned char *enc = NULL;
	size_t elen = 0;
	uint64_t len;
	int r = -1;

	if (fz_decode(rec, n, &raw) != 0)
		goto done;
	if ((memcmp(tag, "SCEN", 4) == 0 || memcmp(tag, "LOAD", 4) == 0 ||
	     memcmp(tag, "SIMU", 4) == 0) && raw.n >= sizeof(img_head)) {
		uint64_t sum = fnv1a_more(FNV_START, raw.p + sizeof(img_head),
		                          raw.n - sizeof(img_head));

		memcpy(raw.p + offsetof(img_head, sum), &sum, sizeof sum);
	}
	if (as_zrun_encode(raw.p, raw.n, &enc, &elen) != 0)
		goto done;
	len = elen;
	r = fz_put(out, tag, 4) || fz_put(out, &len, sizeof len) ||
	    fz_put(out, enc, elen) ? -1 : 0;
done:
	free(enc);
	free(raw.p);
	return r;
}

/* The file at in with every record's sums made good (see the top). */
static int fz_fix(const unsigned char *in, size_t n, fz_buf *out)
{
	size_t at = n < FZ_SNAP_HEAD ? n : FZ_SNAP_HEAD;

	if (fz_put(out, in, at) != 0)
		return -1;
	while (n - at >= 12) {
		uint64_t len;
		size_t take;

		memcpy(&len, in + at + 4, sizeof len);
		take = len > n - at - 12 ? n - at - 12 : (size_t)len;
		if (fz_fix_record((const char *)in + at, in + at + 12, take,
		                  out) != 0)
			return -1;
		at += 12 + take;
	}
	return fz_put(out, in + at, n - at);
}

static void fz_run_snapshot(const char *path)
{
	session_snap snap;
	cmd_ctx ctx;
	char err[512];

	if (snap_read(&snap, path, err, sizeof err) != 0)
		return;
	if (fz_ctx_open(&ctx, FZ_SNAP_SAMPLES, FZ_SNAP_SIMS) == 0) {
		if (snap_restore(&ctx, &snap) == 0) {
			script_run_line(&ctx, fz_snap_cmds, strlen(fz_snap_cmds));
			if (!isnan(sc_least_start_cached(ctx.ses.sc)))
				script_run_line(&ctx, fz_snap_start,
				                strlen(fz_snap_start));
		}
		fz_ctx_close(&ctx);
	}
	snap_free(&snap);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const char *dir = fz_tmpdir();
	fz_buf fixed = { NULL, 0, 0 };
	const unsigned char *file = data;
	size_t len = size;
	char path[1024];

	if (dir == NULL || size == 0)
		return 0;
	if (size < strlen(FZ_SNAP_MAGIC) ||
	    memcmp(data, FZ_SNAP_MAGIC, strlen(FZ_SNAP_MAGIC)) != 0) {
		file = data + 1;
		len = size - 1;
		if (data[0] & 1) {
			if (fz_fix(file, len, &fixed) != 0) {
				free(fixed.p);
				return 0;
			}
			file = fixed.p;
			len = fixed.n;
		}
	}
	if (fz_write(dir, "in.snap", file, len) == 0) {
		snprintf(path, sizeof path, "%s/in.snap", dir);
		fz_run_snapshot(path);
	}
	free(fixed.p);
	return 0;
}
