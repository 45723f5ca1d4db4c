/*
 * catalogue_csv.c - reading the starter catalogue CSV (torque and air flow
 * on a full speed x pressure grid, Eqs. 4.17-4.18) into an as_catalogue,
 * with a file:line message for every way the file can be wrong.
 */
#include "sim/catalogue_csv.h"

#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/units.h"

#define LINE_MAX_LEN 512
#define N_FIELDS 4

typedef struct csv_state {
	as_catalogue *t;     /* the table being built */
	const char *fname;
	int line;            /* current line, 1-based */
	int last_data_line;
	int have_header;
	int group;           /* pressure groups started so far */
	int in_group;        /* rows of the current group */
	char *err;
	size_t errlen;
} csv_state;

static int fail(csv_state *st, int line, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

static int fail(csv_state *st, int line, const char *fmt, ...)
{
	char msg[300];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	snprintf(st->err, st->errlen, "%s:%d: %s", st->fname, line, msg);
	return -1;
}

static double rpm_of(double rad_s)
{
	return rad_s * 60.0 / (2.0 * AS_PI);
}

/* Split on commas into trimmed fields; returns the field count (which may
 * exceed N_FIELDS: only the first N_FIELDS are kept). */
static int split(char *s, char *fields[N_FIELDS])
{
	int n = 0;

	for (;;) {
		char *comma = strchr(s, ',');
		if (comma)
			*comma = '\0';
		while (isspace((unsigned char)*s))
			s++;
		size_t k = strlen(s);
		while (k > 0 && isspace((unsigned char)s[k - 1]))
			s[--k] = '\0';
		if (n < N_FIELDS)
			fields[n] = s;
		n++;
		if (!comma)
			return n;
		s = comma + 1;
	}
}

static int parse_row(csv_state *st, char *s, double v[N_FIELDS])
{
	static const char *const what[N_FIELDS] = {
		"speed_rpm", "pressure_bar", "torque_Nm", "air_flow_kg_s"
	};
	char *f[N_FIELDS];
	int n = split(s, f);

	if (n != N_FIELDS)
		return fail(st, st->line, "ragged row: %d fields, expected %d (%s)",
		            n, N_FIELDS, CAT_CSV_HEADER);
	for (int i = 0; i < N_FIELDS; i++) {
		size_t used = unit_scan_number(f[i], &v[i]);
		if (used == 0 || f[i][used] != '\0')
			return fail(st, st->line, "field %d (%s) '%s' is not a number; "
			            "give a plain decimal number", i + 1, what[i], f[i]);
	}
	if (v[0] < 0)
		return fail(st, st->line, "speed %g rpm is negative; allowed >= 0",
		            v[0]);
	if (v[1] <= 0)
		return fail(st, st->line, "pressure %g bar is not above 0; give "
		            "gauge pressures above 0 bar", v[1]);
	if (v[2] < 0)
		return fail(st, st->line, "torque %g Nm is negative; allowed >= 0",
		            v[2]);
	if (v[3] < 0)
		return fail(st, st->line, "air flow %g kg/s is negative; allowed >= 0",
		            v[3]);
	return 0;
}

/* A group that ended (by a new pressure or the end of the file) must have
 * as many speeds as the first. */
static int close_group(csv_state *st, int line)
{
	as_catalogue *t = st->t;

	if (st->group == 1) {
		if (st->in_group < 2)
			return fail(st, line, "the group at %g bar has %d speed; "
			            "need at least 2", t->pressure[0] / 1e5,
			            st->in_group);
		t->n_speed = st->in_group;
		return 0;
	}
	if (st->in_group < t->n_speed)
		return fail(st, line, "the group at %g bar ends early: missing "
		            "speed %g rpm (every pressure needs the first group's "
		            "%d speeds)", t->pressure[st->group - 1] / 1e5,
		            rpm_of(t->speed[st->in_group]), t->n_speed);
	return 0;
}

static int open_group(csv_state *st, double p_si)
{
	as_catalogue *t = st->t;

	if (st->group > 0) {
		double prev = t->pressure[st->group - 1];
		if (p_si < prev)
			return fail(st, st->line, "pressure %g bar after %g bar; "
			            "pressure groups must ascend", p_si / 1e5,
			            prev / 1e5);
		if (close_group(st, st->line) < 0)
			return -1;
	}
	if (st->group >= AS_CAT_MAX_NODES)
		return fail(st, st->line, "too many pressures; at most %d",
		            AS_CAT_MAX_NODES);
	t->pressure[st->group++] = p_si;
	t->n_pressure = st->group;
	st->in_group = 0;
	return 0;
}

static int add_speed(csv_state *st, double w_si)
{
	as_catalogue *t = st->t;
	int i = st->in_group;

	if (st->group == 1) {
		if (i > 0 && !(w_si > t->speed[i - 1]))
			return fail(st, st->line, "speed %g rpm after %g rpm; speeds "
			            "must ascend strictly within a pressure group",
			            rpm_of(w_si), rpm_of(t->speed[i - 1]));
		if (i >= AS_CAT_MAX_NODES)
			return fail(st, st->line, "too many speeds; at most %d",
			            AS_CAT_MAX_NODES);
		t->speed[i] = w_si;
		return 0;
	}
	if (i >= t->n_speed)
		return fail(st, st->line, "the group at %g bar has more than the "
		            "first group's %d speeds", t->pressure[st->group - 1] / 1e5,
		            t->n_speed);
	if (w_si != t->speed[i])
		return fail(st, st->line, "speed %g rpm where the first group has "
		            "%g rpm; every pressure needs the same speeds",
		            rpm_of(w_si), rpm_of(t->speed[i]));
	return 0;
}

static int data_row(csv_state *st, char *s)
{
	double v[N_FIELDS];

	if (parse_row(st, s, v) < 0)
		return -1;
	double w = U_RPM(v[0]), p = U_BAR(v[1]);
	if (st->group == 0 || p != st->t->pressure[st->group - 1])
		if (open_group(st, p) < 0)
			return -1;
	if (add_speed(st, w) < 0)
		return -1;
	int cell = (st->group - 1) * AS_CAT_MAX_NODES + st->in_group;
	/* Stride AS_CAT_MAX_NODES while n_speed is not known yet; pack()
	 * moves the rows together at the end. */
	st->t->torque[cell] = v[2];
	st->t->flow[cell] = v[3];
	st->in_group++;
	st->last_data_line = st->line;
	return 0;
}

static int one_line(csv_state *st, char *s)
{
	while (isspace((unsigned char)*s))
		s++;
	size_t k = strlen(s);
	while (k > 0 && isspace((unsigned char)s[k - 1]))
		s[--k] = '\0';
	if (*s == '\0' || *s == '#')
		return 0;
	if (!st->have_header) {
		if (strcmp(s, CAT_CSV_HEADER) != 0)
			return fail(st, st->line, "header '%.60s' is wrong; expected "
			            "'%s'", s, CAT_CSV_HEADER);
		st->have_header = 1;
		return 0;
	}
	return data_row(st, s);
}

/* Row ip moves from ip * AS_CAT_MAX_NODES to ip * n_speed: never forward,
 * so ascending order copies in place. */
static void pack(as_catalogue *t)
{
	for (int ip = 0; ip < t->n_pressure; ip++)
		for (int is = 0; is < t->n_speed; is++) {
			int from = ip * AS_CAT_MAX_NODES + is;
			int to = ip * t->n_speed + is;
			t->torque[to] = t->torque[from];
			t->flow[to] = t->flow[from];
		}
}

static int finish(csv_state *st)
{
	char msg[200];

	if (!st->have_header)
		return fail(st, st->line > 0 ? st->line : 1, "empty catalogue; "
		            "expected the header '%s' and rows", CAT_CSV_HEADER);
	if (st->group == 0)
		return fail(st, st->line, "no data rows; need at least 2 speeds at "
		            "each of at least 2 pressures");
	if (close_group(st, st->last_data_line) < 0)
		return -1;
	if (st->group < 2)
		return fail(st, st->last_data_line, "only one pressure (%g bar); "
		            "need at least 2", st->t->pressure[0] / 1e5);
	pack(st->t);
	if (cat_validate(st->t, msg, sizeof msg) < 0)
		return fail(st, st->last_data_line, "%s", msg);
	cat_prepare(st->t);
	return 0;
}

int cat_csv_parse(const char *text, const char *fname, as_catalogue *c,
                  char *err, size_t errlen)
{
	char buf[LINE_MAX_LEN];
	csv_state st = { NULL, fname ? fname : "catalogue", 0, 0, 0, 0, 0,
	                 err, errlen };
	unit_locale l;
	int rc = 0;

	st.t = calloc(1, sizeof *st.t);
	if (!st.t) {
		snprintf(err, errlen, "%s: out of memory", st.fname);
		return -1;
	}
	unit_locale_push(&l); /* %g in messages */
	for (const char *s = text ? text : ""; *s && rc == 0;) {
		const char *nl = strchr(s, '\n');
		size_t n = nl ? (size_t)(nl - s) : strlen(s);
		st.line++;
		if (n >= sizeof buf) {
			rc = fail(&st, st.line, "line too long; at most %d characters",
			          LINE_MAX_LEN - 1);
			break;
		}
		memcpy(buf, s, n);
		buf[n] = '\0';
		rc = one_line(&st, buf);
		s += nl ? n + 1 : n;
	}
	if (rc == 0)
		rc = finish(&st);
	if (rc == 0)
		*c = *st.t;
	unit_locale_pop(&l);
	free(st.t);
	return rc;
}
