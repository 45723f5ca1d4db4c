/*
 * scenario.c - loading engine configurations: INI files read through the
 * parameter table, `base =' inheritance, and the starter catalogue named by
 * starter.catalogue.
 *
 * A load builds a whole new scenario (table defaults, then the base chain
 * from the deepest base up, then the file) and hands it over only when
 * every line was good, so a failed load or set changes nothing.  inih reads
 * the lines through our own reader, which counts them (for FILE:LINE
 * messages), strips ` # comments' and leading blanks (inih would take an
 * indented line as a continuation of the previous value).
 */
#ifndef _XOPEN_SOURCE
#define _XOPEN_SOURCE 700 /* realpath */
#endif
#include "airstart/scenario.h"

#include <ini.h>
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/param_check.h"
#include "sim/param_table.h"
#include "sim/scenario_files.h"
#include "sim/scenario_impl.h"
#include "sim/ini_text.h"

#define BASE_DEPTH_MAX 16
#define DEFAULT_INI "c26-33l9.ini"

#define FAULTS_SECTION "faults"

/* A [faults] line, read once every parameter is known ("misfire all"
 * needs the cylinder count, which a later line or file may set). */
typedef struct fault_line {
	int id;
	int line;
	char file[AS_PATH_MAX];
	char text[512];
} fault_line;

typedef struct chain_link {
	const sc_source *src;
	int base_line;
} chain_link;

/* Where a parameter got its value, for the cross-parameter checks'
 * FILE:LINE; seq orders the assignments over the whole base chain. */
typedef struct param_where {
	char file[AS_PATH_MAX];
	int line;
	int seq;
} param_where;

/* One load: the scenario being built and what the files said so far. */
typedef struct load_ctx {
	as_scenario *sc;
	param_where *where;   /* one per table entry */
	int seq;
	chain_link chain[BASE_DEPTH_MAX];
	int depth;
	/* the file that set starter.catalogue last: its name resolves there */
	char cat_file[AS_PATH_MAX];
	char cat_dir[AS_PATH_MAX];
	int cat_embedded;
	int cat_line;
	int nfault_lines;
	fault_line fault_lines[AS_MAX_FAULTS];
	char *err;
	size_t errlen;
} load_ctx;

/* One pass of inih over one file. */
typedef struct ini_pass {
	load_ctx *ctx;
	const sc_source *src;
	ini_place at;         /* the place in src->text, the first error */
	int collect;          /* 1: only base and name; 2: apply values */
	char base[AS_PATH_MAX];
	int base_line;
	int name_line;
	unsigned char *seen;  /* per table entry: given in this file */
} ini_pass;

/* fgets for inih over the file's text: one line per call, leading blanks
 * and a ` # comment' removed; stops at the first error. */
static char *pass_reader(char *str, int num, void *stream)
{
	return ini_place_next(&((ini_pass *)stream)->at, str, num);
}

static int is_meta_section(const char *section)
{
	return section[0] == '\0' || strcmp(section, "scenario") == 0;
}

/* First pass: where is the base, and is there a name. */
static int collect_meta(ini_pass *ps, const char *name, const char *value)
{
	if (strcmp(name, "base") == 0) {
		if (ps->base_line)
			return ini_place_fail(&ps->at, "base given twice (first on line %d); "
			                 "a scenario has one base", ps->base_line);
		if (!value[0] || strlen(value) >= sizeof ps->base)
			return ini_place_fail(&ps->at, "base needs a file name (at most %d "
			                 "characters)", AS_PATH_MAX - 1);
		memcpy(ps->base, value, strlen(value) + 1);
		ps->base_line = ps->at.line;
	} else if (strcmp(name, "name") == 0) {
		if (ps->name_line)
			return ini_place_fail(&ps->at, "name given twice (first on line %d)",
			                 ps->name_line);
		ps->name_line = ps->at.line;
		if (ps->ctx->depth == 0)
			snprintf(ps->ctx->sc->name, sizeof ps->ctx->sc->name, "%s",
			         value);
	}
	return 1;
}

static void note_catalogue(load_ctx *ctx, const sc_source *src, int line)
{
	memcpy(ctx->cat_file, src->path, sizeof ctx->cat_file);
	memcpy(ctx->cat_dir, src->dir, sizeof ctx->cat_dir);
	ctx->cat_embedded = src->embedded;
	ctx->cat_line = line;
}

static int section_known(const char *section)
{
	size_t n = strlen(section);

	for (int i = 0; i < as_param_count(); i++) {
		const char *pn = as_param_at(i)->name;
		if (strncmp(pn, section, n) == 0 && pn[n] == '.')
			return 1;
	}
	return 0;
}

static int unknown_name(ini_pass *ps, const char *section, const char *dotted)
{
	const char *near = as_param_suggest(dotted);

	if (section[0] && !section_known(section))
		return ini_place_fail(&ps->at, "unknown section [%s] (key '%s'); did you "
		                 "mean '%s'?", section, dotted, near);
	return ini_place_fail(&ps->at, "unknown key '%s'; did you mean '%s'?", dotted,
	                 near);
}

/* A `N = FAULT' line of [faults]: the id, kept with its text and place;
 * a file's fault replaces its base's fault of the same id. */
static int fault_value(ini_pass *ps, const char *name, const char *value)
{
	load_ctx *ctx = ps->ctx;
	fault_line *fl = NULL;
	char *end;
	long id = strtol(name, &end, 10);
	int i;

	if (end == name || *end != '\0' || id < 1 || id > 1000000)
		return ini_place_fail(&ps->at, "[faults] key '%s': each fault is ID = FAULT "
		                 "with ID a whole number >= 1, e.g. 1 = misfire "
		                 "3 at 2 s", name);
	for (i = 0; i < ctx->nfault_lines; i++)
		if (ctx->fault_lines[i].id == id) {
			if (strcmp(ctx->fault_lines[i].file, ps->src->path) == 0)
				return ini_place_fail(&ps->at, "fault %ld given twice in this "
				                 "file (first on line %d); give each id "
				                 "once", id, ctx->fault_lines[i].line);
			fl = &ctx->fault_lines[i];
		}
	if (fl == NULL) {
		if (ctx->nfault_lines == AS_MAX_FAULTS)
			return ini_place_fail(&ps->at, "at most %d faults in [faults]",
			                 AS_MAX_FAULTS);
		fl = &ctx->fault_lines[ctx->nfault_lines++];
	}
	if (strlen(value) >= sizeof fl->text)
		return ini_place_fail(&ps->at, "fault %ld: at most %d characters", id,
		                 (int)sizeof fl->text - 1);
	fl->id = (int)id;
	fl->line = ps->at.line;
	snprintf(fl->file, sizeof fl->file, "%s", ps->src->path);
	snprintf(fl->text, sizeof fl->text, "%s", value);
	return 1;
}

/* Second pass: one `key = value' through the table. */
static int apply_value(ini_pass *ps, const char *section, const char *name,
                       const char *value)
{
	char dotted[128], msg[400];
	int n;

	if (is_meta_section(section) &&
	    (strcmp(name, "base") == 0 || strcmp(name, "name") == 0))
		return 1;
	if (strcmp(section, FAULTS_SECTION) == 0)
		return fault_value(ps, name, value);
	if (strcmp(section, "scenario") == 0)
		return ini_place_fail(&ps->at, "unknown key '%s' in [scenario]; it takes "
		                 "base and name", name);
	if (section[0] == '\0' && !strchr(name, '.'))
		return ini_place_fail(&ps->at, "key '%s' outside any section; put it under "
		                 "[section] or write section.key", name);
	n = section[0] ? snprintf(dotted, sizeof dotted, "%s.%s", section, name)
	               : snprintf(dotted, sizeof dotted, "%s", name);
	if (n < 0 || (size_t)n >= sizeof dotted)
		return ini_place_fail(&ps->at, "key '%.40s...' too long", name);
	const as_param_info *pi = as_param_find(dotted);
	if (!pi)
		return unknown_name(ps, section, dotted);
	int idx = (int)(pi - as_param_at(0));
	if (ps->seen[idx])
		return ini_place_fail(&ps->at, "%s given twice in this file; give each key "
		                 "once", pi->name);
	ps->seen[idx] = 1;
	if (param_set_text(&ps->ctx->sc->p, pi, value, msg, sizeof msg) < 0)
		return ini_place_fail(&ps->at, "%s", msg);
	param_where *w = &ps->ctx->where[idx];
	memcpy(w->file, ps->src->path, sizeof w->file);
	w->line = ps->at.line;
	w->seq = ++ps->ctx->seq;
	if (pi->qty == AS_QTY_FILE)
		note_catalogue(ps->ctx, ps->src, ps->at.line);
	return 1;
}

static int pass_handler(void *user, const char *section, const char *name,
                        const char *value)
{
	ini_pass *ps = user;

	if (ps->at.err_line)
		return 0;
	if (ps->collect == 1)
		return is_meta_section(section) ? collect_meta(ps, name, value) : 1;
	return apply_value(ps, section, name, value);
}

static int ctx_fail(load_ctx *ctx, const char *file, int line,
                    const char *fmt, ...) __attribute__((format(printf, 4, 5)));

static int ctx_fail(load_ctx *ctx, const char *file, int line,
                    const char *fmt, ...)
{
	char msg[700];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	if (line > 0)
		snprintf(ctx->err, ctx->errlen, "%s:%d: %s", file, line, msg);
	else
		snprintf(ctx->err, ctx->errlen, "%s: %s", file, msg);
	return -1;
}

/* Run inih over src once; collect == 1 fills ps->base. */
static int run_pass(load_ctx *ctx, const sc_source *src, int collect,
                    ini_pass *ps)
{
	memset(ps, 0, sizeof *ps);
	ps->ctx = ctx;
	ps->src = src;
	ps->at.pos = src->text;
	ps->collect = collect;
	ps->seen = calloc((size_t)as_param_count(), 1);
	if (!ps->seen)
		return ctx_fail(ctx, src->path, 0, "out of memory");
	int r = ini_parse_stream(pass_reader, ps, pass_handler, ps);
	free(ps->seen);
	ps->seen = NULL;
	if (r > 0 && (!ps->at.err_line || r < ps->at.err_line))
		return ctx_fail(ctx, src->path, r, "not an INI line; use [section], "
		                "key = value or a # comment");
	if (ps->at.err_line)
		return ctx_fail(ctx, src->path, ps->at.err_line, "%s", ps->at.msg);
	if (r != 0)
		return ctx_fail(ctx, src->path, 0, "cannot parse (inih error %d)", r);
	return 0;
}

static int cycle_error(load_ctx *ctx, int k, const sc_source *again)
{
	char names[800];
	size_t o = 0;

	names[0] = '\0';
	for (int i = k; i < ctx->depth; i++) {
		int n = snprintf(names + o, sizeof names - o, "%s -> ",
		                 ctx->chain[i].src->path);
		if (n < 0 || (size_t)n >= sizeof names - o)
			break;
		o += (size_t)n;
	}
	snprintf(names + o, sizeof names - o, "%s", again->path);
	return ctx_fail(ctx, ctx->chain[k].src->path, ctx->chain[k].base_line,
	                "base cycle: %s", names);
}

static int load_source(load_ctx *ctx, const sc_source *src);

/* The base named on ps's file, loaded into ctx before the file itself. */
static int load_base(load_ctx *ctx, const sc_source *src, const ini_pass *ps)
{
	char msg[600];
	sc_source *b = malloc(sizeof *b);
	int rc;

	if (!b)
		return ctx_fail(ctx, src->path, ps->base_line, "out of memory");
	if (ctx->depth >= BASE_DEPTH_MAX) {
		free(b);
		return ctx_fail(ctx, src->path, ps->base_line, "base chain deeper "
		                "than %d files; allowed at most %d", BASE_DEPTH_MAX,
		                BASE_DEPTH_MAX);
	}
	if (sc_source_open(src->dir, src->embedded, ps->base, b, msg,
	                   sizeof msg) < 0) {
		free(b);
		return ctx_fail(ctx, src->path, ps->base_line, "base '%s': %s; "
		                "name an existing scenario file", ps->base, msg);
	}
	for (int k = 0; k < ctx->depth; k++)
		if (strcmp(ctx->chain[k].src->id, b->id) == 0) {
			rc = cycle_error(ctx, k, b);
			sc_source_free(b);
			free(b);
			return rc;
		}
	rc = load_source(ctx, b);
	sc_source_free(b);
	free(b);
	return rc;
}

/* Base first (recursively), then this file's values over it. */
static int load_source(load_ctx *ctx, const sc_source *src)
{
	ini_pass ps;
	int rc = 0;

	if (run_pass(ctx, src, 1, &ps) < 0)
		return -1;
	ctx->chain[ctx->depth].src = src;
	ctx->chain[ctx->depth].base_line = ps.base_line;
	ctx->depth++;
	if (ps.base_line)
		rc = load_base(ctx, src, &ps);
	if (rc == 0)
		rc = run_pass(ctx, src, 2, &ps);
	ctx->depth--;
	return rc;
}

static void default_name(as_scenario *sc, const char *path)
{
	const char *slash = strrchr(path, '/');
	const char *stem = slash ? slash + 1 : path;
	size_t n = strlen(stem);

	if (n > 4 && strcmp(stem + n - 4, ".ini") == 0)
		n -= 4;
	if (n >= sizeof sc->name)
		n = sizeof sc->name - 1;
	memcpy(sc->name, stem, n);
	sc->name[n] = '\0';
}

static void scenario_dir(as_scenario *sc, const sc_source *top)
{
	char real[PATH_MAX];

	sc->dir[0] = '\0';
	if (top->embedded)
		return;
	if (realpath(top->dir[0] ? top->dir : ".", real) &&
	    strlen(real) < sizeof sc->dir)
		memcpy(sc->dir, real, strlen(real) + 1);
	else
		memcpy(sc->dir, top->dir, sizeof sc->dir);
}

static int build_catalogue(load_ctx *ctx, const sc_source *top)
{
	char msg[700];
	as_scenario *sc = ctx->sc;

	if (ctx->cat_line == 0)
		note_catalogue(ctx, top, 0);
	int rc = sc_catalogue_load(ctx->cat_dir, ctx->cat_embedded, sc->p.catalogue,
	                        &sc->cat, sc->catalogue_path, msg, sizeof msg);
	if (rc == -1)
		return ctx_fail(ctx, ctx->cat_file, ctx->cat_line,
		                "starter.catalogue: %s; give a catalogue CSV file", msg);
	if (rc < 0)
		snprintf(ctx->err, ctx->errlen, "%s", msg);
	return rc < 0 ? -1 : 0;
}

static int fault_line_cmp(const void *a, const void *b)
{
	const fault_line *x = a, *y = b;

	return (x->id > y->id) - (x->id < y->id);
}

/* The [faults] lines, in id order, through the parser `inject' uses. */
static int build_faults(load_ctx *ctx)
{
	as_scenario *sc = ctx->sc;
	char msg[400];
	as_fault f;

	qsort(ctx->fault_lines, (size_t)ctx->nfault_lines,
	      sizeof ctx->fault_lines[0], fault_line_cmp);
	for (int i = 0; i < ctx->nfault_lines; i++) {
		const fault_line *fl = &ctx->fault_lines[i];

		if (as_fault_parse(fl->text, sc->p.cylinders, 0.0, &f, msg,
		                   sizeof msg) != 0)
			return ctx_fail(ctx, fl->file, fl->line, "[faults] %d: %s; "
			                "a fault reads as 'inject' takes it: KIND "
			                "ARGS [at T | after T | on EVENT [+ DELAY] | when COND] "
			                "[for D]",
			                fl->id, msg);
		sc->fault_id[sc->nfaults] = fl->id;
		sc->faults[sc->nfaults++] = f;
		sc->next_fault_id = fl->id + 1;
	}
	return 0;
}

/* The checks between parameters, as `set' runs them, blamed on the line
 * that set the last of the parameters the message names. */
static int check_whole(load_ctx *ctx, const sc_source *top)
{
	const as_param_info *names[PARAM_CHECK_NAMES + 1];
	const param_where *last = NULL;
	char msg[600];

	if (params_check(&ctx->sc->p, names, msg, sizeof msg) == 0)
		return 0;
	for (int i = 0; names[i]; i++) {
		const param_where *w = &ctx->where[names[i] - as_param_at(0)];
		if (w->seq > 0 && (!last || w->seq > last->seq))
			last = w;
	}
	if (last)
		return ctx_fail(ctx, last->file, last->line, "%s", msg);
	return ctx_fail(ctx, top->path, 0, "%s", msg);
}

/* A whole scenario from one top file, or NULL with the message. */
static as_scenario *build(const sc_source *top, char *err, size_t errlen)
{
	load_ctx *ctx = calloc(1, sizeof *ctx);
	as_scenario *sc = calloc(1, sizeof *sc);
	param_where *where = calloc((size_t)as_param_count(), sizeof *where);

	if (!ctx || !sc || !where) {
		snprintf(err, errlen, "%s: out of memory", top->path);
		free(ctx);
		free(sc);
		free(where);
		return NULL;
	}
	ctx->sc = sc;
	ctx->where = where;
	ctx->err = err;
	ctx->errlen = errlen;
	params_defaults(&sc->p);
	sc->next_fault_id = 1;
	default_name(sc, top->path);
	scenario_dir(sc, top);
	if (load_source(ctx, top) < 0 || build_catalogue(ctx, top) < 0 ||
	    build_faults(ctx) < 0 || check_whole(ctx, top) < 0) {
		free(sc);
		sc = NULL;
	}
	free(where);
	free(ctx);
	return sc;
}

as_scenario *as_scenario_new_default(char *err, size_t errlen)
{
	sc_source top;

	if (sc_source_open("", 1, DEFAULT_INI, &top, err, errlen) < 0)
		return NULL;
	as_scenario *sc = build(&top, err, errlen);
	sc_source_free(&top);
	return sc;
}

as_scenario *as_scenario_load(const char *path, char *err, size_t errlen)
{
	sc_source top;

	if (!path || !path[0]) {
		snprintf(err, errlen, "no scenario file named; give a .ini file");
		return NULL;
	}
	if (sc_source_open("", 0, path, &top, err, errlen) < 0)
		return NULL;
	as_scenario *sc = build(&top, err, errlen);
	sc_source_free(&top);
	return sc;
}
