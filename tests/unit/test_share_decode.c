/*
 * test_share_decode.c - the trainee's check of what it receives
 * (share_decode.c, through share_client_next on bytes in memory): a
 * frame made from a real start as the server makes it (the view layer's
 * snapshot, the trainee's filter, the marks, the trend fed by the
 * engine's sink) passes unchanged; each field made wrong on its own is
 * refused with its name, its value and its bound, and the entries past a
 * count are cleared; the messages around frames (a hello, text, an
 * unknown type, a cut stream) are checked too.  The view functions keep
 * their own bounds on a buffer handed to them unchecked.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/plant.h"
#include "cli/share.h"
#include "cli/share_client.h"
#include "cli/share_proto.h"
#include "view/estimate.h"
#include "view/trend.h"

static share_frame *good;        /* a frame of a real start */

static void
sink(void *ud, const as_sample *s)
{
	view_trend_push(ud, s);
}

static int
setup(void **state)
{
	char err[256];
	as_scenario *sc = as_scenario_new_default(err, sizeof err);
	as_sim *s;

	(void)state;
	good = calloc(1, sizeof *good);
	if (sc == NULL || good == NULL || (s = as_sim_new(sc, err,
	    sizeof err)) == NULL)
		return -1;
	view_trend_clear(&good->trend);
	as_sim_set_sink(s, 3, sink, &good->trend, VIEW_TREND_BIN0);
	if (as_sim_start(s, err, sizeof err) != 0)
		return -1;
	(void)as_sim_run(s, AS_RUN_TIME, 3.0, AS_EV_START, err, sizeof err);
	view_snap_of(s, 1, &good->snap);
	share_filter_snap(NULL, s, &good->snap);
	view_marks_from(sc, &good->mk);
	snprintf(good->scenario, sizeof good->scenario, "%s",
	         as_scenario_name(sc));
	good->trainees = 1;
	as_sim_free(s);
	as_scenario_free(sc);
	return good->trend.n > 10 && good->snap.nev > 1 ? 0 : -1;
}

static int
teardown(void **state)
{
	(void)state;
	free(good);
	return 0;
}

/* Bytes of a stream: a message appended. */
typedef struct stream {
	unsigned char *b;
	size_t len;
} stream;

static void
add(stream *s, int type, const void *p, size_t len, size_t sent)
{
	share_hdr h = { SHARE_MAGIC, SHARE_VERSION, (uint16_t)type,
	                (uint32_t)len };

	s->b = realloc(s->b, s->len + sizeof h + sent);
	assert_non_null(s->b);
	memcpy(s->b + s->len, &h, sizeof h);
	memcpy(s->b + s->len + sizeof h, p, sent);
	s->len += sizeof h + sent;
}

static void
add_hello(stream *s)
{
	share_hello h;

	memset(&h, 0, sizeof h);
	h.frame_size = sizeof(share_frame);
	h.snap_size = sizeof(view_snap);
	h.marks_size = sizeof(view_marks);
	h.trend_size = sizeof(view_trend);
	snprintf(h.program, sizeof h.program, "airstart test");
	add(s, SHARE_HELLO, &h, sizeof h, sizeof h);
}

/* The client's answer to a hello and frame f: the type of the second
 * message (frame), its copy out in *out, why in err. */
static int
decode(const share_frame *f, share_frame *out, char *err, size_t errlen)
{
	stream s = { NULL, 0 };
	share_client *c;
	const void *p;
	size_t len;
	int t;

	add_hello(&s);
	add(&s, SHARE_FRAME, f, sizeof *f, sizeof *f);
	c = share_client_from_bytes(s.b, s.len);
	assert_non_null(c);
	assert_int_equal(share_client_next(c, &p, &len, err, errlen),
	                 SHARE_HELLO);
	t = share_client_next(c, &p, &len, err, errlen);
	if (t == SHARE_FRAME && out != NULL)
		memcpy(out, p, sizeof *out);
	share_client_free(c);
	free(s.b);
	return t;
}

/* f refused with exactly want. */
static void
refused(const share_frame *f, const char *want)
{
	char err[512] = "", full[512];
	int t = decode(f, NULL, err, sizeof err);

	if (t != SHARE_CLIENT_BAD)
		print_message("passed, not refused: %s\n", want);
	assert_int_equal(t, SHARE_CLIENT_BAD);
	snprintf(full, sizeof full, "the instructor's session sent a bad "
	         "frame: %s", want);
	assert_string_equal(err, full);
}

static void
test_real_frame_passes(void **state)
{
	share_frame *out = malloc(sizeof *out);
	char err[512] = "";

	(void)state;
	assert_int_equal(decode(good, out, err, sizeof err), SHARE_FRAME);
	assert_memory_equal(out, good, sizeof *out);
	free(out);
}

/* Each count, index and enum of the crafted frames, alone. */
static void
test_counts_and_enums(void **state)
{
	share_frame *f = malloc(sizeof *f);
	char w[160];

	(void)state;
#define BAD(change, want) do { \
		memcpy(f, good, sizeof *f); \
		change; \
		refused(f, want); \
	} while (0)
	BAD(f->trend.n = 2147483646,
	    "trend bin count 2147483646 (at most 2048)");
	BAD(f->trend.n = -1, "trend bin count -1 (at least 0)");
	BAD(f->snap.nev = 65, "event count 65 (at most 64)");
	BAD(f->snap.nev = -3, "event count -3 (at least 0)");
	snprintf(w, sizeof w, "event total %d (at least %d)", good->snap.nev - 1,
	         good->snap.nev);
	BAD(f->snap.ev_total = f->snap.nev - 1, w);
	BAD(f->snap.nmark = 49, "axis mark count 49 (at most 48)");
	BAD((f->snap.nmark = 1, f->snap.mark_tag[0] = 'Q'), "axis mark 0 letter 0x51 (one of "
	    "FGIDSAX)");
	snprintf(w, sizeof w, "event 1 kind %d (at most %d)", AS_EV_COUNT,
	         AS_EV_COUNT - 1);
	BAD(f->snap.ev[1].kind = AS_EV_COUNT, w);
	BAD(f->snap.ev[0].kind = AS_EV_FAULT, "event 0 is a fault's (fault), "
	    "which a trainee never sees");
	BAD(f->snap.s.state = (as_seq_state)8, "sequence state 8 (at most 7)");
	BAD(f->frozen = 2, "freeze 2 (at most 1)");
	BAD(f->trainees = SHARE_MAX_TRAINEES + 1, "trainee count 5 (at most 4)");
	BAD(f->snap.alarms = 8, "alarms 0x8 has unknown bits (at most 0x7)");
	BAD(f->snap.lamps = 1u << AS_IL_COUNT, "lamps 0x40 has unknown bits "
	    "(at most 0x3f)");
	BAD(f->mk.starts_left = -2, "starts left -2 (at least -1)");
	BAD(f->mk.no_purge = 2, "no purge 2 (at most 1)");
	BAD(f->mk.no_gas = -1, "no gas -1 (at least 0)");
	snprintf(w, sizeof w, "trend samples %d (at least %d)", good->trend.n - 1,
	         good->trend.n);
	BAD(f->trend.samples = f->trend.n - 1, w);
#undef BAD
	free(f);
}

static void
test_strings_and_numbers(void **state)
{
	share_frame *f = malloc(sizeof *f);
	char w[160];

	(void)state;
#define BAD(change, want) do { \
		memcpy(f, good, sizeof *f); \
		change; \
		refused(f, want); \
	} while (0)
	BAD(memset(f->scenario, 'x', sizeof f->scenario),
	    "scenario name is not terminated within 64 bytes");
	BAD(memset(f->snap.ev[1].text, 'x', sizeof f->snap.ev[1].text),
	    "event 1 text is not terminated within 200 bytes");
	BAD(memset(f->snap.m.reason, 'x', sizeof f->snap.m.reason),
	    "metrics reason is not terminated within 160 bytes");
	BAD(memset(f->mk.mode, 'x', sizeof f->mk.mode),
	    "control mode is not terminated within 32 bytes");
	BAD(f->trend.t[5] = NAN, "trend bin 5 time is not a finite number "
	    "(nan)");
	BAD(f->trend.hi[VIEW_TREND_BOTTLE][7] = INFINITY, "trend bin 7 value "
	    "is not a finite number (inf)");
	BAD(f->trend.t[9] = 1e300, "trend bin 9 time 1e+300 out of range (at "
	    "most 1e+09 in size)");
	BAD(f->trend.bin = 0, "trend bin width 0 s (at least 0.01 s)");
	snprintf(w, sizeof w, "trend bin 3: least %g above greatest %g",
	         good->trend.hi[0][3] + 1, good->trend.hi[0][3]);
	BAD(f->trend.lo[0][3] = f->trend.hi[0][3] + 1, w);
	BAD(f->snap.s.speed = NAN, "sample speed is not a finite number "
	    "(nan)");
	BAD((f->snap.nmark = 1, f->snap.mark_tag[0] = 'F',
	     f->snap.mark_t[0] = -INFINITY), "axis mark 0 time is not a finite "
	    "number (-inf)");
	BAD(f->snap.m.t_end_s = INFINITY, "metrics t_end_s is not a finite "
	    "number (inf)");
	BAD(f->mk.gov_rpm = NAN, "mark gov_rpm is not a finite number (nan)");
#undef BAD
	free(f);
}

/* What a frame leaves unused is cleared, and the non-finite values that
 * mean something (unknown, none) pass. */
static void
test_unused_cleared(void **state)
{
	share_frame *f = malloc(sizeof *f), *out = malloc(sizeof *out);
	char err[512];

	(void)state;
	memcpy(f, good, sizeof *f);
	memset(&f->snap.ev[f->snap.nev], 0x7f, sizeof f->snap.ev[0]);
	f->snap.mark_tag[f->snap.nmark] = 'Z';
	f->snap.m.t_end_s = NAN;
	f->snap.low_air_bar = INFINITY;
	f->mk.min_start_bar = NAN;
	f->snap.s.setpoint = INFINITY;
	assert_int_equal(decode(f, out, err, sizeof err), SHARE_FRAME);
	assert_int_equal(out->snap.ev[out->snap.nev].kind, 0);
	assert_int_equal(out->snap.ev[out->snap.nev].text[0], '\0');
	assert_int_equal(out->snap.mark_tag[out->snap.nmark], 0);
	free(f);
	free(out);
}

/* A plant's frame (gensets-4, G2 started and a second on): its plant
 * view's part passes unchanged; each count, index, enum, string and
 * number of it made wrong alone is refused by name; without a plant the
 * part is cleared, and past its counts too.  From the project root. */
static void
test_plant_part(void **state)
{
	share_frame *f = malloc(sizeof *f), *out = malloc(sizeof *out);
	share_frame *pg = malloc(sizeof *pg);
	char err[900];
	as_plant_desc *d = as_plant_desc_load("scenarios/plants/gensets-4.ini",
	                                      err, sizeof err);
	as_plant *p = d != NULL ? as_plant_new(d, err, sizeof err) : NULL;

	(void)state;
	assert_non_null(p);
	assert_int_equal(as_plant_start(p, 1, err, sizeof err), 0);
	assert_int_equal(as_plant_run(p, 1.0, err, sizeof err), AS_OK);
	memcpy(pg, good, sizeof *pg);
	pg->plant = 1;
	view_plant_snap_of(p, 1, &pg->pl);
	assert_int_equal(pg->pl.eng[1].state, AS_SEQ_CRANKING);
	assert_int_equal(decode(pg, out, err, sizeof err), SHARE_FRAME);
	assert_memory_equal(out, pg, sizeof *out);
#define BAD(change, want) do { \
		memcpy(f, pg, sizeof *f); \
		change; \
		refused(f, want); \
	} while (0)
	BAD(f->plant = 2, "plant 2 (at most 1)");
	BAD(f->pl.ne = AS_PLANT_MAX_ENGINES + 1,
	    "plant engine count 17 (at most 16)");
	BAD(f->pl.ne = 0, "plant engine count 0 (at least 1)");
	BAD(f->pl.sel = 4, "plant engine chosen 4 (at most 3)");
	BAD(f->pl.nr = 9, "plant receiver count 9 (at most 8)");
	BAD(f->pl.nc = -1, "plant compressor count -1 (at least 0)");
	BAD(f->pl.nalarm = 33, "plant alarm count 33 (at most 32)");
	BAD(f->pl.eng[1].state = (as_seq_state)8,
	    "plant engine 1 state 8 (at most 7)");
	BAD(f->pl.eng[3].gas_on = 2, "plant engine 3 flags 2 (at most 1)");
	BAD(f->pl.eng[0].alarms = 8,
	    "plant engine 0 alarms 0x8 has unknown bits (at most 0x7)");
	BAD(f->pl.eng[1].rpm = NAN,
	    "plant engine 1 speed is not a finite number (nan)");
	BAD(f->pl.eng[2].starter_bar = 1e300, "plant engine 2 starter pressure "
	    "1e+300 out of range (at most 1e+09 in size)");
	BAD(memset(f->pl.eng[2].name, 'x', sizeof f->pl.eng[2].name),
	    "plant engine 2 name is not terminated within 16 bytes");
	BAD(memset(f->pl.eng[0].role, 'x', sizeof f->pl.eng[0].role),
	    "plant engine 0 role is not terminated within 24 bytes");
	BAD(memset(f->pl.name, 'x', sizeof f->pl.name),
	    "plant name is not terminated within 64 bytes");
	BAD(f->pl.rcv[1].bar = INFINITY,
	    "plant receiver 1 is not a finite number (inf)");
	BAD(f->pl.cmp[0].running = 3, "plant compressor 0 3 (at most 1)");
	BAD((f->pl.nalarm = 1, memset(f->pl.alarm[0], 'x',
	     sizeof f->pl.alarm[0])),
	    "plant alarm 0 is not terminated within 128 bytes");
#undef BAD
	/* a diesel's purge and gas are unknown (NAN): they pass */
	memcpy(f, pg, sizeof *f);
	f->pl.eng[2].purge_pct = f->pl.eng[2].gas_pct = NAN;
	memset(&f->pl.eng[f->pl.ne], 0x7f, sizeof f->pl.eng[0]);
	memset(f->pl.alarm[5], 'x', 10);
	assert_int_equal(decode(f, out, err, sizeof err), SHARE_FRAME);
	assert_int_equal(out->pl.eng[out->pl.ne].name[0], '\0');
	assert_int_equal(out->pl.alarm[5][0], '\0');
	/* no plant: the part cleared whatever it held */
	memcpy(f, pg, sizeof *f);
	f->plant = 0;
	assert_int_equal(decode(f, out, err, sizeof err), SHARE_FRAME);
	assert_int_equal(out->pl.ne, 0);
	assert_int_equal(out->pl.eng[0].name[0], '\0');
	as_plant_free(p);
	as_plant_desc_free(d);
	free(f);
	free(out);
	free(pg);
}

/* The messages around the frames. */
static void
test_messages(void **state)
{
	stream s = { NULL, 0 };
	share_client *c;
	const void *p;
	size_t len;
	char err[512], big[SHARE_TEXT_MAX + 1];

	(void)state;
	memset(big, 'a', sizeof big);
	/* a frame before the hello */
	add(&s, SHARE_FRAME, good, sizeof *good, sizeof *good);
	c = share_client_from_bytes(s.b, s.len);
	assert_int_equal(share_client_next(c, &p, &len, err, sizeof err),
	                 SHARE_CLIENT_BAD);
	assert_string_equal(err, "the instructor's session sent a bad frame: "
	                    "a frame before the hello");
	share_client_free(c);
	free(s.b);
	/* a text too long, an unknown type, a stream cut in a header */
	s.b = NULL;
	s.len = 0;
	add_hello(&s);
	add(&s, SHARE_TEXT, "ok", 2, 2);
	add(&s, SHARE_TEXT, big, sizeof big, sizeof big);
	c = share_client_from_bytes(s.b, s.len);
	assert_int_equal(share_client_next(c, &p, &len, err, sizeof err),
	                 SHARE_HELLO);
	assert_int_equal(share_client_next(c, &p, &len, err, sizeof err),
	                 SHARE_TEXT);
	assert_int_equal(len, 2);
	assert_int_equal(share_client_next(c, &p, &len, err, sizeof err),
	                 SHARE_CLIENT_BAD);
	assert_string_equal(err, "the instructor's session sent a bad message: "
	                    "text size 4097 (at most 4096)");
	share_client_free(c);
	s.len = 0;
	add_hello(&s);
	add(&s, 9, "x", 1, 1);
	c = share_client_from_bytes(s.b, s.len);
	(void)share_client_next(c, &p, &len, err, sizeof err);
	assert_int_equal(share_client_next(c, &p, &len, err, sizeof err),
	                 SHARE_CLIENT_BAD);
	assert_string_equal(err, "the instructor's session sent a bad message: "
	                    "message type 9 (one of 1 to 5)");
	share_client_free(c);
	/* an escape sequence for the terminal, a last word of nothing */
	s.len = 0;
	add_hello(&s);
	add(&s, SHARE_NEWS, "score\n\x1b]0;x\x07", 13, 13);
	c = share_client_from_bytes(s.b, s.len);
	(void)share_client_next(c, &p, &len, err, sizeof err);
	assert_int_equal(share_client_next(c, &p, &len, err, sizeof err),
	                 SHARE_CLIENT_BAD);
	assert_string_equal(err, "the instructor's session sent a bad message: "
	                    "text byte 6 is a control byte (0x1b)");
	share_client_free(c);
	s.len = 0;
	add_hello(&s);
	add(&s, SHARE_BYE, "", 0, 0);
	c = share_client_from_bytes(s.b, s.len);
	(void)share_client_next(c, &p, &len, err, sizeof err);
	assert_int_equal(share_client_next(c, &p, &len, err, sizeof err),
	                 SHARE_CLIENT_BAD);
	assert_string_equal(err, "the instructor's session sent a bad message: "
	                    "a last word with no text");
	share_client_free(c);
	c = share_client_from_bytes(s.b, 5);
	assert_int_equal(share_client_next(c, &p, &len, err, sizeof err),
	                 SHARE_CLIENT_BAD);
	assert_string_equal(err, "the instructor's session sent a bad message: "
	                    "cut short in its header");
	share_client_free(c);
	free(s.b);
}

/* The view layer on a buffer nobody checked: no index past its arrays,
 * no time far off the chart through an int. */
static void
test_views_keep_bounds(void **state)
{
	view_trend *tb = malloc(sizeof *tb);
	const view_trend *bufs[1] = { tb };
	unsigned char bits[40 * 4], who[40 * 4], mk[40];
	view_trend_raster r = { 40, 4, 2, 4, bits, who };
	double mt[VIEW_MARKS];
	char tag[VIEW_MARKS], row[41];

	(void)state;
	memcpy(tb, &good->trend, sizeof *tb);
	tb->t[tb->n - 1] = -1e300;      /* far before the chart */
	tb->t[0] = 1e300;               /* far after */
	view_trend_rasterize(&r, bufs, 1, VIEW_TREND_SPEED, 10, 0, 300);
	tb->n = 2147483646;
	assert_true(view_trend_span(bufs, 1) >= 5);
	view_trend_rasterize(&r, bufs, 1, VIEW_TREND_SPEED, 10, 0, 300);
	for (int i = 0; i < VIEW_MARKS; i++) {
		mt[i] = 1e300;
		tag[i] = 'F';
	}
	mt[0] = 5;
	view_trend_axis_layout(row, mk, 40, 2, 10, mt, tag, 1000);
	assert_int_equal(row[20], 'F');
	free(tb);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_real_frame_passes),
		cmocka_unit_test(test_counts_and_enums),
		cmocka_unit_test(test_strings_and_numbers),
		cmocka_unit_test(test_unused_cleared),
		cmocka_unit_test(test_plant_part),
		cmocka_unit_test(test_messages),
		cmocka_unit_test(test_views_keep_bounds),
	};

	return cmocka_run_group_tests(tests, setup, teardown);
}
