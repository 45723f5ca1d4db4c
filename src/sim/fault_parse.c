/*
 * fault_parse.c - a fault in the words an instructor types (`inject' at the
 * prompt, a line of a scenario's [faults] section) and back: one parser
 * for both, so a file says a fault exactly as the prompt does, and one
 * writer whose text parses back to the same fault, bit for bit.
 */
#include "airstart/sim.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/params.h"
#include "airstart/physics.h"
#include "airstart/words.h"
#include "sim/faults.h"

#define FP_MAX_WORDS 80   /* a condition of 8 atoms takes some 40 */
#define FP_TEXT_MAX 512

/* The words of one fault, split at blanks, and where the reading is. */
typedef struct fp_words {
	char buf[FP_TEXT_MAX];
	char *w[FP_MAX_WORDS];
	int n, i;
	int cylinders;
	char *err;
	size_t errlen;
} fp_words;

static int fp_fail(fp_words *p, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

static int
fp_fail(fp_words *p, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(p->err, p->errlen, fmt, ap);
	va_end(ap);
	return -1;
}

static int
fp_is_keyword(const char *w)
{
	return strcmp(w, "at") == 0 || strcmp(w, "after") == 0 ||
	       strcmp(w, "on") == 0 || strcmp(w, "for") == 0 ||
	       strcmp(w, "when") == 0;
}

static int
fp_value(fp_words *p, as_quantity q, const char *unit, const char *what,
         double *out)
{
	char text[160] = "", msg[256];
	int j;

	for (j = p->i; j < p->n && !fp_is_keyword(p->w[j]); j++) {
		if (strlen(text) + strlen(p->w[j]) + 2 > sizeof text)
			return fp_fail(p, "%s too long", what);
		if (j > p->i)
			strcat(text, " ");
		strcat(text, p->w[j]);
	}
	if (j == p->i)
		return fp_fail(p, "%s missing", what);
	p->i = j;
	if (as_unit_parse(q, unit, text, out, msg, sizeof msg) != 0) {
		snprintf(p->err, p->errlen, "%s: %s", what, msg);
		return -1;
	}
	return 0;
}

static int
fp_cylinders(fp_words *p, const char *list, unsigned *mask)
{
	char *end, n_text[16];
	const char *s = list;
	long c, n = p->cylinders;

	if (n < 1 || n > 32)
		return fp_fail(p, "cannot tell the cylinder count");
	if (strcmp(list, "all") == 0) {
		*mask = n == 32 ? ~0u : (1u << n) - 1u;
		return 0;
	}
	snprintf(n_text, sizeof n_text, "%ld", n);
	*mask = 0;
	for (;;) {
		c = strtol(s, &end, 10);
		if (end == s || (*end != ',' && *end != '\0'))
			return fp_fail(p, "%s: '%s': give cylinder numbers "
			               "1..%s as 3 or 2,5 or all", p->w[0], list,
			               n_text);
		if (c < 1 || c > n) {
			snprintf(p->err, p->errlen, "%s: no cylinder %ld; this "
			         "engine has cylinders 1..%ld", p->w[0], c, n);
			return -1;
		}
		*mask |= 1u << (c - 1);
		if (*end == '\0')
			return 0;
		s = end + 1;
	}
}

/* sensor noise SD | dropout | bias B, SD and B in rpm by default. */
static int
fp_sensor(fp_words *p, as_fault *f)
{
	const char *w = p->i < p->n ? p->w[p->i] : "";

	p->i++;
	if (strcmp(w, "dropout") == 0) {
		f->term = AS_SENSOR_DROPOUT;
		return 0;
	}
	if (strcmp(w, "noise") == 0) {
		f->term = AS_SENSOR_NOISE;
		return fp_value(p, AS_QTY_SPEED, "rpm", "sensor noise SD",
		                &f->value);
	}
	if (strcmp(w, "bias") == 0) {
		f->term = AS_SENSOR_BIAS;
		return fp_value(p, AS_QTY_SPEED, "rpm", "sensor bias", &f->value);
	}
	return fp_fail(p, "usage: sensor noise SD|dropout|bias B");
}

static int
fp_valve(fp_words *p, as_fault *f)
{
	if (p->i >= p->n || strcmp(p->w[p->i], "stuck") != 0)
		return fp_fail(p, "usage: valve stuck open|closed|OPENING");
	p->i++;
	if (p->i < p->n && strcmp(p->w[p->i], "open") == 0) {
		f->value = 1.0;
		p->i++;
		return 0;
	}
	if (p->i < p->n && strcmp(p->w[p->i], "closed") == 0) {
		f->value = 0.0;
		p->i++;
		return 0;
	}
	return fp_value(p, AS_QTY_FRACTION, "-", "valve opening", &f->value);
}

/* "leak RATE [receiver 1|2]": the rate, and the receiver that leaks if
 * named (term 1, 2); without it (term 0) the one in use when it begins.
 * The rate's words end where "receiver" begins. */
static int
fp_leak(fp_words *p, as_fault *f)
{
	int j, n = p->n, rc;
	char *end;
	long r;

	for (j = p->i; j < n && !fp_is_keyword(p->w[j]) &&
	     strcmp(p->w[j], "receiver") != 0; j++)
		;
	p->n = j;
	rc = fp_value(p, AS_QTY_MASS_FLOW, "kg/s", "leak rate", &f->value);
	p->n = n;
	f->term = 0;
	if (rc != 0 || p->i >= n || strcmp(p->w[p->i], "receiver") != 0)
		return rc;
	if (++p->i >= n)
		return fp_fail(p, "leak: which receiver? (receiver 1 or 2)");
	r = strtol(p->w[p->i], &end, 10);
	if (end == p->w[p->i] || *end != '\0' || (r != 1 && r != 2))
		return fp_fail(p, "leak: no receiver '%s'; give receiver 1 or 2",
		               p->w[p->i]);
	p->i++;
	f->term = (int)r;
	return 0;
}

static int
fp_unknown_kind(fp_words *p, const char *kind)
{
	const char *best = as_fault_word_at(0)->name;
	char list[256] = "";
	size_t o = 0;
	int j, d, bd = 1 << 30;

	for (j = 0; j < as_fault_word_count(); j++) {
		const char *w = as_fault_word_at(j)->name;

		d = as_edit_distance(kind, w);
		if (d < bd) {
			bd = d;
			best = w;
		}
		if (o < sizeof list)
			o += (size_t)snprintf(list + o, sizeof list - o, "%s%s",
			                      j ? ", " : "", w);
	}
	return fp_fail(p, "unknown fault '%s'; did you mean '%s'? (%s)", kind,
	               best, list);
}

/* The kind and its own arguments, up to the first keyword. */
static int
fp_kind_args(fp_words *p, as_fault *f)
{
	const char *kind = p->w[0];
	int t, k = as_fault_kind_parse(kind);

	p->i = 1;
	f->kind = (as_fault_kind)k;
	switch (k) {
	case AS_FAULT_MISFIRE:
		if (p->i >= p->n || fp_is_keyword(p->w[p->i]))
			return fp_fail(p, "usage: misfire CYL[,CYL..]|all");
		return fp_cylinders(p, p->w[p->i++], &f->cylinders);
	case AS_FAULT_FUEL_DELAY:
		/* fuel-delay CYL[,CYL..]|all D: the cylinders, then the delay */
		if (p->i >= p->n || fp_is_keyword(p->w[p->i]))
			return fp_fail(p, "usage: fuel-delay CYL[,CYL..]|all D, e.g. "
			               "fuel-delay 1,3,5,7,9 6 s");
		if (fp_cylinders(p, p->w[p->i++], &f->cylinders) != 0)
			return -1;
		if (p->i >= p->n || fp_is_keyword(p->w[p->i]))
			return fp_fail(p, "fuel-delay: how long? e.g. fuel-delay "
			               "%s 6 s", p->w[p->i - 1]);
		return fp_value(p, AS_QTY_TIME, "s", "fuel delay", &f->value);
	case AS_FAULT_FRICTION:
		f->term = AS_FT_ALL;
		for (t = AS_FT_ALL; p->i < p->n && t <= AS_FT_STRIBECK; t++)
			if (strcmp(p->w[p->i], as_friction_term_name(t)) == 0) {
				f->term = t;
				p->i++;
				break;
			}
		return fp_value(p, AS_QTY_NONE, "-", "friction scale", &f->value);
	case AS_FAULT_STARTER_WEAR:
		return fp_value(p, AS_QTY_NONE, "-", "starter-wear scale",
		                &f->value);
	case AS_FAULT_VALVE_STUCK:
		return fp_valve(p, f);
	case AS_FAULT_LEAK:
		return fp_leak(p, f);
	case AS_FAULT_IGNITION_DELAY:
		return fp_value(p, AS_QTY_TIME, "s", "ignition delay", &f->value);
	case AS_FAULT_SENSOR:
		return fp_sensor(p, f);
	case AS_FAULT_ALLOCATION:
		return fp_value(p, AS_QTY_NONE, "-", "allocation q", &f->value);
	default:
		return fp_unknown_kind(p, kind);
	}
}

static int
fp_on(fp_words *p, as_fault *f)
{
	int ev;

	if (p->i >= p->n)
		return fp_fail(p, "on which event?");
	ev = as_event_parse(p->w[p->i]);
	if (ev < 0 || ev == AS_EV_FAULT || ev == AS_EV_FAULT_CLEARED)
		return fp_fail(p, "unknown event '%s'; see man airstart, EVENTS",
		               p->w[p->i]);
	f->trigger = AS_TRIG_ON;
	f->on = (as_event_kind)ev;
	f->at = 0.0;
	p->i++;
	if (p->i < p->n && p->w[p->i][0] == '+') {
		if (p->w[p->i][1] == '\0')
			p->i++;
		else
			p->w[p->i]++;
		return fp_value(p, AS_QTY_TIME, "s", "delay", &f->at);
	}
	return 0;
}

/* The words that end a condition's value: a joint, once/every, for. */
static int
fp_cond_end(const char *w)
{
	return strcmp(w, "and") == 0 || strcmp(w, "or") == 0 ||
	       strcmp(w, "once") == 0 || strcmp(w, "every") == 0 ||
	       fp_is_keyword(w);
}


/* One atom: VAR OP VALUE[unit] | event NAME. */
static int
fp_atom(fp_words *p, as_cond *c)
{
	static const struct {
		as_quantity q;
		const char *unit;
	} qty[AS_CV_EVENT] = {
		{ AS_QTY_TIME, "s" }, { AS_QTY_NONE, "-" },
		{ AS_QTY_SPEED, "rpm" }, { AS_QTY_PRESSURE, "bar" },
	};
	char text[160] = "", msg[256];
	const char *name = p->i < p->n ? p->w[p->i] : "";
	int v, op, j;

	for (v = 0; v < AS_CV_COUNT; v++)
		if (strcmp(name, as_cond_var_name(v)) == 0)
			break;
	if (v == AS_CV_COUNT)
		return fp_fail(p, "fault trigger: '%s' is not a condition; use "
		               "time, revs, speed, bottle or event NAME",
		               name[0] != '\0' ? name : "(nothing)");
	p->i++;
	c->var = (as_cond_var)v;
	if (v == AS_CV_EVENT) {
		int ev;

		if (p->i >= p->n)
			return fp_fail(p, "fault trigger: event which? see man "
			               "airstart, EVENTS");
		ev = as_event_parse(p->w[p->i]);
		if (ev == AS_EV_FAULT || ev == AS_EV_FAULT_CLEARED)
			return fp_fail(p, "fault trigger: event %s: a fault cannot "
			               "wait for a fault", p->w[p->i]);
		if (ev < 0)
			return fp_fail(p, "fault trigger: unknown event '%s'; see "
			               "man airstart, EVENTS", p->w[p->i]);
		c->ev = (as_event_kind)ev;
		p->i++;
		return 0;
	}
	for (op = 0; op < AS_OP_COUNT && p->i < p->n; op++)
		if (strcmp(p->w[p->i], as_cond_op_name(op)) == 0)
			break;
	if (p->i >= p->n || op == AS_OP_COUNT)
		return fp_fail(p, "fault trigger: %s '%s': compare with <, >, <= "
		               "or >=, e.g. %s > %s", name, p->i < p->n ?
		               p->w[p->i] : "", name, v == AS_CV_TIME ? "3 s" :
		               v == AS_CV_REVS ? "2" : v == AS_CV_SPEED ?
		               "100 rpm" : "20 bar");
	p->i++;
	c->op = (as_cond_op)op;
	for (j = p->i; j < p->n && !fp_cond_end(p->w[j]); j++) {
		if (strlen(text) + strlen(p->w[j]) + 2 > sizeof text)
			return fp_fail(p, "fault trigger: %s: value too long", name);
		if (j > p->i)
			strcat(text, " ");
		strcat(text, p->w[j]);
	}
	if (j == p->i)
		return fp_fail(p, "fault trigger: %s %s what? give a value, e.g. "
		               "%s %s %s", name, as_cond_op_name(op), name,
		               as_cond_op_name(op), v == AS_CV_TIME ? "3 s" :
		               v == AS_CV_REVS ? "2" : v == AS_CV_SPEED ?
		               "100 rpm" : "20 bar");
	/* a number and its unit at most: a third word is a mistaken joint */
	if (j - p->i > 2)
		return fp_fail(p, "fault trigger: '%s' after a condition; join "
		               "conditions with and or or, end with once or every",
		               p->w[p->i + 2]);
	p->i = j;
	/* "revs > 2 rev" reads as well as "revs > 2" */
	if (v == AS_CV_REVS) {
		size_t n = strlen(text);

		if (n > 4 && strcmp(text + n - 4, " rev") == 0)
			text[n - 4] = '\0';
		else if (n > 5 && strcmp(text + n - 5, " revs") == 0)
			text[n - 5] = '\0';
	}
	if (as_unit_parse(qty[v].q, qty[v].unit, text, &c->value, msg,
	                  sizeof msg) != 0)
		return fp_fail(p, "fault trigger: %s: %s", name, msg);
	return 0;
}

/* when ATOM [and|or ATOM]... [once|every] */
static int
fp_when(fp_words *p, as_fault *f)
{
	as_fault_when *w = &f->when;

	memset(w, 0, sizeof *w);
	f->trigger = AS_TRIG_WHEN;
	f->at = 0.0;
	if (p->i >= p->n || fp_is_keyword(p->w[p->i]))
		return fp_fail(p, "fault trigger: when what? e.g. when speed > "
		               "100 rpm and time > 3 s or event ignition");
	for (;;) {
		const char *j;

		if (fp_atom(p, &w->atom[w->n]) != 0)
			return -1;
		w->n++;
		if (p->i >= p->n || fp_is_keyword(p->w[p->i]))
			return 0;
		j = p->w[p->i++];
		if (strcmp(j, "once") == 0 || strcmp(j, "every") == 0) {
			w->every = j[0] == 'e';
			if (p->i < p->n && !fp_is_keyword(p->w[p->i]))
				return fp_fail(p, "fault trigger: '%s' after %s; once "
				               "or every ends the condition", p->w[p->i],
				               j);
			return 0;
		}
		if (strcmp(j, "and") != 0 && strcmp(j, "or") != 0)
			return fp_fail(p, "fault trigger: '%s' after a condition; "
			               "join conditions with and or or, end with once "
			               "or every", j);
		if (p->i >= p->n || fp_is_keyword(p->w[p->i]))
			return fp_fail(p, "fault trigger: '%s' with nothing after it",
			               j);
		/* checked before the next atom is touched: atom[] holds
		 * AS_COND_MAX */
		if (w->n == AS_COND_MAX)
			return fp_fail(p, "fault trigger: at most %d conditions",
			               AS_COND_MAX);
		w->atom[w->n].or_before = j[0] == 'o';
	}
}

/* at T | after T | on EVENT [+ DELAY] | when COND, and for DURATION, in
 * any order. */
static int
fp_trigger(fp_words *p, as_fault *f, double now)
{
	int seen = 0;
	double v;

	while (p->i < p->n) {
		const char *kw = p->w[p->i++];

		if (strcmp(kw, "for") == 0) {
			if (fp_value(p, AS_QTY_TIME, "s", "duration",
			             &f->duration) != 0)
				return -1;
			if (!(f->duration > 0))
				return fp_fail(p, "the duration must be positive");
			continue;
		}
		if (!fp_is_keyword(kw))
			return fp_fail(p, "unexpected '%s'; after the fault come "
			               "at T, after T, on EVENT [+ DELAY], when COND "
			               "and for D", kw);
		if (seen++)
			return fp_fail(p, "'%s': one trigger per fault (at, after, "
			               "on or when)", kw);
		if (strcmp(kw, "on") == 0) {
			if (fp_on(p, f) != 0)
				return -1;
			continue;
		}
		if (strcmp(kw, "when") == 0) {
			if (fp_when(p, f) != 0)
				return -1;
			continue;
		}
		if (fp_value(p, AS_QTY_TIME, "s", "time", &v) != 0)
			return -1;
		f->trigger = AS_TRIG_AT;
		f->at = strcmp(kw, "after") == 0 ? now + v : v;
	}
	return 0;
}

/* p made ready for text: its words split at blanks into p->w, the
 * message to err.  0, or -1 with err said (too long, too many words). */
static int
fp_split(fp_words *p, const char *text, int cylinders, char *err,
         size_t errlen)
{
	char *s, *save = NULL;

	memset(p, 0, sizeof *p);
	p->cylinders = cylinders;
	p->err = err;
	p->errlen = errlen;
	if (strlen(text) >= sizeof p->buf)
		return fp_fail(p, "a fault of at most %d characters",
		               FP_TEXT_MAX - 1);
	strcpy(p->buf, text);
	for (s = strtok_r(p->buf, " \t\r\n", &save); s != NULL;
	     s = strtok_r(NULL, " \t\r\n", &save)) {
		if (p->n == FP_MAX_WORDS)
			return fp_fail(p, "too many words in a fault");
		p->w[p->n++] = s;
	}
	return 0;
}

int
as_fault_parse(const char *text, int cylinders, double now, as_fault *out,
               char *err, size_t errlen)
{
	fp_words p;
	as_fault f;

	if (fp_split(&p, text, cylinders, err, errlen) != 0)
		return -1;
	if (p.n == 0)
		return fp_fail(&p, "no fault given; write KIND ARGS [at T | "
		               "after T | on EVENT [+ DELAY] | when COND] [for D]");
	if (strcmp(p.w[0], "crank-angle") == 0)
		return fp_fail(&p, "crank-angle is engine.crank_angle, a setting "
		               "of the next start, not a prepared fault");
	memset(&f, 0, sizeof f);
	f.trigger = AS_TRIG_NOW;
	if (fp_kind_args(&p, &f) != 0)
		return -1;
	if (p.i < p.n && !fp_is_keyword(p.w[p.i]))
		return fp_fail(&p, "%s: unexpected '%s'", p.w[0], p.w[p.i]);
	if (fp_trigger(&p, &f, now) != 0)
		return -1;
	if (as_fault_check(&f, cylinders, err, errlen) != 0)
		return -1;
	*out = f;
	return 0;
}

/* The trigger's values as a fault's are checked (faults.c checks an
 * engine's against its clock too). */
static int
fp_trigger_check(fp_words *p, const as_fault *f)
{
	if (!(f->duration >= 0.0 && f->duration <= 1e6))
		return fp_fail(p, "duration %g s is out of range; allowed 0 .. "
		               "1e+06 s", f->duration);
	if ((f->trigger == AS_TRIG_AT || f->trigger == AS_TRIG_ON) &&
	    !(f->at >= 0.0 && f->at <= 1e6))
		return fp_fail(p, "%s %g s is out of range; allowed 0 .. 1e+06 s",
		               f->trigger == AS_TRIG_AT ? "time" : "delay", f->at);
	if (f->trigger == AS_TRIG_WHEN)
		return faults_when_check(&f->when, p->err, p->errlen);
	return 0;
}

int
fault_parse_trigger(const char *text, double now, as_fault *out, char *err,
                    size_t errlen)
{
	fp_words p;
	as_fault f;

	if (fp_split(&p, text, 0, err, errlen) != 0)
		return -1;
	memset(&f, 0, sizeof f);
	f.trigger = AS_TRIG_NOW;
	if (fp_trigger(&p, &f, now) != 0 || fp_trigger_check(&p, &f) != 0)
		return -1;
	*out = f;
	return 0;
}

/* The shortest of %.15g .. %.17g that reads back as exactly v. */
static void
fp_number(double v, char *buf, size_t len)
{
	for (int prec = 15; prec <= 17; prec++) {
		snprintf(buf, len, "%.*g", prec, v);
		if (strtod(buf, NULL) == v)
			return;
	}
}

/* A speed in rpm when that text reads back exactly, else in rad/s. */
static void
fp_speed(double si, char *buf, size_t len)
{
	char num[40];
	double back;

	fp_number(si * 30.0 / AS_PI, num, sizeof num);
	snprintf(buf, len, "%s rpm", num);
	if (as_unit_parse(AS_QTY_SPEED, "rpm", buf, &back, NULL, 0) == 0 &&
	    back == si)
		return;
	fp_number(si, num, sizeof num);
	snprintf(buf, len, "%s rad/s", num);
}

/* "KIND 1,3,5": the kind's word and its cylinders. */
static int
fp_cyl_list(const as_fault *f, char *buf, size_t len)
{
	size_t used = (size_t)snprintf(buf, len, "%s",
	                               as_fault_kind_name(f->kind));
	int first = 1;

	for (int i = 0; i < 32; i++) {
		if (!(f->cylinders >> i & 1u))
			continue;
		used += (size_t)snprintf(buf + (used < len ? used : len),
		                         used < len ? len - used : 0, "%s%d",
		                         first ? " " : ",", i + 1);
		first = 0;
	}
	return (int)used;
}

static int
fp_args(const as_fault *f, char *buf, size_t len)
{
	char v[48];
	int used;

	fp_number(f->value, v, sizeof v);
	switch (f->kind) {
	case AS_FAULT_MISFIRE:
		return fp_cyl_list(f, buf, len);
	case AS_FAULT_FUEL_DELAY:
		used = fp_cyl_list(f, buf, len);
		return used + snprintf(buf + ((size_t)used < len ? (size_t)used :
		                       len), (size_t)used < len ?
		                       len - (size_t)used : 0, " %s s", v);
	case AS_FAULT_FRICTION:
		return snprintf(buf, len, "friction %s %s",
		                as_friction_term_name(f->term), v);
	case AS_FAULT_STARTER_WEAR:
		return snprintf(buf, len, "starter-wear %s", v);
	case AS_FAULT_VALVE_STUCK:
		return snprintf(buf, len, "valve stuck %s", f->value == 1.0 ?
		                "open" : f->value == 0.0 ? "closed" : v);
	case AS_FAULT_LEAK:
		if (f->term == 1 || f->term == 2)
			return snprintf(buf, len, "leak %s kg/s receiver %d", v,
			                f->term);
		return snprintf(buf, len, "leak %s kg/s", v);
	case AS_FAULT_IGNITION_DELAY:
		return snprintf(buf, len, "ignition-delay %s s", v);
	case AS_FAULT_SENSOR:
		if (f->term == AS_SENSOR_DROPOUT)
			return snprintf(buf, len, "sensor dropout");
		fp_speed(f->value, v, sizeof v);
		return snprintf(buf, len, "sensor %s %s",
		                as_sensor_fault_name(f->term), v);
	case AS_FAULT_ALLOCATION:
		return snprintf(buf, len, "allocation %s", v);
	default:
		return snprintf(buf, len, "?");
	}
}

/* The shortest text of v in unit (v / k of it) that the parser reads back
 * as exactly si: "120 rpm", not the "119.99999999999999 rpm" that
 * converting back gives.  0 when none of 1 .. 17 digits does. */
static int
fp_shortest(as_quantity q, const char *unit, double si, double k, char *buf,
            size_t len)
{
	double back;

	/* plain digits first ("100", not "1e+02"), an exponent only if need
	 * be */
	for (int sci = 0; sci < 2; sci++)
		for (int prec = 1; prec <= 17; prec++) {
			snprintf(buf, len, "%.*g %s", prec, si / k, unit);
			if ((strchr(buf, 'e') != NULL) != sci)
				continue;
			if (as_unit_parse(q, unit, buf, &back, NULL, 0) == 0 &&
			    back == si)
				return 1;
		}
	return 0;
}

/* A condition's speed in rpm, its pressure in bar, when some text reads
 * back exactly; else in SI, which always does. */
static void
fp_cond_speed(double si, char *buf, size_t len)
{
	char num[40];

	if (fp_shortest(AS_QTY_SPEED, "rpm", si, AS_RAD_S_PER_RPM, buf, len))
		return;
	fp_number(si, num, sizeof num);
	snprintf(buf, len, "%s rad/s", num);
}

static void
fp_pressure(double si, char *buf, size_t len)
{
	char num[40];

	if (fp_shortest(AS_QTY_PRESSURE, "bar", si, 1e5, buf, len))
		return;
	fp_number(si, num, sizeof num);
	snprintf(buf, len, "%s Pa", num);
}

/* One atom of a condition, in the words fp_atom reads. */
static int
fp_atom_format(const as_cond *c, char *buf, size_t len)
{
	char v[48];

	if (c->var == AS_CV_EVENT)
		return snprintf(buf, len, "event %s", as_event_name(c->ev));
	if ((int)c->var < 0 || c->var >= AS_CV_COUNT || (int)c->op < 0 ||
	    c->op >= AS_OP_COUNT)
		return snprintf(buf, len, "?");
	switch (c->var) {
	case AS_CV_TIME:
		fp_number(c->value, v, sizeof v - 2);
		strcat(v, " s");
		break;
	case AS_CV_SPEED:
		fp_cond_speed(c->value, v, sizeof v);
		break;
	case AS_CV_BOTTLE:
		fp_pressure(c->value, v, sizeof v);
		break;
	default:
		fp_number(c->value, v, sizeof v);
		break;
	}
	return snprintf(buf, len, "%s %s %s", as_cond_var_name(c->var),
	                as_cond_op_name(c->op), v);
}

int
as_fault_trigger_format(const as_fault *f, char *buf, size_t len)
{
	char a[40], atom[96];
	size_t used;
	int n;

	fp_number(f->at, a, sizeof a);
	switch (f->trigger) {
	case AS_TRIG_AT:
		return snprintf(buf, len, "at %s s", a);
	case AS_TRIG_ON:
		if (f->at > 0)
			return snprintf(buf, len, "on %s + %s s",
			                as_event_name(f->on), a);
		return snprintf(buf, len, "on %s", as_event_name(f->on));
	case AS_TRIG_WHEN:
		break;
	default:
		return snprintf(buf, len, "%s", "");
	}
	used = (size_t)snprintf(buf, len, "when");
	for (int i = 0; i < f->when.n && i < AS_COND_MAX; i++) {
		fp_atom_format(&f->when.atom[i], atom, sizeof atom);
		n = snprintf(buf + (used < len ? used : len), used < len ?
		             len - used : 0, "%s %s", i == 0 ? "" :
		             f->when.atom[i].or_before ? " or" : " and", atom);
		used += (size_t)(n > 0 ? n : 0);
	}
	if (f->when.every) {
		n = snprintf(buf + (used < len ? used : len), used < len ?
		             len - used : 0, " every");
		used += (size_t)(n > 0 ? n : 0);
	}
	return (int)used;
}

int
as_fault_format(const as_fault *f, char *buf, size_t len)
{
	char args[256], when[FP_TEXT_MAX], dur[48] = "", d[40];

	fp_args(f, args, sizeof args);
	as_fault_trigger_format(f, when, sizeof when);
	if (f->duration > 0) {
		fp_number(f->duration, d, sizeof d);
		snprintf(dur, sizeof dur, " for %s s", d);
	}
	return snprintf(buf, len, "%s%s%s%s", args, when[0] != '\0' ? " " : "",
	                when, dur);
}
