/*
 * class_rules_check.c - the table of a plant's requirements beside its
 * simulated figures: a line per engine (consecutive starts), the plant's
 * total, the receivers (count, sizes), the compressors (count, charge
 * time) and the emergency generator's air apart; pass or fail per line,
 * and the margin in the line's unit.
 *
 * A line decides on the exact numbers; its numbers are kept in the unit
 * it prints in (starts, receivers, %, min), so every view shows the one
 * verdict and the one margin.
 */
#include "airstart/rules.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sim/class_rules_impl.h"

static const char *const role_words[AS_ROLE_COUNT] = {
	[AS_ROLE_GENSET] = "generator set",
	[AS_ROLE_PROP_REVERSIBLE] = "reversible prop.",
	[AS_ROLE_PROP_CLUTCHED] = "clutched prop.",
	[AS_ROLE_EMERGENCY] = "emergency gen.",
};

static const char *const verdict_names[] = {
	[AS_RULE_PASS] = "pass", [AS_RULE_FAIL] = "fail",
	[AS_RULE_UNKNOWN] = "n/a",
};

const char *as_rule_verdict_name(as_rule_verdict v)
{
	return (unsigned)v <= AS_RULE_UNKNOWN ? verdict_names[v] : NULL;
}

static as_rule_line *add_line(as_rules_table *t, const as_rules *r,
                              as_rule_id id, as_rule_cmp cmp,
                              const char *unit, int decimals)
{
	as_rule_line *l = &t->line[t->n++];

	memset(l, 0, sizeof *l);
	l->rule = id;
	l->engine = -1;
	l->cmp = cmp;
	l->unit = unit;
	l->decimals = decimals;
	snprintf(l->source, sizeof l->source, "%s", r->source[id]);
	return l;
}

/* The verdict and margin from required and figure (NAN: unknown). */
static void judge(as_rule_line *l, double required, double figure)
{
	l->required = required;
	l->figure = figure;
	if (isnan(figure)) {
		l->margin = NAN;
		l->verdict = AS_RULE_UNKNOWN;
		return;
	}
	l->margin = l->cmp == AS_RULE_AT_LEAST ? figure - required
	                                       : required - figure;
	l->verdict = l->margin >= 0 ? AS_RULE_PASS : AS_RULE_FAIL;
}

static double starts_figure(const as_rules_figures *f, int i)
{
	if (!f || !f->starts || f->starts[i] < 0)
		return NAN;
	return f->starts[i];
}

/* The rule that sets an engine's count. */
static as_rule_id engine_rule(as_plant_role role, int multi)
{
	switch (role) {
	case AS_ROLE_GENSET: return AS_RULE_GENSET;
	case AS_ROLE_EMERGENCY: return AS_RULE_EMERGENCY;
	case AS_ROLE_PROP_REVERSIBLE:
		return multi ? AS_RULE_MULTI_PER_ENGINE : AS_RULE_REVERSIBLE;
	default:
		return multi ? AS_RULE_MULTI_PER_ENGINE : AS_RULE_CLUTCHED;
	}
}

static void engine_lines(const as_rules *r, const as_rules_plant *p,
                         const as_rules_figures *f, const int *need,
                         as_rules_table *t)
{
	for (int i = 0; i < p->n_engines; i++) {
		as_plant_role role = p->roles[i];
		as_rule_line *l = add_line(t, r, engine_rule(role, t->need.multi),
		                           AS_RULE_AT_LEAST, "starts", 0);
		char num[24];
		const char *name = p->names && p->names[i] ? p->names[i] : NULL;
		if (!name) {
			snprintf(num, sizeof num, "engine %d", i + 1);
			name = num;
		}
		snprintf(l->what, sizeof l->what, "%.32s (%s)", name,
		         role_words[role]);
		l->engine = i;
		judge(l, need[i], starts_figure(f, i));
	}
}

static void plant_total_line(const as_rules *r, const as_rules_figures *f,
                             as_rules_table *t)
{
	const as_rules_need *nd = &t->need;
	as_rule_id id = nd->multi ? AS_RULE_MULTI_MIN : AS_RULE_GENSET;
	as_rule_line *l;

	if (nd->n_prop == 1)  /* the one propulsion engine's own rule */
		for (int i = 0; i < t->n; i++)
			if (t->line[i].rule == AS_RULE_REVERSIBLE ||
			    t->line[i].rule == AS_RULE_CLUTCHED)
				id = t->line[i].rule;
	l = add_line(t, r, id, AS_RULE_AT_LEAST, "starts", 0);
	snprintf(l->what, sizeof l->what, "plant (worst order)");
	judge(l, nd->main_total,
	      f && f->plant_starts >= 0 ? f->plant_starts : NAN);
}

static void receiver_lines(const as_rules *r, const as_rules_plant *p,
                           as_rules_table *t)
{
	double lo = 0, hi = 0;
	int n = 0, n_em = 0;
	as_rule_line *l;

	for (int i = 0; i < p->n_receivers; i++) {
		double v = p->receivers[i].volume;
		if (p->receivers[i].emergency) {
			n_em++;
			continue;
		}
		lo = n == 0 || v < lo ? v : lo;
		hi = n == 0 || v > hi ? v : hi;
		n++;
	}
	l = add_line(t, r, AS_RULE_RECEIVERS_MIN, AS_RULE_AT_LEAST,
	             "receivers", 0);
	snprintf(l->what, sizeof l->what, "main receivers");
	judge(l, r->value[AS_RULE_RECEIVERS_MIN], n);
	if (n >= 2) {
		const double two[2] = { lo, hi };
		l = add_line(t, r, AS_RULE_RECEIVERS_TOL, AS_RULE_AT_MOST, "%", 1);
		snprintf(l->what, sizeof l->what, "receiver sizes %.3g-%.3g m3",
		         lo, hi);
		judge(l, 100.0 * r->value[AS_RULE_RECEIVERS_TOL],
		      100.0 * as_rules_size_spread(two, 2));
	}
	if (t->need.n_emergency > 0) {
		l = add_line(t, r, AS_RULE_EMERGENCY, AS_RULE_AT_LEAST,
		             "receivers", 0);
		snprintf(l->what, sizeof l->what, "emergency own receivers");
		judge(l, 1, n_em);
	}
}

static void compressor_lines(const as_rules *r, const as_rules_plant *p,
                             as_rules_table *t)
{
	int n = 0;
	as_rule_line *l;

	for (int i = 0; i < p->n_compressors; i++)
		n += !p->compressors[i].emergency;
	l = add_line(t, r, AS_RULE_COMPRESSORS_MIN, AS_RULE_AT_LEAST,
	             "compressors", 0);
	snprintf(l->what, sizeof l->what, "main compressors");
	judge(l, r->value[AS_RULE_COMPRESSORS_MIN], n);
	l = add_line(t, r, AS_RULE_CHARGE_TIME, AS_RULE_AT_MOST, "min", 1);
	snprintf(l->what, sizeof l->what, "charge from atmospheric");
	double s = as_rules_charge_time(p);
	judge(l, r->value[AS_RULE_CHARGE_TIME] / 60.0,
	      s >= 0 ? s / 60.0 : INFINITY);
}

/* A plant the table can be made of, or -1 with the message. */
static int plant_ok(const as_rules_plant *p, char *err, size_t errlen)
{
	if (p->n_engines < 0 || p->n_engines > AS_RULES_ENGINES_MAX ||
	    (p->n_engines > 0 && !p->roles)) {
		snprintf(err, errlen, "a plant of 0 to %d engines",
		         AS_RULES_ENGINES_MAX);
		return -1;
	}
	if (p->n_receivers < 0 || p->n_compressors < 0 ||
	    (p->n_receivers > 0 && !p->receivers) ||
	    (p->n_compressors > 0 && !p->compressors)) {
		snprintf(err, errlen, "the plant's receivers or compressors are "
		         "missing");
		return -1;
	}
	for (int i = 0; i < p->n_receivers; i++)
		if (!(p->receivers[i].volume > 0) ||
		    !(p->receivers[i].p_full > 0)) {
			snprintf(err, errlen, "receiver %d: its volume and full "
			         "pressure must be > 0 (m3, Pa gauge)", i + 1);
			return -1;
		}
	return 0;
}

int as_rules_check(const as_rules *r, const as_rules_plant *p,
                   const as_rules_figures *f, as_rules_table *t,
                   char *err, size_t errlen)
{
	int need[AS_RULES_ENGINES_MAX];

	memset(t, 0, sizeof *t);
	if (plant_ok(p, err, errlen) < 0)
		return -1;
	if (as_rules_starts_needed(r, p->roles, p->n_engines, need,
	                           &t->need) < 0) {
		snprintf(err, errlen, "an engine's role is none of the four");
		return -1;
	}
	snprintf(t->rules_name, sizeof t->rules_name, "%s", r->name);
	engine_lines(r, p, f, need, t);
	if (t->need.main_total > 0)
		plant_total_line(r, f, t);
	receiver_lines(r, p, t);
	compressor_lines(r, p, t);
	for (int i = 0; i < t->n; i++) {
		t->passed += t->line[i].verdict == AS_RULE_PASS;
		t->failed += t->line[i].verdict == AS_RULE_FAIL;
		t->unknown += t->line[i].verdict == AS_RULE_UNKNOWN;
	}
	return 0;
}
