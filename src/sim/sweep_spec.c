/*
 * sweep_spec.c - what a sweep varies: parsing "NAME=SPEC" (grid, list,
 * uniform, normal) into SI values checked against the parameter table, and
 * the values of one row (its grid point and its draws).
 */
#include "sim/sweep_impl.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/campaign_impl.h"
#include "sim/param_check.h"
#include "sim/param_table.h"
#include "sim/rng.h"
#include "sim/scenario_impl.h"

typedef struct spec_text {
	char name[64];
	char body[256];   /* the spec without the trailing unit */
	char unit[32];    /* unit for bare numbers ("" : display unit) */
} spec_text;

static char *
spec_trim(char *s)
{
	char *e;

	while (isspace((unsigned char)*s))
		s++;
	e = s + strlen(s);
	while (e > s && isspace((unsigned char)e[-1]))
		*--e = '\0';
	return s;
}

/* A trailing word that names a unit rather than a value: it follows a
 * blank and starts with a letter or '%', and holds none of the spec's own
 * punctuation. */
static int
spec_split_unit(char *body, char *unit, size_t len)
{
	char *sp = strrchr(body, ' '), *w;

	if (sp == NULL)
		sp = strrchr(body, '\t');
	if (sp == NULL)
		return 0;
	w = sp + 1;
	if (!(isalpha((unsigned char)*w) || *w == '%') ||
	    strpbrk(w, "(),.") != NULL || strlen(w) >= len)
		return 0;
	snprintf(unit, len, "%s", w);
	*sp = '\0';
	spec_trim(body);
	return 1;
}

static int
spec_split(const char *spec, spec_text *t, char *err, size_t errlen)
{
	const char *eq = strchr(spec, '=');
	char buf[256], *name, *body;

	memset(t, 0, sizeof *t);
	if (eq == NULL || strlen(spec) >= sizeof buf) {
		snprintf(err, errlen, "sweep: '%s': give PARAM=SPEC, for example "
		         "tank.pressure=15..30/6", spec);
		return -1;
	}
	snprintf(buf, sizeof buf, "%s", spec);
	buf[eq - spec] = '\0';
	name = spec_trim(buf);
	body = spec_trim(buf + (eq - spec) + 1);
	if (*name == '\0' || *body == '\0' || strlen(name) >= sizeof t->name) {
		snprintf(err, errlen, "sweep: '%s': give PARAM=SPEC", spec);
		return -1;
	}
	snprintf(t->name, sizeof t->name, "%s", name);
	snprintf(t->body, sizeof t->body, "%s", body);
	return 0;
}

/* A number with an optional unit, in SI; bare numbers in t->unit or the
 * display unit. */
static int
spec_number(const sweep_param *p, const spec_text *t, const char *text,
            double *si, char *err, size_t errlen)
{
	char why[256];
	const char *unit = t->unit[0] ? t->unit : p->info->unit;

	if (as_unit_parse(p->info->qty, unit, text, si, why, sizeof why) != 0) {
		snprintf(err, errlen, "sweep: %s: %s", p->info->name, why);
		return -1;
	}
	if (p->info->qty == AS_QTY_COUNT)
		*si = round(*si);
	return 0;
}

/* A difference (a standard deviation): the value minus the zero of the
 * same unit, so that offset units (degC) give a width, not a level. */
static int
spec_width(const sweep_param *p, const spec_text *t, const char *text,
           double *si, char *err, size_t errlen)
{
	char zero[64];
	double v, z;
	const char *u = text;

	while (*u != '\0' && (isdigit((unsigned char)*u) ||
	                      strchr("+-.eE ", *u) != NULL))
		u++;
	snprintf(zero, sizeof zero, "0%s", u);
	if (spec_number(p, t, text, &v, err, errlen) != 0 ||
	    spec_number(p, t, zero, &z, err, errlen) != 0)
		return -1;
	*si = v - z;
	return 0;
}

int
sweep_set_param(as_scenario *sc, const sweep_param *p, double si,
                int pick, char *err, size_t errlen)
{
	char text[64];

	if (!p->numeric)
		return scenario_set_text(sc, p->info->name, p->word[pick], 0, err,
		                         errlen);
	/* text that reads back as exactly si */
	if (param_format_exact(p->info, si, text, sizeof text) != 0) {
		snprintf(err, errlen, "%s: not a numeric parameter", p->info->name);
		return -1;
	}
	return scenario_set_text(sc, p->info->name, text, 0, err, errlen);
}

int
sweep_check_row(const as_scenario *sc, char *err, size_t errlen)
{
	const as_param_info *names[PARAM_CHECK_NAMES + 1];

	return params_check(&sc->p, names, err, errlen);
}

/* Every grid and list value must be one `set' takes: try it on a copy.
 * How values of several parameters fit together is each row's to check,
 * once all of its values are set. */
static int
spec_check(const as_sweep *sw, const sweep_param *p, char *err,
           size_t errlen)
{
	as_scenario *sc = as_scenario_dup(sw->base);
	char why[256];
	int i, rc = 0;

	if (sc == NULL) {
		snprintf(err, errlen, "sweep: out of memory");
		return -1;
	}
	for (i = 0; i < p->n && rc == 0; i++)
		rc = sweep_set_param(sc, p, p->numeric ? p->si[i] : 0.0, i, why,
		                     sizeof why);
	if (rc != 0)
		snprintf(err, errlen, "sweep: %s", why);
	as_scenario_free(sc);
	return rc;
}

/* "uniform(A,B)" or "normal(MU,SD)": the two arguments, or 0. */
static int
spec_function(char *body, const char *fn, char **a, char **b)
{
	size_t n = strlen(fn), len = strlen(body);
	char *comma;

	if (strncmp(body, fn, n) != 0 || body[n] != '(' || len < n + 2 ||
	    body[len - 1] != ')')
		return 0;
	body[len - 1] = '\0';
	comma = strchr(body + n + 1, ',');
	if (comma == NULL)
		return -1;
	*comma = '\0';
	*a = spec_trim(body + n + 1);
	*b = spec_trim(comma + 1);
	return 1;
}

static int
spec_distribution(sweep_param *p, spec_text *t, char *err, size_t errlen)
{
	char *a, *b;
	int u = spec_function(t->body, "uniform", &a, &b), nrm = 0;

	if (u == 0)
		nrm = spec_function(t->body, "normal", &a, &b);
	if (u == 0 && nrm == 0)
		return 0;
	if (u < 0 || nrm < 0) {
		snprintf(err, errlen, "sweep: %s: give uniform(A,B) or "
		         "normal(MU,SD)", p->info->name);
		return -1;
	}
	if (!p->numeric) {
		snprintf(err, errlen, "sweep: %s takes words; give a list",
		         p->info->name);
		return -1;
	}
	p->kind = u > 0 ? SWEEP_UNIFORM : SWEEP_NORMAL;
	if (spec_number(p, t, a, &p->a, err, errlen) != 0 ||
	    (u > 0 ? spec_number(p, t, b, &p->b, err, errlen)
	           : spec_width(p, t, b, &p->b, err, errlen)) != 0)
		return -1;
	if ((u > 0 && !(p->a <= p->b)) || (nrm > 0 && !(p->b >= 0))) {
		snprintf(err, errlen, "sweep: %s: %s", p->info->name,
		         u > 0 ? "uniform(A,B) needs A <= B"
		               : "normal(MU,SD) needs SD >= 0");
		return -1;
	}
	if (p->a < p->info->min || p->a > p->info->max ||
	    (u > 0 && (p->b < p->info->min || p->b > p->info->max))) {
		snprintf(err, errlen, "sweep: %s: %s outside the parameter's "
		         "range (see 'show %s')", p->info->name,
		         u > 0 ? "a bound is" : "the mean is", p->info->name);
		return -1;
	}
	return 1;
}

static int
spec_grid(sweep_param *p, spec_text *t, char *err, size_t errlen)
{
	char *dots = strstr(t->body, ".."), *slash, *end;
	double a, b;
	long n;

	if (dots == NULL)
		return 0;
	slash = strrchr(dots, '/');
	if (!p->numeric || slash == NULL) {
		snprintf(err, errlen, "sweep: %s: a grid is A..B/N (N points, "
		         "both ends included) of a numeric parameter",
		         p->info->name);
		return -1;
	}
	*dots = '\0';
	*slash = '\0';
	n = strtol(slash + 1, &end, 10);
	if (end == slash + 1 || *spec_trim(end) != '\0' || n < 1 ||
	    n > SWEEP_MAX_VALUES) {
		snprintf(err, errlen, "sweep: %s: the point count after '/' must "
		         "be 1 to %d", p->info->name, SWEEP_MAX_VALUES);
		return -1;
	}
	if (spec_number(p, t, spec_trim(t->body), &a, err, errlen) != 0 ||
	    spec_number(p, t, spec_trim(dots + 2), &b, err, errlen) != 0)
		return -1;
	p->kind = SWEEP_GRID;
	p->n = (int)n;
	p->si = calloc((size_t)n, sizeof p->si[0]);
	if (p->si == NULL) {
		snprintf(err, errlen, "sweep: out of memory");
		return -1;
	}
	for (long i = 0; i < n; i++) {
		/* the ends exactly, as given */
		p->si[i] = n == 1 ? a : i == n - 1 ? b :
		           a + (b - a) * (double)i / (double)(n - 1);
		if (p->info->qty == AS_QTY_COUNT)
			p->si[i] = round(p->si[i]);
	}
	return 1;
}

static int
spec_list(sweep_param *p, spec_text *t, char *err, size_t errlen)
{
	char *item, *save = NULL;
	int n = 1;

	for (const char *c = t->body; *c != '\0'; c++)
		n += *c == ',';
	p->kind = SWEEP_LIST;
	if (p->numeric)
		p->si = calloc((size_t)n, sizeof p->si[0]);
	else
		p->word = calloc((size_t)n, sizeof p->word[0]);
	if (p->si == NULL && p->word == NULL) {
		snprintf(err, errlen, "sweep: out of memory");
		return -1;
	}
	for (item = strtok_r(t->body, ",", &save); item != NULL;
	     item = strtok_r(NULL, ",", &save)) {
		item = spec_trim(item);
		if (*item == '\0')
			continue;
		if (p->numeric) {
			if (spec_number(p, t, item, &p->si[p->n], err,
			                errlen) != 0)
				return -1;
		} else if (strlen(item) >= SWEEP_WORD) {
			snprintf(err, errlen, "sweep: %s: '%s' is too long",
			         p->info->name, item);
			return -1;
		} else {
			snprintf(p->word[p->n], SWEEP_WORD, "%s", item);
		}
		p->n++;
	}
	if (p->n == 0) {
		snprintf(err, errlen, "sweep: %s: no values", p->info->name);
		return -1;
	}
	return 1;
}

static void
spec_param_free(sweep_param *p)
{
	free(p->si);
	free(p->word);
	memset(p, 0, sizeof *p);
}

as_sweep *
as_sweep_new(const as_scenario *sc)
{
	as_sweep *sw = calloc(1, sizeof *sw);

	if (sw == NULL)
		return NULL;
	sw->base = as_scenario_dup(sc);
	if (sw->base == NULL) {
		free(sw);
		return NULL;
	}
	sw->repeat = 1;
	sw->seed = 1;
	sw->shard_k = sw->shard_n = 1;
	as_campaign_opts_default(&sw->co);
	return sw;
}

void
as_sweep_free(as_sweep *sw)
{
	if (sw == NULL)
		return;
	sweep_rows_free(sw);
	for (int i = 0; i < sw->nparams; i++)
		spec_param_free(&sw->par[i]);
	as_scenario_free(sw->base);
	free(sw);
}

int
as_sweep_add(as_sweep *sw, const char *spec, char *err, size_t errlen)
{
	sweep_param p;
	spec_text t;
	int rc;

	if (spec_split(spec, &t, err, errlen) != 0)
		return -1;
	if (strchr(spec, '\n') != NULL || strlen(spec) >= sizeof p.spec) {
		snprintf(err, errlen, "sweep: '%s': a spec is one line of at most "
		         "%zu characters", spec, sizeof p.spec - 1);
		return -1;
	}
	memset(&p, 0, sizeof p);
	snprintf(p.spec, sizeof p.spec, "%s", spec);
	p.info = as_param_find(t.name);
	if (p.info == NULL) {
		snprintf(err, errlen, "sweep: unknown parameter '%s'; did you "
		         "mean '%s'?", t.name, as_param_suggest(t.name));
		return -1;
	}
	for (int i = 0; i < sw->nparams; i++) {
		if (sw->par[i].info == p.info) {
			snprintf(err, errlen, "sweep: %s is varied twice",
			         p.info->name);
			return -1;
		}
	}
	if (sw->nparams == SWEEP_MAX_PARAMS) {
		snprintf(err, errlen, "sweep: at most %d parameters",
		         SWEEP_MAX_PARAMS);
		return -1;
	}
	p.numeric = p.info->qty != AS_QTY_CHOICE && p.info->qty != AS_QTY_FILE;
	if (p.numeric)
		spec_split_unit(t.body, t.unit, sizeof t.unit);
	if ((rc = spec_distribution(&p, &t, err, errlen)) == 0 &&
	    (rc = spec_grid(&p, &t, err, errlen)) == 0)
		rc = spec_list(&p, &t, err, errlen);
	if (rc > 0 && p.kind <= SWEEP_GRID && spec_check(sw, &p, err,
	                                                 errlen) != 0)
		rc = -1;
	if (rc < 0) {
		spec_param_free(&p);
		return -1;
	}
	if (p.numeric && strcmp(p.info->unit, "-") != 0 && p.info->unit[0])
		snprintf(p.column, sizeof p.column, "%s_%s", p.info->name,
		         p.info->unit);
	else
		snprintf(p.column, sizeof p.column, "%s", p.info->name);
	sw->par[sw->nparams++] = p;
	return 0;
}

int
as_sweep_set_repeat(as_sweep *sw, int n)
{
	if (n < 1)
		return -1;
	sw->repeat = n;
	return 0;
}

void
as_sweep_set_campaign(as_sweep *sw, const as_campaign_opts *o)
{
	sw->campaign = o != NULL;
	if (o != NULL)
		sw->co = *o;
}

void
as_sweep_set_seed(as_sweep *sw, uint64_t seed)
{
	sw->seed = seed;
}

int
as_sweep_set_shard(as_sweep *sw, long k, long n, char *err, size_t errlen)
{
	if (n < 1 || k < 1 || k > n || n > SWEEP_MAX_ROWS) {
		snprintf(err, errlen, "sweep: shard %ld/%ld: shard K/N needs "
		         "1 <= K <= N (N at most %ld)", k, n, SWEEP_MAX_ROWS);
		return -1;
	}
	sw->shard_k = (int)k;
	sw->shard_n = (int)n;
	return 0;
}

void
as_sweep_info(const as_sweep *sw, as_sweep_about *out)
{
	memset(out, 0, sizeof *out);
	out->seed = sw->seed;
	out->repeat = sw->repeat;
	out->campaign = sw->campaign;
	out->max_starts = sw->co.max_starts;
	out->shard_k = sw->shard_k;
	out->shard_n = sw->shard_n;
	out->total = as_sweep_count(sw);
}

void
as_sweep_set_threads(as_sweep *sw, int threads)
{
	sw->threads = threads;
}

void
as_sweep_set_interrupt(as_sweep *sw, const as_interrupt_flag *flag)
{
	sw->interrupt = flag;
}

long
as_sweep_count(const as_sweep *sw)
{
	long n = sw->repeat;

	for (int i = 0; i < sw->nparams; i++) {
		if (sw->par[i].kind > SWEEP_GRID)
			continue;
		if (n > SWEEP_MAX_ROWS / sw->par[i].n)
			return -1;
		n *= sw->par[i].n;
	}
	return n > SWEEP_MAX_ROWS ? -1 : n;
}

/*
 * Row i's grid point is i / repeat written in the mixed radix of the grid
 * and list sizes, the last one fastest (as nested loops in the order
 * given).  Its draws come from stream i of the seed, one per distribution
 * in order, so a row's values depend on nothing but (seed, i).
 */
uint64_t
sweep_row_values(const as_sweep *sw, long i, sweep_row *row)
{
	long g = i / sw->repeat;
	rng_state r;

	rng_seed(&r, sw->seed, (uint64_t)i);
	for (int k = sw->nparams - 1; k >= 0; k--) {
		const sweep_param *p = &sw->par[k];

		if (p->kind > SWEEP_GRID)
			continue;
		if (p->numeric)
			row->value[k] = p->si[g % p->n];
		else
			row->pick[k] = (int)(g % p->n);
		g /= p->n;
	}
	for (int k = 0; k < sw->nparams; k++) {
		const sweep_param *p = &sw->par[k];
		double v;

		if (p->kind == SWEEP_UNIFORM)
			v = p->a + (p->b - p->a) * rng_uniform(&r);
		else if (p->kind == SWEEP_NORMAL)
			v = p->a + p->b * rng_normal(&r);
		else
			continue;
		if (p->info->qty == AS_QTY_COUNT)
			v = round(v);
		row->value[k] = fmin(fmax(v, p->info->min), p->info->max);
	}
	return rng_next(&r);
}
