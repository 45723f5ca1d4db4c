/*
 * class_rules.c - the rule set as a value: its default ("DNV/IACS"), the
 * [rules] key of each number, one key's value read from text, and the
 * set written back as a [rules] section.
 *
 * Every number carries the source it is taken from, as text, so that the
 * table names it beside the requirement; the default sources name the
 * rule at the level we are sure of (README, "The class rules": the
 * society's part and chapter, the IACS unified requirement, the SOLAS
 * regulation), not clause numbers.
 */
#include "airstart/rules.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "airstart/params.h"
#include "airstart/words.h"
#include "sim/class_rules_impl.h"
#include "sim/units.h"

#define SRC_DNV "DNV Pt.4 Ch.6 (starting air)"
#define SRC_M61 "IACS UR M61; " SRC_DNV

/* The kind of number a key takes, and its range in SI. */
typedef struct rule_def {
	const char *key;
	rk_kind kind;
	double min, max;
	double def;
	const char *def_source;
} rule_def;

static const rule_def defs[AS_RULE_COUNT_] = {
	[AS_RULE_GENSET] = { "starts.genset", RK_COUNT, 0, 1000, 3,
	    SRC_DNV ", generator sets" },
	[AS_RULE_REVERSIBLE] = { "starts.reversible", RK_COUNT, 0, 1000, 12,
	    SRC_M61 },
	[AS_RULE_CLUTCHED] = { "starts.clutched", RK_COUNT, 0, 1000, 6,
	    SRC_M61 },
	[AS_RULE_MULTI_PER_ENGINE] = { "starts.multi_per_engine", RK_COUNT, 0,
	    1000, 3, SRC_DNV ", multi-engine propulsion" },
	[AS_RULE_MULTI_MIN] = { "starts.multi_min", RK_COUNT, 0, 1000, 12,
	    SRC_DNV ", multi-engine propulsion" },
	[AS_RULE_MULTI_MAX] = { "starts.multi_max", RK_COUNT, 0, 1000, 18,
	    SRC_DNV ", multi-engine propulsion" },
	[AS_RULE_EMERGENCY] = { "starts.emergency", RK_COUNT, 0, 1000, 3,
	    "SOLAS II-1 Reg.44; " SRC_DNV ", own receiver" },
	[AS_RULE_RECEIVERS_MIN] = { "receivers.min", RK_COUNT, 0, 100, 2,
	    SRC_M61 },
	/* "about the same size": README, "The class rules" */
	[AS_RULE_RECEIVERS_TOL] = { "receivers.tolerance", RK_FRACTION, 0, 1,
	    0.10, "airstart's reading of 'about equal' (README)" },
	[AS_RULE_COMPRESSORS_MIN] = { "compressors.min", RK_COUNT, 0, 100, 2,
	    SRC_M61 },
	[AS_RULE_CHARGE_TIME] = { "charge.time", RK_TIME, 1, 1e6, 3600,
	    SRC_M61 },
};

void as_rules_default(as_rules *r)
{
	memset(r, 0, sizeof *r);
	snprintf(r->name, sizeof r->name, "%s", "DNV/IACS");
	for (int i = 0; i < AS_RULE_COUNT_; i++) {
		r->value[i] = defs[i].def;
		snprintf(r->source[i], sizeof r->source[i], "%s",
		         defs[i].def_source);
	}
}

const char *as_rules_key(as_rule_id id)
{
	return id >= 0 && id < AS_RULE_COUNT_ ? defs[id].key : NULL;
}

rk_kind rules_kind(as_rule_id id)
{
	return defs[id].kind;
}

/* The id of key (exact), its source key (*is_source = 1), or -1. */
int rules_find(const char *key, int *is_source)
{
	size_t n = strlen(key);

	*is_source = 0;
	for (int i = 0; i < AS_RULE_COUNT_; i++) {
		size_t k = strlen(defs[i].key);
		if (strcmp(key, defs[i].key) == 0)
			return i;
		if (n == k + 7 && strncmp(key, defs[i].key, k) == 0 &&
		    strcmp(key + k, ".source") == 0) {
			*is_source = 1;
			return i;
		}
	}
	return -1;
}

/* The known key nearest to key, for "did you mean" (sources too). */
const char *rules_suggest(const char *key, char *buf, size_t len)
{
	int best = -1, best_d = 0;
	int src = 0;

	for (int i = 0; i < 2 * AS_RULE_COUNT_ + 1; i++) {
		char cand[80];
		if (i == 2 * AS_RULE_COUNT_)
			snprintf(cand, sizeof cand, "name");
		else
			snprintf(cand, sizeof cand, "%s%s", defs[i / 2].key,
			         i % 2 ? ".source" : "");
		int d = as_edit_distance(key, cand);
		if (best < 0 || d < best_d) {
			best = i;
			best_d = d;
			src = i % 2;
		}
	}
	if (best == 2 * AS_RULE_COUNT_)
		snprintf(buf, len, "name");
	else
		snprintf(buf, len, "%s%s", defs[best / 2].key,
		         src ? ".source" : "");
	return buf;
}

/* A count: a whole number, then nothing or one word ("3 starts"). */
static int parse_count(const char *key, const char *text, double *v,
                       char *err, size_t errlen)
{
	const char *s = text;
	double x;

	while (*s == ' ' || *s == '\t')
		s++;
	size_t n = unit_scan_number(s, &x);
	if (n == 0 || x != floor(x)) {
		snprintf(err, errlen, "%s: '%s' is not a whole number (e.g. 3 or "
		         "3 starts)", key, text);
		return -1;
	}
	s += n;
	while (*s == ' ' || *s == '\t')
		s++;
	for (; *s; s++)
		if (!((*s >= 'a' && *s <= 'z') || *s == ' ' || *s == '\t')) {
			snprintf(err, errlen, "%s: junk after the number in '%s'",
			         key, text);
			return -1;
		}
	*v = x;
	return 0;
}

static int parse_number(as_rule_id id, const char *text, double *v,
                        char *err, size_t errlen)
{
	const char *key = defs[id].key;

	switch (defs[id].kind) {
	case RK_COUNT:
		return parse_count(key, text, v, err, errlen);
	case RK_FRACTION:
		return unit_parse_named(AS_QTY_FRACTION, "-", key, text, v, err,
		                        errlen);
	case RK_TIME:
		return unit_parse_named(AS_QTY_TIME, "h", key, text, v, err,
		                        errlen);
	}
	return -1;
}

static void range_text(as_rule_id id, double si, char *buf, size_t len)
{
	switch (defs[id].kind) {
	case RK_COUNT:
		snprintf(buf, len, "%.0f", si);
		break;
	case RK_FRACTION:
		snprintf(buf, len, "%g %%", si * 100.0);
		break;
	case RK_TIME:
		snprintf(buf, len, "%g h", si / 3600.0);
		break;
	}
}

static int set_number(as_rules *r, as_rule_id id, const char *value,
                      char *err, size_t errlen)
{
	char lo[32], hi[32];
	double v;

	if (parse_number(id, value, &v, err, errlen) < 0)
		return -1;
	if (!(v >= defs[id].min && v <= defs[id].max)) {
		range_text(id, defs[id].min, lo, sizeof lo);
		range_text(id, defs[id].max, hi, sizeof hi);
		snprintf(err, errlen, "%s: '%s' is out of range; give %s to %s",
		         defs[id].key, value, lo, hi);
		return -1;
	}
	r->value[id] = v;
	return 0;
}

static int set_text(char *dst, size_t cap, const char *key,
                    const char *value, char *err, size_t errlen)
{
	if (value[0] == '\0' || strlen(value) >= cap) {
		snprintf(err, errlen, "%s: give a text of 1 to %d characters",
		         key, (int)cap - 1);
		return -1;
	}
	/* what a [rules] line could not carry back (as_rules_write) */
	for (const char *c = value; *c; c++)
		if (*c == '\n' || ((*c == '#' || *c == ';') && c > value &&
		                   (c[-1] == ' ' || c[-1] == '\t'))) {
			snprintf(err, errlen, "%s: a text of one line without "
			         "' #' or ' ;' (which begin a comment)", key);
			return -1;
		}
	memcpy(dst, value, strlen(value) + 1);
	return 0;
}

int as_rules_set(as_rules *r, const char *key, const char *value,
                 char *err, size_t errlen)
{
	char near[80];
	int is_source;

	if (!value)
		value = "";
	if (strcmp(key, "name") == 0)
		return set_text(r->name, sizeof r->name, key, value, err, errlen);
	int id = rules_find(key, &is_source);
	if (id < 0) {
		snprintf(err, errlen, "unknown key '%s' in [rules]; did you mean "
		         "'%s'?", key, rules_suggest(key, near, sizeof near));
		return -1;
	}
	if (is_source)
		return set_text(r->source[id], sizeof r->source[id], key, value,
		                err, errlen);
	return set_number(r, id, value, err, errlen);
}

int rules_validate(const as_rules *r, char *err, size_t errlen)
{
	if (r->value[AS_RULE_MULTI_MIN] > r->value[AS_RULE_MULTI_MAX]) {
		snprintf(err, errlen, "starts.multi_min (%.0f) is above "
		         "starts.multi_max (%.0f)", r->value[AS_RULE_MULTI_MIN],
		         r->value[AS_RULE_MULTI_MAX]);
		return -1;
	}
	return 0;
}

/* One number as as_rules_set reads it back exactly (a count whole, the
 * others by the shortest text strtod returns to the same double). */
static void number_text(as_rule_id id, double v, char *buf, size_t len)
{
	char num[40];

	switch (defs[id].kind) {
	case RK_COUNT:
		snprintf(buf, len, "%.0f", v);
		return;
	case RK_FRACTION:
		unit_shortest(v, num, sizeof num);
		snprintf(buf, len, "%s", num);
		return;
	case RK_TIME:
		unit_shortest(v, num, sizeof num);
		snprintf(buf, len, "%s s", num);
		return;
	}
}

size_t as_rules_write(const as_rules *r, char *buf, size_t len)
{
	as_rules d;
	size_t at = 0;
	char num[48];
	unit_locale loc;

	as_rules_default(&d);
	unit_locale_push(&loc);
	at += rules_put(buf, len, at, "[rules]\nname = %s\n", r->name);
	for (int i = 0; i < AS_RULE_COUNT_; i++) {
		if (r->value[i] != d.value[i]) {
			number_text(i, r->value[i], num, sizeof num);
			at += rules_put(buf, len, at, "%s = %s\n", defs[i].key, num);
		}
		if (strcmp(r->source[i], d.source[i]) != 0)
			at += rules_put(buf, len, at, "%s.source = %s\n",
			                defs[i].key, r->source[i]);
	}
	unit_locale_pop(&loc);
	return at;
}
