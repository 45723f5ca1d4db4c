/*
 * complete.c - what the Tab key offers: the words that fit where the
 * cursor is, from the command table, the parameter table, the metric,
 * event and fault names, and the file system.
 */
#include "cli/complete.h"

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "airstart/params.h"
#include "airstart/sensitivity.h"
#include "cli/cmd.h"

#define CPL_MAX_WORDS 32

typedef struct cpl {
	complete_list *out;
	const char *word;     /* the part being completed */
	size_t wlen;
	const char *prefix;   /* kept before each candidate ("2," in "2,5") */
	char head[1024];      /* room for that prefix */
	char wbuf[1024];      /* the word, NUL-terminated at the cursor */
} cpl;

static void
cpl_add(cpl *c, const char *cand)
{
	complete_list *o = c->out;
	size_t pl = strlen(c->prefix), cl = strlen(cand);
	char *s;
	int i;

	if (o->n >= COMPLETE_MAX || strncmp(cand, c->word, c->wlen) != 0)
		return;
	for (i = 0; i < o->n; i++)
		if (strncmp(o->item[i], c->prefix, pl) == 0 &&
		    strcmp(o->item[i] + pl, cand) == 0)
			return;
	s = malloc(pl + cl + 1);
	if (s == NULL)
		return;
	memcpy(s, c->prefix, pl);
	memcpy(s + pl, cand, cl + 1);
	o->item[o->n++] = s;
}

static void
cpl_words(cpl *c, const char *const *w)
{
	for (; *w != NULL; w++)
		cpl_add(c, *w);
}

static void
cpl_commands(cpl *c)
{
	int i;

	for (i = 0; i < cmd_count(); i++) {
		cpl_add(c, cmd_at(i)->name);
		if (cmd_at(i)->alias != NULL)
			cpl_add(c, cmd_at(i)->alias);
	}
}

static void
cpl_params(cpl *c, int sections)
{
	char sec[64];
	int i;

	for (i = 0; i < as_param_count(); i++) {
		const char *n = as_param_at(i)->name;

		cpl_add(c, n);
		if (sections) {
			snprintf(sec, sizeof sec, "%.*s", (int)strcspn(n, "."), n);
			cpl_add(c, sec);
		}
	}
}

static void
cpl_choices(cpl *c, const char *param)
{
	const as_param_info *pi = as_param_find(param);

	if (pi != NULL && pi->choices != NULL)
		cpl_words(c, pi->choices);
}

static void
cpl_units(cpl *c, as_quantity q)
{
	const char *s = as_unit_list(q);
	char u[32];
	size_t n;

	while (s != NULL && *s != '\0') {
		n = strcspn(s, " ");
		if (n > 0 && n < sizeof u) {
			memcpy(u, s, n);
			u[n] = '\0';
			cpl_add(c, u);
		}
		s += n;
		s += *s == ' ';
	}
}

static void
cpl_events(cpl *c)
{
	int k;

	for (k = 0; k < AS_EV_COUNT; k++)
		if (k != AS_EV_FAULT && k != AS_EV_FAULT_CLEARED)
			cpl_add(c, as_event_name((as_event_kind)k));
}

static void
cpl_metrics(cpl *c)
{
	int i;

	for (i = 0; i < as_metric_count(); i++)
		cpl_add(c, as_metric_name(i));
}

/* Cylinder numbers 1..n after the last comma of a list such as "2,5,". */
static void
cpl_cylinders(cpl *c, const cmd_ctx *ctx)
{
	const char *comma = strrchr(c->word, ',');
	char buf[32], num[12];
	long i, n = 0;

	if (as_scenario_format(ctx->sc, "engine.cylinders", buf, sizeof buf) == 0)
		n = strtol(buf, NULL, 10);
	if (comma != NULL) {
		snprintf(c->head, sizeof c->head, "%.*s",
		         (int)(comma - c->word + 1), c->word);
		c->prefix = c->head;
		c->word = comma + 1;
		c->wlen = strlen(c->word);
	} else {
		cpl_add(c, "all");
	}
	for (i = 1; i <= n && i <= 32; i++) {
		snprintf(num, sizeof num, "%ld", i);
		cpl_add(c, num);
	}
}

/* Entries of the word's directory that start with its last part. */
static void
cpl_files(cpl *c)
{
	char *dir = c->head;
	const char *slash = strrchr(c->word, '/'), *base;
	char path[2048], name[1100];
	struct dirent *de;
	struct stat st;
	DIR *d;

	if (slash != NULL) {
		snprintf(dir, sizeof c->head, "%.*s",
		         (int)(slash - c->word + 1), c->word);
		base = slash + 1;
	} else {
		dir[0] = '\0';
		base = c->word;
	}
	d = opendir(dir[0] ? dir : ".");
	if (d == NULL)
		return;
	c->prefix = dir;
	c->word = base;
	c->wlen = strlen(base);
	while ((de = readdir(d)) != NULL) {
		if (strcmp(de->d_name, ".") == 0 || strcmp(de->d_name, "..") == 0 ||
		    (de->d_name[0] == '.' && base[0] != '.'))
			continue;
		if (strncmp(de->d_name, base, c->wlen) != 0)
			continue;
		snprintf(path, sizeof path, "%s%s", dir[0] ? dir : "./",
		         de->d_name);
		snprintf(name, sizeof name, "%s%s", de->d_name,
		         stat(path, &st) == 0 && S_ISDIR(st.st_mode) ? "/" : "");
		cpl_add(c, name);
	}
	closedir(d);
}

/* A command from the table by exact name, alias or unique prefix; quiet. */
static const cmd_entry *
cpl_command(const char *name)
{
	const cmd_entry *hit = NULL;
	int i, n = 0;

	for (i = 0; i < cmd_count(); i++) {
		const cmd_entry *ce = cmd_at(i);

		if (strcmp(name, ce->name) == 0 ||
		    (ce->alias != NULL && strcmp(name, ce->alias) == 0))
			return ce;
		if (strncmp(name, ce->name, strlen(name)) == 0) {
			hit = ce;
			n++;
		}
	}
	return n == 1 ? hit : NULL;
}

static int
cpl_keyword(const char *w)
{
	return strcmp(w, "at") == 0 || strcmp(w, "after") == 0 ||
	       strcmp(w, "on") == 0 || strcmp(w, "for") == 0 ||
	       strcmp(w, "when") == 0;
}

static int
cpl_in(const char *w, const char *const *list)
{
	for (int i = 0; list[i] != NULL; i++)
		if (strcmp(w, list[i]) == 0)
			return 1;
	return 0;
}

/* After 'when': ATOM [and|or ATOM]... [once|every], an ATOM being
 * time|revs|speed|bottle OP VALUE or event NAME.  Returns 1 when the
 * words are inside a condition (and completed here). */
static int
cpl_when(cpl *c, int nw, char **w)
{
	static const char *const vars[] = {
		"time", "revs", "speed", "bottle", "event", NULL
	};
	static const char *const ops[] = { "<", ">", "<=", ">=", NULL };
	static const char *const joints[] = {
		"and", "or", "once", "every", "for", NULL
	};
	const char *last = w[nw - 1];
	int i;

	for (i = nw - 1; i >= 2 && strcmp(w[i], "when") != 0; i--)
		if (strcmp(w[i], "for") == 0)
			return 0;   /* past the condition */
	if (i < 2)
		return 0;
	if (strcmp(last, "when") == 0 || strcmp(last, "and") == 0 ||
	    strcmp(last, "or") == 0)
		cpl_words(c, vars);
	else if (strcmp(last, "event") == 0)
		cpl_events(c);
	else if (cpl_in(last, vars))
		cpl_words(c, ops);
	else if (!cpl_in(last, ops) && strcmp(last, "once") != 0 &&
	         strcmp(last, "every") != 0)
		cpl_words(c, joints);
	return 1;
}

/* inject KIND ARGS [at T | after T | on EVENT [+ DELAY] | when COND]
 * [for D] */
static void
cpl_inject(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	static const char *const terms[] = {
		"all", "static", "coulomb", "viscous", "stribeck", NULL
	};
	static const char *const valve[] = { "open", "closed", NULL };
	static const char *const stuck[] = { "stuck", NULL };
	static const char *const sensor[] = { "noise", "dropout", "bias", NULL };
	static const char *const kws[] = {
		"at", "after", "on", "for", "when", NULL
	};
	const char *kind;

	if (nw == 1) {
		cpl_words(c, cmd_fault_kinds);
		return;
	}
	kind = w[1];
	if (cpl_when(c, nw, w))
		return;
	if (strcmp(w[nw - 1], "on") == 0) {
		cpl_events(c);
		return;
	}
	if (nw == 2 && strcmp(kind, "misfire") == 0)
		cpl_cylinders(c, ctx);
	else if (nw == 2 && strcmp(kind, "friction") == 0)
		cpl_words(c, terms);
	else if (nw == 2 && strcmp(kind, "valve") == 0)
		cpl_words(c, stuck);
	else if (nw == 3 && strcmp(kind, "valve") == 0)
		cpl_words(c, valve);
	else if (nw == 2 && strcmp(kind, "sensor") == 0)
		cpl_words(c, sensor);
	else if (nw == 3 && strcmp(kind, "sensor") == 0) {
		/* noise and bias want their value first */
		if (strcmp(w[2], "dropout") == 0)
			cpl_words(c, kws);
	}
	else if (nw >= 3 && !cpl_keyword(w[nw - 1]))
		cpl_words(c, kws);
}

static void
cpl_fault_ids(cpl *c, const cmd_ctx *ctx)
{
	as_fault_info fi;
	char id[16];
	int i, n = ctx->sim != NULL ? as_sim_fault_count(ctx->sim) : 0;

	/* the prepared faults, then any of this start alone */
	cpl_add(c, "all");
	for (i = 0; i < as_scenario_fault_count(ctx->sc); i++) {
		snprintf(id, sizeof id, "%d",
		         as_scenario_fault_at(ctx->sc, i, NULL));
		cpl_add(c, id);
	}
	for (i = 0; i < n; i++) {
		as_sim_fault_at(ctx->sim, i, &fi);
		snprintf(id, sizeof id, "%d", fi.id);
		cpl_add(c, id);
	}
}

/* The alarms not yet acknowledged: the ones `ack' takes. */
static void
cpl_alarm_ids(cpl *c, const cmd_ctx *ctx)
{
	as_alarm_info a;
	char id[16];
	int n = ctx->sim != NULL ? as_sim_alarm_count(ctx->sim) : 0;

	cpl_add(c, "all");
	for (int i = 0; i < n; i++) {
		as_sim_alarm_at(ctx->sim, i, &a);
		if (!isnan(a.t_acked))
			continue;
		snprintf(id, sizeof id, "%d", a.id);
		cpl_add(c, id);
	}
}

/* campaign, size and sweep: their options (an option's value words where
 * it has a few), size's modes after its N. */
static void
cpl_study(cpl *c, const char *n, int nw, char **w)
{
	static const char *const camp[] = { "--csv", "--max", "--angle",
		"--seed", "--keep-temperature", "--no-faults", "--ensemble",
		"--ensemble-seed", NULL };
	static const char *const size[] = { "--from", "--tol", "--angle",
		"--seed", "--keep-temperature", "--no-faults", "--ensemble",
		"--ensemble-seed", NULL };
	static const char *const sweep[] = { "--starts", "--campaign", "--max",
		"--seed", "--threads", "--csv", "--no-faults", "--shard",
		"--merge", "--ensemble", "--ensemble-seed", NULL };
	static const char *const angle[] = { "fixed", "random", NULL };

	if (strcmp(w[nw - 1], "--angle") == 0) {
		cpl_words(c, angle);
	} else if (strcmp(n, "size") == 0) {
		if (nw >= 2) {
			cpl_choices(c, "control.mode");
			cpl_words(c, size);
		}
	} else {
		cpl_words(c, strcmp(n, "sweep") == 0 ? sweep : camp);
	}
}

static void
cpl_args(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	static const char *const run1[] = { "until", NULL };
	static const char *const amounts[] = { "s", "ms", "rev", NULL };
	static const char *const ops[] = { "==", "!=", "<", "<=", ">", ">=",
	                                   NULL };
	static const char *const onerr[] = { "stop", "continue", NULL };
	static const char *const off[] = { "off", NULL };
	static const char *const helps[] = { "params", "units", NULL };
	const cmd_entry *ce = cpl_command(w[0]);
	const char *n = ce != NULL ? ce->name : "";
	const as_param_info *pi;

	if (strcmp(n, "load") == 0 || strcmp(n, "save") == 0 ||
	    strcmp(n, "source") == 0) {
		if (nw == 1)
			cpl_files(c);
	} else if (strcmp(n, "trace") == 0) {
		if (nw == 1) {
			cpl_words(c, off);
			cpl_files(c);
		}
	} else if (strcmp(n, "set") == 0) {
		if (nw == 1)
			cpl_params(c, 0);
		else if ((pi = as_param_find(w[1])) != NULL && nw == 2 &&
		         pi->choices != NULL)
			cpl_words(c, pi->choices);
		else if (pi != NULL && nw == 2 && pi->qty == AS_QTY_FILE)
			cpl_files(c);
		else if (pi != NULL && nw == 3 && pi->qty != AS_QTY_CHOICE)
			cpl_units(c, pi->qty);
	} else if (strcmp(n, "show") == 0) {
		if (nw == 1) {
			cpl_add(c, "changed");
			cpl_params(c, 1);
		}
	} else if (strcmp(n, "params") == 0) {
		if (nw == 1)
			cpl_params(c, 1);
	} else if (strcmp(n, "help") == 0) {
		if (nw == 1) {
			cpl_words(c, helps);
			cpl_commands(c);
		}
	} else if (strcmp(n, "run") == 0 || strcmp(n, "step") == 0) {
		if (nw == 1 && strcmp(n, "run") == 0)
			cpl_words(c, run1);
		else if (nw == 2 && strcmp(w[1], "until") == 0)
			cpl_events(c);
		else if (nw == 2)
			cpl_words(c, amounts);
	} else if (strcmp(n, "expect") == 0) {
		if (nw == 1)
			cpl_metrics(c);
		else if (nw == 2)
			cpl_words(c, ops);
	} else if (strcmp(n, "plot") == 0) {
		static const char *const kinds[] = { "compare", "campaign", "sweep",
			"sensitivity", "size", "speed", "bottle", "pipe", "starter",
			"setpoint", "valve", "purge", "gas", "air", "flow", NULL };
		static const char *const opts[] = { "--svg", "--against",
			"--width", "--height", NULL };
		static const char *const against[] = { "time", "revs", NULL };

		if (nw == 1)
			cpl_words(c, kinds);
		else if (strcmp(w[nw - 1], "--svg") == 0)
			cpl_files(c);
		else if (strcmp(w[nw - 1], "--against") == 0)
			cpl_words(c, against);
		else if (nw == 2 && strcmp(w[1], "sweep") == 0)
			cpl_metrics(c);
		else
			cpl_words(c, opts);
	} else if (strcmp(n, "sensitivity") == 0) {
		if (nw == 1) {
			cpl_add(c, "starts");
			cpl_metrics(c);
		} else {
			cpl_add(c, "--by");
			cpl_add(c, AS_SENS_TORQUE);
			cpl_add(c, AS_SENS_FLOW);
			cpl_params(c, 0);
		}
	} else if (strcmp(n, "campaign") == 0 || strcmp(n, "size") == 0 ||
	           strcmp(n, "sweep") == 0) {
		cpl_study(c, n, nw, w);
	} else if (strcmp(n, "mode") == 0) {
		if (nw == 1)
			cpl_choices(c, "control.mode");
	} else if (strcmp(n, "fuel-logic") == 0) {
		if (nw == 1)
			cpl_choices(c, "fuel.logic");
	} else if (strcmp(n, "onerror") == 0) {
		if (nw == 1)
			cpl_words(c, onerr);
	} else if (strcmp(n, "report") == 0) {
		static const char *const rep[] = { "--csv", "--html", NULL };

		if (nw == 1)
			cpl_words(c, rep);
		else if (nw == 2 && strcmp(w[1], "--html") == 0)
			cpl_files(c);
	} else if (strcmp(n, "inject") == 0) {
		cpl_inject(c, ctx, nw, w);
	} else if (strcmp(n, "clear") == 0) {
		if (nw == 1)
			cpl_fault_ids(c, ctx);
	} else if (strcmp(n, "ack") == 0) {
		if (nw == 1)
			cpl_alarm_ids(c, ctx);
	}
}

int
complete_line(const cmd_ctx *ctx, const char *line, size_t cursor,
              complete_list *out)
{
	char buf[1024], *w[CPL_MAX_WORDS], *p;
	size_t start = 0, i, len = strnlen(line, cursor);
	int nw = 0;
	cpl c;

	memset(out, 0, sizeof *out);
	/* only the command the cursor is in: after the last ';' */
	for (i = 0; i < len; i++)
		if (line[i] == ';')
			start = i + 1;
	if (len - start >= sizeof buf)
		return 0;
	memcpy(buf, line + start, len - start);
	buf[len - start] = '\0';
	for (i = len; i > start && line[i - 1] != ' ' && line[i - 1] != '\t';)
		i--;
	out->word_start = i;
	buf[i - start] = '\0';
	for (p = strtok(buf, " \t"); p != NULL && nw < CPL_MAX_WORDS;
	     p = strtok(NULL, " \t"))
		w[nw++] = p;
	/* libedit's buffer is not NUL-terminated at the cursor: what follows
	 * it may be the rest of an older, longer line with its newline, which
	 * strrchr and strlen in cpl_files and cpl_cylinders would read as part
	 * of the word.  They get a copy that ends at the cursor. */
	c.out = out;
	memcpy(c.wbuf, line + i, len - i);
	c.wbuf[len - i] = '\0';
	c.word = c.wbuf;
	c.wlen = len - i;
	c.prefix = "";
	if (nw == 0)
		cpl_commands(&c);
	else if (nw < CPL_MAX_WORDS)
		cpl_args(&c, ctx, nw, w);
	return out->n;
}

void
complete_free(complete_list *cl)
{
	int i;

	for (i = 0; i < cl->n; i++)
		free(cl->item[i]);
	cl->n = 0;
}

size_t
complete_common(const complete_list *cl)
{
	size_t n;
	int i;

	if (cl->n == 0)
		return 0;
	n = strlen(cl->item[0]);
	for (i = 1; i < cl->n; i++) {
		size_t j = 0;

		while (j < n && cl->item[i][j] == cl->item[0][j])
			j++;
		n = j;
	}
	return n;
}
