/*
 * share_decode.c - the one check of what the trainee's end receives.  A
 * frame is the instructor's structs as bytes, so every field that a view
 * uses as a count, an index, an enum, a string or a number in arithmetic
 * is checked here against its bounds before anything reads it: a frame
 * from a damaged or hostile server is refused with the first field that
 * is wrong, never handed to the trend buffers, the event list or the
 * axis.  What a frame leaves unused (entries past a count) is cleared,
 * so that no stale byte survives the check either.
 */
#include "cli/share_proto.h"

#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "cli/ctx.h"
#include "cli/share.h"

#define NUM_NAN 1u                   /* NAN means "not known yet" */
#define NUM_INF 2u                   /* +-INFINITY means "none" */

/* The first fault found, written once into why. */
typedef struct chk {
	char *why;
	size_t len;
	int bad;
} chk;

static int ck_bad(chk *c, const char *fmt, ...) CTX_PRINTFLIKE(2, 3);

static int
ck_bad(chk *c, const char *fmt, ...)
{
	va_list ap;

	if (!c->bad) {
		va_start(ap, fmt);
		vsnprintf(c->why, c->len, fmt, ap);
		va_end(ap);
	}
	c->bad = 1;
	return 0;
}

/* A count or an enum: lo..hi. */
static int
ck_int(chk *c, const char *what, long v, long lo, long hi)
{
	if (v < lo)
		return ck_bad(c, "%s %ld (at least %ld)", what, v, lo);
	if (v > hi)
		return ck_bad(c, "%s %ld (at most %ld)", what, v, hi);
	return 1;
}

/* A number the views compute with: finite and of a size no physical
 * value of a session reaches (so that no product of it overflows an
 * int on its way to a cell), or one of the non-finite values flags
 * allows. */
static int
ck_num(chk *c, const char *what, double v, unsigned flags)
{
	if (isnan(v) && (flags & NUM_NAN))
		return 1;
	if (isinf(v) && (flags & NUM_INF))
		return 1;
	if (!isfinite(v))
		return ck_bad(c, "%s is not a finite number (%g)", what, v);
	if (fabs(v) > SHARE_NUM_MAX)
		return ck_bad(c, "%s %g out of range (at most %g in size)", what,
		              v, SHARE_NUM_MAX);
	return 1;
}

/* A string held in size bytes: ended by a NUL within them. */
static int
ck_str(chk *c, const char *what, const char *s, size_t size)
{
	if (memchr(s, '\0', size) == NULL)
		return ck_bad(c, "%s is not terminated within %zu bytes", what,
		              size);
	return 1;
}

static int
ck_flag(chk *c, const char *what, int v)
{
	return ck_int(c, what, v, 0, 1);
}

static int
ck_mask(chk *c, const char *what, unsigned v, unsigned all)
{
	if (v & ~all)
		return ck_bad(c, "%s 0x%x has unknown bits (at most 0x%x)", what,
		              v, all);
	return 1;
}

#define SAMPLE(f, fl) { #f, offsetof(as_sample, f), fl }
#define METRIC(f) { #f, offsetof(as_metrics, f), NUM_NAN }
#define MARK(f, fl) { #f, offsetof(view_marks, f), fl }

typedef struct num_field {
	const char *name;
	size_t off;
	unsigned flags;
} num_field;

static const num_field sample_fields[] = {
	SAMPLE(t, 0), SAMPLE(crank_angle, 0), SAMPLE(speed, 0),
	SAMPLE(p_tank, 0), SAMPLE(p_pipe, 0), SAMPLE(p_starter, 0),
	SAMPLE(t_tank, 0), SAMPLE(valve, 0), SAMPLE(rack, 0),
	SAMPLE(tq_starter, 0), SAMPLE(tq_piston, 0), SAMPLE(tq_friction, 0),
	SAMPLE(tq_load, 0), SAMPLE(air_flow, 0), SAMPLE(air_used, 0),
	SAMPLE(purge, 0), SAMPLE(purge_revs, 0), SAMPLE(gas_lel, 0),
	SAMPLE(setpoint, NUM_INF),
};

static const num_field metric_fields[] = {
	METRIC(t_fuel_on_s), METRIC(t_ignition_s), METRIC(t_disengage_s),
	METRIC(t_end_s), METRIC(air_used_kg), METRIC(air_used_m3),
	METRIC(bottle_start_bar), METRIC(bottle_end_bar),
	METRIC(bottle_drop_bar), METRIC(purge_volumes),
	METRIC(revs_to_fuel_on), METRIC(max_purge_rpm), METRIC(overshoot_rpm),
	METRIC(gas_peak_lel), METRIC(t_fuel_on_speed_s), METRIC(max_rpm),
	METRIC(effort_bar_s), METRIC(setpoint_travel_bar), METRIC(decel_rpm),
	METRIC(recv_start_bar[0]), METRIC(recv_start_bar[1]),
	METRIC(recv_end_bar[0]), METRIC(recv_end_bar[1]),
};

static const num_field mark_fields[] = {
	MARK(on_rpm, 0), MARK(ref_rpm, 0), MARK(disengage_rpm, 0),
	MARK(running_rpm, 0), MARK(gov_rpm, 0), MARK(bottle_bar, 0),
	MARK(min_start_bar, NUM_NAN | NUM_INF), MARK(left_bar, NUM_NAN | NUM_INF),
	MARK(purge_revs, 0), MARK(rack_max, 0), MARK(gas_warn_pct, 0),
	MARK(gas_alarm_pct, 0), MARK(setpoint_bar, NUM_NAN | NUM_INF),
};

#define NFIELDS(a) (sizeof(a) / sizeof((a)[0]))

static int
ck_fields(chk *c, const char *part, const void *base, const num_field *f,
          size_t n)
{
	char what[64];
	double v;

	for (size_t i = 0; i < n; i++) {
		memcpy(&v, (const char *)base + f[i].off, sizeof v);
		snprintf(what, sizeof what, "%s %s", part, f[i].name);
		if (!ck_num(c, what, v, f[i].flags))
			return 0;
	}
	return 1;
}

static int
ck_events(chk *c, view_snap *sn)
{
	char what[48];

	if (!ck_int(c, "event count", sn->nev, 0, VIEW_EVENTS) ||
	    !ck_int(c, "event total", sn->ev_total, sn->nev, INT_MAX))
		return 0;
	for (int i = 0; i < sn->nev; i++) {
		const as_event *ev = &sn->ev[i];

		snprintf(what, sizeof what, "event %d time", i);
		if (!ck_num(c, what, ev->t, 0))
			return 0;
		snprintf(what, sizeof what, "event %d kind", i);
		if (!ck_int(c, what, (long)ev->kind, 0, AS_EV_COUNT - 1))
			return 0;
		/* the instructor's side never sends a cause by name */
		if (as_event_is_cause(ev->kind))
			return ck_bad(c, "event %d is a fault's (%s), which a "
			              "trainee never sees", i, as_event_name(ev->kind));
		snprintf(what, sizeof what, "event %d text", i);
		if (!ck_str(c, what, ev->text, sizeof ev->text))
			return 0;
	}
	memset(&sn->ev[sn->nev], 0, sizeof sn->ev[0] * (size_t)(VIEW_EVENTS -
	       sn->nev));
	return 1;
}

static int
ck_marks_of_snap(chk *c, view_snap *sn)
{
	char what[48];

	if (!ck_int(c, "axis mark count", sn->nmark, 0, VIEW_MARKS))
		return 0;
	for (int i = 0; i < sn->nmark; i++) {
		snprintf(what, sizeof what, "axis mark %d time", i);
		if (!ck_num(c, what, sn->mark_t[i], 0))
			return 0;
		if (sn->mark_tag[i] == 0 ||
		    strchr("FGIDSAX", sn->mark_tag[i]) == NULL)
			return ck_bad(c, "axis mark %d letter 0x%02x (one of "
			              "FGIDSAX)", i, (unsigned char)sn->mark_tag[i]);
	}
	for (int i = sn->nmark; i < VIEW_MARKS; i++) {
		sn->mark_t[i] = 0;
		sn->mark_tag[i] = 0;
	}
	return 1;
}

static int
ck_snap(chk *c, view_snap *sn)
{
	const as_metrics *m = &sn->m;
	unsigned alarms = AS_ALARM_GAS_WARNING | AS_ALARM_GAS | AS_ALARM_LOW_AIR;

	return ck_fields(c, "sample", &sn->s, sample_fields,
	                 NFIELDS(sample_fields)) &&
	       ck_int(c, "sequence state", (long)sn->s.state, AS_SEQ_READY,
	              AS_SEQ_STOPPED) &&
	       ck_flag(c, "metrics started", m->started) &&
	       ck_flag(c, "metrics ended", m->ended) &&
	       ck_flag(c, "metrics success", m->success) &&
	       ck_str(c, "metrics reason", m->reason, sizeof m->reason) &&
	       ck_fields(c, "metrics", m, metric_fields, NFIELDS(metric_fields)) &&
	       ck_events(c, sn) &&
	       ck_flag(c, "started", sn->started) &&
	       ck_flag(c, "blow-through", sn->blow) &&
	       ck_mask(c, "alarms", sn->alarms, alarms) &&
	       ck_mask(c, "next start's alarms", sn->next_alarms, alarms) &&
	       ck_int(c, "unacknowledged alarms", sn->unacked, 0, INT_MAX) &&
	       ck_num(c, "low-air level", sn->low_air_bar, NUM_INF) &&
	       ck_mask(c, "lamps", sn->lamps, (1u << AS_IL_COUNT) - 1) &&
	       ck_marks_of_snap(c, sn);
}

static int
ck_marks(chk *c, const view_marks *mk)
{
	return ck_fields(c, "mark", mk, mark_fields, NFIELDS(mark_fields)) &&
	       ck_int(c, "starts left", mk->starts_left, -1, INT_MAX) &&
	       ck_int(c, "starts required", mk->starts_required, 0, INT_MAX) &&
	       ck_flag(c, "no purge", mk->no_purge) &&
	       ck_flag(c, "no gas", mk->no_gas) &&
	       ck_str(c, "control mode", mk->mode, sizeof mk->mode);
}

/* The trend: its bins in time order, each a run lo..hi of finite
 * values, at a width the merges can have made. */
static int
ck_trend(chk *c, view_trend *tb)
{
	char what[48];

	if (!ck_int(c, "trend bin count", tb->n, 0, VIEW_TREND_CAP) ||
	    !ck_num(c, "trend bin width", tb->bin, 0) ||
	    !ck_int(c, "trend samples", tb->samples, tb->n, LONG_MAX) ||
	    !ck_num(c, "trend start", tb->t_first, tb->samples == 0 ? NUM_NAN :
	            0))
		return 0;
	if (!(tb->bin >= VIEW_TREND_BIN0 * 0.5))
		return ck_bad(c, "trend bin width %g s (at least %g s)", tb->bin,
		              VIEW_TREND_BIN0);
	for (int i = 0; i < tb->n; i++) {
		snprintf(what, sizeof what, "trend bin %d time", i);
		if (!ck_num(c, what, tb->t[i], 0))
			return 0;
		if (i > 0 && tb->t[i] < tb->t[i - 1])
			return ck_bad(c, "trend bin %d time %g s before the one "
			              "before it (%g s)", i, tb->t[i], tb->t[i - 1]);
		for (int v = 0; v < VIEW_TREND_VARS; v++) {
			snprintf(what, sizeof what, "trend bin %d value", i);
			if (!ck_num(c, what, tb->lo[v][i], 0) ||
			    !ck_num(c, what, tb->hi[v][i], 0))
				return 0;
			if (tb->lo[v][i] > tb->hi[v][i])
				return ck_bad(c, "trend bin %d: least %g above "
				              "greatest %g", i, tb->lo[v][i],
				              tb->hi[v][i]);
		}
	}
	return 1;
}

static int
ck_plant_engine(chk *c, int i, const view_plant_engine *e)
{
	char what[48];
	const struct { const char *name; double v; unsigned fl; } num[] = {
		{ "speed", e->rpm, 0 }, { "starter pressure", e->starter_bar, 0 },
		{ "purge", e->purge_pct, NUM_NAN }, { "gas", e->gas_pct, NUM_NAN },
		{ "time", e->t, 0 },
	};

	snprintf(what, sizeof what, "plant engine %d name", i);
	if (!ck_str(c, what, e->name, sizeof e->name))
		return 0;
	snprintf(what, sizeof what, "plant engine %d role", i);
	if (!ck_str(c, what, e->role, sizeof e->role))
		return 0;
	snprintf(what, sizeof what, "plant engine %d state", i);
	if (!ck_int(c, what, (long)e->state, AS_SEQ_READY, AS_SEQ_STOPPED))
		return 0;
	snprintf(what, sizeof what, "plant engine %d flags", i);
	if (!ck_flag(c, what, e->started) || !ck_flag(c, what, e->gas_on) ||
	    !ck_flag(c, what, e->fuel_on))
		return 0;
	snprintf(what, sizeof what, "plant engine %d alarms", i);
	if (!ck_mask(c, what, e->alarms, AS_ALARM_GAS_WARNING | AS_ALARM_GAS |
	             AS_ALARM_LOW_AIR) ||
	    !ck_int(c, what, e->unacked, 0, AS_MAX_ALARMS))
		return 0;
	for (size_t k = 0; k < NFIELDS(num); k++) {
		snprintf(what, sizeof what, "plant engine %d %s", i, num[k].name);
		if (!ck_num(c, what, num[k].v, num[k].fl))
			return 0;
	}
	return 1;
}

static int
ck_plant_air(chk *c, view_plant_snap *p)
{
	char what[48];

	for (int r = 0; r < p->nr; r++) {
		const view_plant_receiver *v = &p->rcv[r];

		snprintf(what, sizeof what, "plant receiver %d", r);
		if (!ck_str(c, what, v->name, sizeof v->name) ||
		    !ck_num(c, what, v->volume_m3, 0) || !ck_num(c, what, v->bar, 0) ||
		    !ck_num(c, what, v->kelvin, 0) || !ck_num(c, what, v->kg, 0) ||
		    !ck_num(c, what, v->scale_bar, 0))
			return 0;
	}
	for (int k = 0; k < p->nc; k++) {
		const view_plant_compressor *v = &p->cmp[k];

		snprintf(what, sizeof what, "plant compressor %d", k);
		if (!ck_str(c, what, v->name, sizeof v->name) ||
		    !ck_flag(c, what, v->running) ||
		    !ck_num(c, what, v->rate_m3h, 0) ||
		    !ck_num(c, what, v->cut_in_bar, 0) ||
		    !ck_num(c, what, v->cut_out_bar, 0))
			return 0;
	}
	for (int k = 0; k < p->nalarm; k++) {
		snprintf(what, sizeof what, "plant alarm %d", k);
		if (!ck_flag(c, what, p->alarm_hot[k]) ||
		    !ck_str(c, what, p->alarm[k], sizeof p->alarm[k]))
			return 0;
	}
	return 1;
}

/* The plant view's part: nothing (cleared) without a plant; else every
 * count, index, enum, string and number, and what is past the counts
 * cleared. */
static int
ck_plant(chk *c, share_frame *f)
{
	view_plant_snap *p = &f->pl;

	if (!ck_flag(c, "plant", f->plant))
		return 0;
	if (!f->plant) {
		memset(p, 0, sizeof *p);
		return 1;
	}
	if (!ck_str(c, "plant name", p->name, sizeof p->name) ||
	    !ck_num(c, "plant time", p->t, 0) ||
	    !ck_int(c, "plant engine count", p->ne, 1, AS_PLANT_MAX_ENGINES) ||
	    !ck_int(c, "plant engine chosen", p->sel, 0, p->ne - 1) ||
	    !ck_int(c, "plant receiver count", p->nr, 0,
	            AS_PLANT_MAX_RECEIVERS) ||
	    !ck_int(c, "plant compressor count", p->nc, 0,
	            AS_PLANT_MAX_COMPRESSORS) ||
	    !ck_int(c, "plant alarm count", p->nalarm, 0, VIEW_PLANT_ALARMS))
		return 0;
	for (int i = 0; i < p->ne; i++)
		if (!ck_plant_engine(c, i, &p->eng[i]))
			return 0;
	if (!ck_plant_air(c, p))
		return 0;
	memset(&p->eng[p->ne], 0, sizeof p->eng[0] *
	       (size_t)(AS_PLANT_MAX_ENGINES - p->ne));
	memset(&p->rcv[p->nr], 0, sizeof p->rcv[0] *
	       (size_t)(AS_PLANT_MAX_RECEIVERS - p->nr));
	memset(&p->cmp[p->nc], 0, sizeof p->cmp[0] *
	       (size_t)(AS_PLANT_MAX_COMPRESSORS - p->nc));
	memset(&p->alarm_hot[p->nalarm], 0, sizeof p->alarm_hot[0] *
	       (size_t)(VIEW_PLANT_ALARMS - p->nalarm));
	memset(&p->alarm[p->nalarm], 0, sizeof p->alarm[0] *
	       (size_t)(VIEW_PLANT_ALARMS - p->nalarm));
	return 1;
}

int
share_check_frame(share_frame *f, char *why, size_t whylen)
{
	chk c = { why, whylen, 0 };

	(void)(ck_str(&c, "scenario name", f->scenario, sizeof f->scenario) &&
	       ck_flag(&c, "freeze", f->frozen) &&
	       ck_int(&c, "trainee count", f->trainees, 0,
	              SHARE_MAX_TRAINEES) &&
	       ck_snap(&c, &f->snap) &&
	       ck_marks(&c, &f->mk) &&
	       ck_trend(&c, &f->trend) &&
	       ck_plant(&c, f));
	return c.bad ? -1 : 0;
}

int
share_check_hello(const share_hello *h, char *why, size_t whylen)
{
	chk c = { why, whylen, 0 };

	if (!ck_str(&c, "hello's version", h->program, sizeof h->program))
		return -1;
	return share_check_text(SHARE_HELLO, h->program, strlen(h->program),
	                        why, whylen);
}

/* Text for the trainee's terminal: no control byte but a newline or a
 * tab (an escape sequence from a hostile server would reach the
 * terminal as it is), and not empty where it is the session's last
 * word. */
int
share_check_text(int type, const char *p, size_t len, char *why,
                 size_t whylen)
{
	chk c = { why, whylen, 0 };

	for (size_t i = 0; i < len && !c.bad; i++)
		if (((unsigned char)p[i] < 0x20 && p[i] != '\n' && p[i] != '\t') ||
		    p[i] == 0x7f)
			(void)ck_bad(&c, "text byte %zu is a control byte (0x%02x)", i,
			             (unsigned char)p[i]);
	if (!c.bad && type == SHARE_BYE && len == 0)
		(void)ck_bad(&c, "a last word with no text");
	return c.bad ? -1 : 0;
}

int
share_check_message(int type, size_t len, char *why, size_t whylen)
{
	chk c = { why, whylen, 0 };

	switch (type) {
	case SHARE_HELLO:            /* its sizes: the client's word on
	                                another build */
		break;
	case SHARE_FRAME:
		if (len != sizeof(share_frame))
			(void)ck_bad(&c, "%zu bytes (a frame is %zu)", len,
			             sizeof(share_frame));
		break;
	case SHARE_TEXT: case SHARE_BYE: case SHARE_NEWS:
		(void)ck_int(&c, "text size", (long)len, 0, SHARE_TEXT_MAX);
		break;
	default:
		(void)ck_bad(&c, "message type %d (one of %d to %d)", type,
		             SHARE_HELLO, SHARE_NEWS);
	}
	return c.bad ? -1 : 0;
}
