/*
 * plant_desc.c - the plant description as a value: copy, free, compare,
 * the accessors, and its text (the plant file it was read from, written
 * again so it loads back as the same plant: every number in the shortest
 * text that reads back as the same double).
 */
#ifndef _XOPEN_SOURCE
#define _XOPEN_SOURCE 700 /* realpath, open_memstream */
#endif
#include "sim/plant_impl.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "airstart/files.h"
#include "airstart/params.h"
#include "sim/scenario_files.h"
#include "sim/units.h"

void
as_plant_desc_free(as_plant_desc *d)
{
	if (d == NULL)
		return;
	for (int i = 0; i < AS_PLANT_MAX_ENGINES; i++)
		as_scenario_free(d->sc[i]);
	free(d);
}

as_plant_desc *
as_plant_desc_dup(const as_plant_desc *d)
{
	as_plant_desc *c = malloc(sizeof *c);

	if (c == NULL)
		return NULL;
	*c = *d;
	for (int i = 0; i < AS_PLANT_MAX_ENGINES; i++)
		c->sc[i] = NULL;
	for (int i = 0; i < d->ne; i++) {
		c->sc[i] = as_scenario_dup(d->sc[i]);
		if (c->sc[i] == NULL) {
			as_plant_desc_free(c);
			return NULL;
		}
	}
	return c;
}

const char *as_plant_desc_name(const as_plant_desc *d) { return d->name; }
const char *as_plant_desc_path(const as_plant_desc *d) { return d->path; }
double as_plant_desc_sync(const as_plant_desc *d) { return d->sync; }
int as_plant_desc_engines(const as_plant_desc *d) { return d->ne; }
int as_plant_desc_receivers(const as_plant_desc *d) { return d->nr; }
int as_plant_desc_compressors(const as_plant_desc *d) { return d->nc; }

const as_plant_engine *
as_plant_desc_engine(const as_plant_desc *d, int i)
{
	return i >= 0 && i < d->ne ? &d->eng[i] : NULL;
}

const as_plant_receiver *
as_plant_desc_receiver(const as_plant_desc *d, int i)
{
	return i >= 0 && i < d->nr ? &d->rcv[i] : NULL;
}

const as_plant_compressor *
as_plant_desc_compressor(const as_plant_desc *d, int i)
{
	return i >= 0 && i < d->nc ? &d->cmp[i] : NULL;
}

const as_scenario *
as_plant_desc_scenario(const as_plant_desc *d, int i)
{
	return i >= 0 && i < d->ne ? d->sc[i] : NULL;
}

int
as_plant_desc_find(const as_plant_desc *d, const char *name)
{
	for (int i = 0; i < d->ne; i++)
		if (strcasecmp(d->eng[i].name, name) == 0)
			return i;
	return -1;
}

static int
scenarios_same(const as_scenario *a, const as_scenario *b)
{
	for (int k = 0; k < as_param_count(); k++)
		if (!as_scenario_same_at(a, b, k))
			return 0;
	return 1;
}

/* r as its [rules] section (malloc'd; NULL: out of memory). */
static char *
rules_text(const as_rules *r)
{
	size_t n = as_rules_write(r, NULL, 0);
	char *t = malloc(n + 1);

	if (t != NULL)
		as_rules_write(r, t, n + 1);
	return t;
}

/* 1 when a and b write the same section: the same rules, whatever bytes
 * lie past their strings' ends. */
static int
rules_same(const as_rules *a, const as_rules *b)
{
	char *x = rules_text(a), *y = rules_text(b);
	int same = x != NULL && y != NULL && strcmp(x, y) == 0;

	free(x);
	free(y);
	return same;
}

static int
rules_default(const as_rules *r)
{
	as_rules d;

	as_rules_default(&d);
	return rules_same(r, &d);
}

const as_rules *
as_plant_desc_rules(const as_plant_desc *d)
{
	return &d->rules;
}

/* The same sequence: every field, the standby engines in order. */
static int
pms_same(const as_pms *a, const as_pms *b)
{
	return a->nstandby == b->nstandby && a->mode == b->mode &&
	       a->delay == b->delay && a->on_failure == b->on_failure &&
	       a->attempts == b->attempts && a->needed == b->needed &&
	       a->interval == b->interval &&
	       memcmp(a->standby, b->standby,
	              sizeof a->standby[0] * (size_t)a->nstandby) == 0;
}

int
as_plant_desc_same(const as_plant_desc *a, const as_plant_desc *b)
{
	if (a->ne != b->ne || a->nr != b->nr || a->nc != b->nc ||
	    a->sync != b->sync || strcmp(a->name, b->name) != 0 ||
	    memcmp(a->rcv, b->rcv, sizeof a->rcv[0] * (size_t)a->nr) != 0 ||
	    memcmp(a->cmp, b->cmp, sizeof a->cmp[0] * (size_t)a->nc) != 0 ||
	    !rules_same(&a->rules, &b->rules) || !pms_same(&a->pms, &b->pms) ||
	    !plant_faults_same(a, b))
		return 0;
	for (int i = 0; i < a->ne; i++) {
		const as_plant_engine *x = &a->eng[i], *y = &b->eng[i];
		if (strcmp(x->name, y->name) != 0 || x->role != y->role ||
		    x->draws != y->draws || !scenarios_same(a->sc[i], b->sc[i]))
			return 0;
	}
	return 1;
}

/* "R1 R2": the receivers of bits. */
static void
put_list(FILE *fp, const as_plant_desc *d, unsigned bits)
{
	const char *sep = "";

	for (int r = 0; r < d->nr; r++)
		if (bits & (1u << r)) {
			fprintf(fp, "%s%s", sep, d->rcv[r].name);
			sep = " ";
		}
	fputc('\n', fp);
}

static void
put_qty(FILE *fp, const char *key, as_quantity q, const char *unit,
        double si)
{
	char buf[64];

	if (unit_shortest_si(q, unit, si, buf, sizeof buf) == 0)
		fprintf(fp, "%s = %s %s\n", key, buf, unit);
	else {
		unit_shortest(si, buf, sizeof buf);
		fprintf(fp, "%s = %s %s\n", key, buf, unit_si_name(q));
	}
}

/* The scenario's name as the text writes it: as given, or its real path
 * when the text is to be read from another folder. */
static void
put_scenario(FILE *fp, const as_plant_desc *d, const as_plant_engine *e,
             const char *dir)
{
	char path[AS_PATH_MAX * 2], real[PATH_MAX];

	plant_join(d->dir, e->scenario, path, sizeof path);
	if (dir == NULL || strcmp(dir, d->dir) == 0 || e->scenario[0] == '/' ||
	    realpath(path, real) == NULL)
		fprintf(fp, "scenario = %s\n", e->scenario);
	else
		fprintf(fp, "scenario = %s\n", real);
}

/* [pms], when it says anything the defaults do not. */
static void
put_pms(FILE *fp, const as_plant_desc *d)
{
	const as_pms *m = &d->pms;
	as_pms def;

	as_pms_default(d, &def);
	def.needed = def.nstandby;
	if (pms_same(m, &def))
		return;
	/* no standby engine: none given and no generator set, which the
	 * defaults say again on reading */
	fprintf(fp, "\n[pms]\n");
	if (m->nstandby > 0) {
		fprintf(fp, "standby =");
		for (int k = 0; k < m->nstandby; k++)
			fprintf(fp, " %s", d->eng[m->standby[k]].name);
		fprintf(fp, "\nneeded = %d\n", m->needed);
	}
	fprintf(fp, "mode = %s\n", as_pms_mode_name(m->mode));
	put_qty(fp, "delay", AS_QTY_TIME, "s", m->delay);
	fprintf(fp, "on_failure = %s\nattempts = %d\n",
	        as_pms_on_failure_name(m->on_failure), m->attempts);
	put_qty(fp, "interval", AS_QTY_TIME, "s", m->interval);
}

static void
write_text(FILE *fp, const as_plant_desc *d, const char *dir)
{
	fprintf(fp, "# airstart plant '%s'\n\n[plant]\nname = %s\n", d->name,
	        d->name);
	put_qty(fp, "sync", AS_QTY_TIME, "s", d->sync);
	for (int r = 0; r < d->nr; r++) {
		fprintf(fp, "\n[receiver %s]\n", d->rcv[r].name);
		put_qty(fp, "volume", AS_QTY_VOLUME, "m3", d->rcv[r].volume);
		put_qty(fp, "pressure", AS_QTY_PRESSURE, "bar", d->rcv[r].pressure);
		put_qty(fp, "temperature", AS_QTY_TEMPERATURE, "K",
		        d->rcv[r].temperature);
	}
	for (int c = 0; c < d->nc; c++) {
		fprintf(fp, "\n[compressor %s]\n", d->cmp[c].name);
		put_qty(fp, "rate", AS_QTY_VOLUME_FLOW, "m3/h", d->cmp[c].rate);
		put_qty(fp, "cut_in", AS_QTY_PRESSURE, "bar", d->cmp[c].cut_in);
		put_qty(fp, "cut_out", AS_QTY_PRESSURE, "bar", d->cmp[c].cut_out);
		fprintf(fp, "charges = ");
		put_list(fp, d, d->cmp[c].charges);
	}
	for (int i = 0; i < d->ne; i++) {
		const as_plant_engine *e = &d->eng[i];
		fprintf(fp, "\n[engine %s]\n", e->name);
		put_scenario(fp, d, e, dir);
		fprintf(fp, "role = %s\n", as_plant_role_name(e->role));
		fprintf(fp, "draws = ");
		put_list(fp, d, e->draws);
		for (int k = 0; k < e->nsets; k++)
			fprintf(fp, "set = %s\n", e->sets[k]);
	}
	put_pms(fp, d);
	plant_faults_write(fp, d);
	if (!rules_default(&d->rules)) {
		char *t = rules_text(&d->rules);

		if (t != NULL)
			fprintf(fp, "\n%s", t);
		free(t);
	}
}

char *
as_plant_desc_text(const as_plant_desc *d, const char *dir)
{
	char *buf = NULL;
	size_t len = 0;
	unit_locale loc;
	FILE *fp = open_memstream(&buf, &len);

	if (fp == NULL)
		return NULL;
	unit_locale_push(&loc);
	write_text(fp, d, dir);
	unit_locale_pop(&loc);
	if (fclose(fp) != 0) {
		free(buf);
		return NULL;
	}
	return buf;
}

typedef struct save_ud {
	char *text;
} save_ud;

static int
write_saved(FILE *fp, const void *ud)
{
	const save_ud *s = ud;
	return fputs(s->text, fp) < 0 ? -1 : 0;
}

int
as_plant_desc_save(const as_plant_desc *d, const char *path, char *err,
                   size_t errlen)
{
	char dir[AS_PATH_MAX];
	save_ud ud;
	int rc;

	sc_dir_part(path, dir, sizeof dir);
	ud.text = as_plant_desc_text(d, dir);
	if (ud.text == NULL) {
		snprintf(err, errlen, "%s: out of memory", path);
		return -1;
	}
	rc = as_file_write(path, write_saved, &ud, err, errlen);
	free(ud.text);
	return rc;
}
