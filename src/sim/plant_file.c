/*
 * plant_file.c - reading a plant file: [plant], [receiver NAME],
 * [compressor NAME], [engine NAME] and [pms] sections in the scenario format's
 * conventions (a ` # comment' anywhere, FILE:LINE errors that say what is
 * allowed, did-you-mean on an unknown key or section, values with units
 * through the project's units parser).
 *
 * A load reads every line first, keeping where each cross-reference was
 * made (an engine's draws, a compressor's charges name receivers that may
 * come later in the file), then resolves the names and loads each
 * engine's scenario with its overrides, and hands the plant over only when
 * all of it was good.
 */
#include "sim/plant_impl.h"

#include <ini.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "airstart/words.h"
#include "sim/scenario_files.h"
#include "sim/units.h"
#include "sim/ini_text.h"

enum sec_kind { SEC_NONE = 0, SEC_PLANT, SEC_RECEIVER, SEC_COMPRESSOR,
                SEC_ENGINE, SEC_RULES, SEC_PMS, SEC_FAULTS };

/* Where a name list or a scenario was given, for the late checks. */
typedef struct ref_line {
	int line;
	char text[256];
} ref_line;

typedef struct plant_read {
	as_plant_desc *d;
	ini_place at;        /* the place in the text, the first error */
	int head_line;       /* the line of the last [section] head */
	int open_head;       /* the head of the section opened */
	int kind;            /* enum sec_kind of the current section */
	int idx;             /* its record */
	char section[64];
	/* per record: the lines of its references */
	ref_line draws[AS_PLANT_MAX_ENGINES], charges[AS_PLANT_MAX_COMPRESSORS];
	int scen_line[AS_PLANT_MAX_ENGINES], role_line[AS_PLANT_MAX_ENGINES];
	int set_line[AS_PLANT_MAX_ENGINES][AS_PLANT_MAX_SETS];
	int sec_line[AS_PLANT_MAX_ENGINES];
	unsigned char given[AS_PLANT_MAX_RECEIVERS][3];
	unsigned char cgiven[AS_PLANT_MAX_COMPRESSORS][3];
	/* [pms]: its standby list (names resolved late) and its needed */
	ref_line standby;
	int needed_line;
	/* [faults]: its lines, read once the engines are loaded */
	int nfl;
	int fid[AS_PLANT_MAX_FAULTS];
	ref_line fline[AS_PLANT_MAX_FAULTS];
} plant_read;

static const char *const sec_words[] = { "plant", "receiver", "compressor",
                                         "engine", "rules", "pms",
                                         "faults" };
#define NSEC_WORDS ((int)(sizeof sec_words / sizeof sec_words[0]))
static const char *const plant_keys[] = { "name", "sync", NULL };
static const char *const recv_keys[] = { "volume", "pressure",
                                         "temperature", NULL };
static const char *const comp_keys[] = { "rate", "cut_in", "cut_out",
                                         "charges", NULL };
static const char *const pms_keys[] = { "standby", "mode", "delay",
                                        "on_failure", "attempts", "needed",
                                        "interval", NULL };
static const char *const pms_modes[] = { "simultaneous", "staggered", NULL };
static const char *const pms_failures[] = { "retry", "next", NULL };
#define PMS_ATTEMPTS_MAX 20
static const char *const eng_keys[] = { "scenario", "role", "draws", "set",
                                        NULL };
static const char *const role_names[AS_ROLE_COUNT] = {
	[AS_ROLE_GENSET] = "genset",
	[AS_ROLE_PROP_REVERSIBLE] = "prop-reversible",
	[AS_ROLE_PROP_CLUTCHED] = "prop-clutched",
	[AS_ROLE_EMERGENCY] = "emergency",
};

const char *
as_plant_role_name(as_plant_role r)
{
	return (unsigned)r < AS_ROLE_COUNT ? role_names[r] : NULL;
}

int
as_plant_role_parse(const char *name)
{
	for (int i = 0; i < AS_ROLE_COUNT; i++)
		if (strcmp(name, role_names[i]) == 0)
			return i;
	return -1;
}

void
plant_join(const char *dir, const char *name, char *out, size_t len)
{
	if (dir[0] == '\0' || name[0] == '/')
		snprintf(out, len, "%s", name);
	else
		snprintf(out, len, "%s/%s", dir, name);
}

/* A late error at a line of the file. */
static int rd_fail_at(plant_read *r, int line, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

static int
rd_fail_at(plant_read *r, int line, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(r->at.msg, sizeof r->at.msg, fmt, ap);
	va_end(ap);
	r->at.err_line = line > 0 ? line : 1;
	return -1;
}

/* The word of list nearest to w, for a did-you-mean. */
static const char *
nearest(const char *const *list, int n, const char *w)
{
	const char *best = list[0];
	int bd = as_edit_distance(w, best);

	for (int i = 1; i < n && list[i]; i++) {
		int dd = as_edit_distance(w, list[i]);
		if (dd < bd) {
			bd = dd;
			best = list[i];
		}
	}
	return best;
}

static int
count_of(const char *const *list)
{
	int n = 0;
	while (list[n])
		n++;
	return n;
}

/* inih's reader: one line, leading blanks and a ` # comment' dropped. */
static char *
rd_reader(char *str, int num, void *stream)
{
	plant_read *r = stream;

	if (ini_place_next(&r->at, str, num) == NULL)
		return NULL;
	/* a section's head: where a record opened (its errors' line) */
	if (str[0] == '[')
		r->head_line = r->at.line;
	return str;
}

/* A record's name: a letter, then letters, digits, '-' or '_'. */
static int
name_ok(const char *s)
{
	size_t n = strlen(s);

	if (n == 0 || n >= AS_PLANT_NAME_MAX ||
	    !((s[0] >= 'A' && s[0] <= 'Z') || (s[0] >= 'a' && s[0] <= 'z')))
		return 0;
	for (size_t i = 0; i < n; i++)
		if (!((s[i] >= 'A' && s[i] <= 'Z') || (s[i] >= 'a' && s[i] <= 'z') ||
		      (s[i] >= '0' && s[i] <= '9') || s[i] == '-' || s[i] == '_'))
			return 0;
	return 1;
}

/* Does any record of any kind already carry name? */
static int
name_taken(const as_plant_desc *d, const char *name)
{
	for (int i = 0; i < d->ne; i++)
		if (strcasecmp(d->eng[i].name, name) == 0)
			return 1;
	for (int i = 0; i < d->nr; i++)
		if (strcasecmp(d->rcv[i].name, name) == 0)
			return 1;
	for (int i = 0; i < d->nc; i++)
		if (strcasecmp(d->cmp[i].name, name) == 0)
			return 1;
	return 0;
}

/* A new [KIND NAME] section: its record opened. */
static int
open_section(plant_read *r, const char *section)
{
	as_plant_desc *d = r->d;
	char word[32] = "";
	const char *sp = strchr(section, ' ');
	const char *name = sp ? sp + 1 : "";
	size_t wl = sp ? (size_t)(sp - section) : strlen(section);
	int k = -1;

	snprintf(r->section, sizeof r->section, "%s", section);
	if (wl < sizeof word)
		memcpy(word, section, wl), word[wl] = '\0';
	for (int i = 0; i < NSEC_WORDS; i++)
		if (strcmp(word, sec_words[i]) == 0)
			k = i + 1;
	if (k < 0)
		return ini_place_fail(&r->at, "unknown section [%s]; did you mean [%s]? A plant "
		               "file has [plant], [receiver NAME], [compressor "
		               "NAME], [engine NAME], [rules], [pms] and [faults]",
		               section,
		               nearest(sec_words, NSEC_WORDS, word));
	r->kind = k;
	if (k == SEC_FAULTS && name[0])
		return ini_place_fail(&r->at, "[faults] takes no name; each line is ID = "
		               "the part and its fault");
	if (k == SEC_PLANT || k == SEC_RULES || k == SEC_PMS ||
	    k == SEC_FAULTS) {
		if (name[0] && k == SEC_PLANT)
			return ini_place_fail(&r->at, "[plant] takes no name; give it as "
			               "name = %s", name);
		if (name[0] && k == SEC_PMS)
			return ini_place_fail(&r->at, "[pms] takes no name; the plant has one "
			               "power management sequence");
		if (name[0])
			return ini_place_fail(&r->at, "[rules] takes no name; give the set's as "
			               "name = %s", name);
		return 1;
	}
	if (!name_ok(name))
		return ini_place_fail(&r->at, "[%s] needs a name: a letter, then letters, digits, "
		               "'-' or '_', at most %d characters ([%s G1])", word,
		               AS_PLANT_NAME_MAX - 1, word);
	if (name_taken(d, name))
		return ini_place_fail(&r->at, "duplicate name '%s'; each engine, receiver and "
		               "compressor needs a name of its own", name);
	if ((k == SEC_ENGINE && d->ne >= AS_PLANT_MAX_ENGINES) ||
	    (k == SEC_RECEIVER && d->nr >= AS_PLANT_MAX_RECEIVERS) ||
	    (k == SEC_COMPRESSOR && d->nc >= AS_PLANT_MAX_COMPRESSORS))
		return ini_place_fail(&r->at, "too many %ss; at most %d", word,
		               k == SEC_ENGINE ? AS_PLANT_MAX_ENGINES :
		               k == SEC_RECEIVER ? AS_PLANT_MAX_RECEIVERS :
		               AS_PLANT_MAX_COMPRESSORS);
	if (k == SEC_ENGINE) {
		r->idx = d->ne++;
		snprintf(d->eng[r->idx].name, AS_PLANT_NAME_MAX, "%s", name);
		r->sec_line[r->idx] = r->at.line;
	} else if (k == SEC_RECEIVER) {
		r->idx = d->nr++;
		snprintf(d->rcv[r->idx].name, AS_PLANT_NAME_MAX, "%s", name);
	} else {
		r->idx = d->nc++;
		snprintf(d->cmp[r->idx].name, AS_PLANT_NAME_MAX, "%s", name);
	}
	return 1;
}

/* A value with a unit, into *si; what names it in messages. */
static int
read_qty(plant_read *r, as_quantity q, const char *unit, const char *what,
         const char *value, double *si, double min, int min_open)
{
	char err[400];
	double v;

	if (unit_parse_named(q, unit, what, value, &v, err, sizeof err) != 0)
		return ini_place_fail(&r->at, "%s", err);
	if (min_open ? !(v > min) : !(v >= min))
		return ini_place_fail(&r->at, "%s = %s is out of range; it must be %s %g %s",
		               what, value, min_open ? "above" : "at least",
		               min == 0 ? 0.0 : min, unit);
	*si = v;
	return 1;
}

static int
unknown_key(plant_read *r, const char *const *keys, const char *name)
{
	return ini_place_fail(&r->at, "unknown key '%s' in [%s]; did you mean '%s'?", name,
	               r->section, nearest(keys, count_of(keys), name));
}

static int
plant_key(plant_read *r, const char *name, const char *value)
{
	as_plant_desc *d = r->d;

	if (strcmp(name, "name") == 0) {
		snprintf(d->name, sizeof d->name, "%s", value);
		return 1;
	}
	if (strcmp(name, "sync") == 0)
		return read_qty(r, AS_QTY_TIME, "s", "plant.sync", value, &d->sync,
		                0.0, 1);
	return unknown_key(r, plant_keys, name);
}

static int
receiver_key(plant_read *r, const char *name, const char *value)
{
	as_plant_receiver *rc = &r->d->rcv[r->idx];

	if (strcmp(name, "volume") == 0) {
		r->given[r->idx][0] = 1;
		return read_qty(r, AS_QTY_VOLUME, "m3", "receiver.volume", value,
		                &rc->volume, 0.0, 1);
	}
	if (strcmp(name, "pressure") == 0) {
		r->given[r->idx][1] = 1;
		return read_qty(r, AS_QTY_PRESSURE, "bar", "receiver.pressure",
		                value, &rc->pressure, 0.0, 0);
	}
	if (strcmp(name, "temperature") == 0) {
		r->given[r->idx][2] = 1;
		return read_qty(r, AS_QTY_TEMPERATURE, "K",
		                "receiver.temperature", value, &rc->temperature,
		                0.0, 1);
	}
	return unknown_key(r, recv_keys, name);
}

static int
keep_ref(plant_read *r, ref_line *ref, const char *value)
{
	if (strlen(value) >= sizeof ref->text)
		return ini_place_fail(&r->at, "list too long; at most %zu characters",
		               sizeof ref->text - 1);
	ref->line = r->at.line;
	snprintf(ref->text, sizeof ref->text, "%s", value);
	return 1;
}

static int
compressor_key(plant_read *r, const char *name, const char *value)
{
	as_plant_compressor *c = &r->d->cmp[r->idx];

	if (strcmp(name, "rate") == 0) {
		r->cgiven[r->idx][0] = 1;
		return read_qty(r, AS_QTY_VOLUME_FLOW, "m3/h", "compressor.rate",
		                value, &c->rate, 0.0, 1);
	}
	if (strcmp(name, "cut_in") == 0) {
		r->cgiven[r->idx][1] = 1;
		return read_qty(r, AS_QTY_PRESSURE, "bar", "compressor.cut_in",
		                value, &c->cut_in, 0.0, 0);
	}
	if (strcmp(name, "cut_out") == 0) {
		r->cgiven[r->idx][2] = 1;
		return read_qty(r, AS_QTY_PRESSURE, "bar", "compressor.cut_out",
		                value, &c->cut_out, 0.0, 1);
	}
	if (strcmp(name, "charges") == 0)
		return keep_ref(r, &r->charges[r->idx], value);
	return unknown_key(r, comp_keys, name);
}

/* One word of a list of choices, with a did-you-mean. */
static int
read_choice(plant_read *r, const char *what, const char *const *words,
            const char *value, int *out)
{
	for (int i = 0; words[i]; i++)
		if (strcmp(value, words[i]) == 0) {
			*out = i;
			return 1;
		}
	return ini_place_fail(&r->at, "%s = %s is not one of %s, %s; did you mean '%s'?",
	               what, value, words[0], words[1],
	               nearest(words, count_of(words), value));
}

/* A whole number from lo to hi. */
static int
read_count(plant_read *r, const char *what, const char *value, int lo,
           int hi, int *out)
{
	char *end;
	long v = strtol(value, &end, 10);

	if (end == value || *end != '\0' || v < lo || v > hi)
		return ini_place_fail(&r->at, "%s = %s: give a whole number from %d to %d",
		               what, value, lo, hi);
	*out = (int)v;
	return 1;
}

static int
pms_key(plant_read *r, const char *name, const char *value)
{
	as_pms *m = &r->d->pms;
	int k;

	if (strcmp(name, "standby") == 0)
		return keep_ref(r, &r->standby, value);
	if (strcmp(name, "mode") == 0) {
		if (!read_choice(r, "pms.mode", pms_modes, value, &k))
			return 0;
		m->mode = (as_pms_mode)k;
		return 1;
	}
	if (strcmp(name, "on_failure") == 0) {
		if (!read_choice(r, "pms.on_failure", pms_failures, value, &k))
			return 0;
		m->on_failure = (as_pms_on_failure)k;
		return 1;
	}
	if (strcmp(name, "delay") == 0)
		return read_qty(r, AS_QTY_TIME, "s", "pms.delay", value, &m->delay,
		                0.0, 0);
	if (strcmp(name, "interval") == 0)
		return read_qty(r, AS_QTY_TIME, "s", "pms.interval", value,
		                &m->interval, 0.0, 0);
	if (strcmp(name, "attempts") == 0)
		return read_count(r, "pms.attempts", value, 1, PMS_ATTEMPTS_MAX,
		                  &m->attempts);
	if (strcmp(name, "needed") == 0) {
		r->needed_line = r->at.line;
		return read_count(r, "pms.needed", value, 1, AS_PLANT_MAX_ENGINES,
		                  &m->needed);
	}
	return unknown_key(r, pms_keys, name);
}

static int
engine_key(plant_read *r, const char *name, const char *value)
{
	as_plant_engine *e = &r->d->eng[r->idx];
	int role;

	if (strcmp(name, "scenario") == 0) {
		if (!value[0] || strlen(value) >= sizeof e->scenario)
			return ini_place_fail(&r->at, "scenario needs a file name (at most %zu "
			               "characters)", sizeof e->scenario - 1);
		snprintf(e->scenario, sizeof e->scenario, "%s", value);
		r->scen_line[r->idx] = r->at.line;
		return 1;
	}
	if (strcmp(name, "role") == 0) {
		role = as_plant_role_parse(value);
		if (role < 0)
			return ini_place_fail(&r->at, "unknown role '%s'; did you mean '%s'? (genset, "
			               "prop-reversible, prop-clutched, emergency)",
			               value, nearest(role_names, AS_ROLE_COUNT, value));
		e->role = (as_plant_role)role;
		r->role_line[r->idx] = r->at.line;
		return 1;
	}
	if (strcmp(name, "draws") == 0)
		return keep_ref(r, &r->draws[r->idx], value);
	if (strcmp(name, "set") == 0) {
		if (e->nsets >= AS_PLANT_MAX_SETS)
			return ini_place_fail(&r->at, "too many set lines; at most %d an engine",
			               AS_PLANT_MAX_SETS);
		if (strlen(value) >= sizeof e->sets[0])
			return ini_place_fail(&r->at, "set line too long; at most %zu characters",
			               sizeof e->sets[0] - 1);
		r->set_line[r->idx][e->nsets] = r->at.line;
		snprintf(e->sets[e->nsets++], sizeof e->sets[0], "%s", value);
		return 1;
	}
	return unknown_key(r, eng_keys, name);
}

/* "ID = WORDS" kept for finish (the engines' names and cylinders are
 * known only then). */
static int
faults_key(plant_read *r, const char *name, const char *value)
{
	char *end;
	long id = strtol(name, &end, 10);

	if (end == name || *end != '\0' || id < 1 || id > 1000000)
		return ini_place_fail(&r->at, "'%s' is not a fault id; a [faults] line is ID = "
		               "the part and its fault, e.g. 1 = receiver R1 "
		               "isolated", name);
	if (r->nfl > 0 && id <= r->fid[r->nfl - 1])
		return ini_place_fail(&r->at, "fault %ld after fault %d; the ids rise down the "
		               "section", id, r->fid[r->nfl - 1]);
	if (r->nfl == AS_PLANT_MAX_FAULTS)
		return ini_place_fail(&r->at, "too many faults; at most %d",
		               AS_PLANT_MAX_FAULTS);
	if (keep_ref(r, &r->fline[r->nfl], value) == 0)
		return 0;
	r->fid[r->nfl++] = (int)id;
	return 1;
}

/* The [faults] lines read against the loaded engines. */
static int
finish_faults(plant_read *r)
{
	as_plant_desc *d = r->d;
	char why[600];

	for (int k = 0; k < r->nfl; k++) {
		plant_prepared *f = &d->faults[k];
		f->id = r->fid[k];
		if (plant_fault_read(d, 0.0, r->fline[k].text, &f->pf, why,
		                     sizeof why) != 0)
			return rd_fail_at(r, r->fline[k].line, "fault %d: %s", f->id,
			                  why);
		if (f->pf.part != AS_PP_ENGINE && d->ne < 2)
			return rd_fail_at(r, r->fline[k].line, "fault %d: a plant of "
			                  "one engine runs its engine's own air plant; "
			                  "give the receiver's faults in its scenario",
			                  f->id);
		for (int i = 0; i < d->ne; i++)
			for (int j = 0; j < as_scenario_fault_count(d->sc[i]); j++)
				if (as_scenario_fault_at(d->sc[i], j, NULL) >= f->id)
					return rd_fail_at(r, r->fline[k].line, "fault %d: "
					                  "engine %s's scenario has fault "
					                  "#%d; the plant's ids come above its "
					                  "engines' own", f->id,
					                  d->eng[i].name,
					                  as_scenario_fault_at(d->sc[i], j,
					                                       NULL));
		d->nfaults = k + 1;
	}
	return 0;
}

static int
rd_handler(void *ud, const char *section, const char *name,
           const char *value)
{
	plant_read *r = ud;

	if (r->at.err_line)
		return 0;
	if (r->head_line != r->open_head || r->kind == SEC_NONE) {
		if (!section[0])
			return ini_place_fail(&r->at, "'%s' before any section; begin with [plant] "
			               "or [engine NAME]", name);
		int here = r->at.line;
		r->at.line = r->head_line;
		int ok = open_section(r, section);
		r->open_head = r->head_line;
		r->at.line = here;
		if (!ok)
			return 0;
	}
	switch (r->kind) {
	case SEC_PLANT:
		return plant_key(r, name, value);
	case SEC_RECEIVER:
		return receiver_key(r, name, value);
	case SEC_COMPRESSOR:
		return compressor_key(r, name, value);
	case SEC_RULES:
		return 1;    /* the rules' own reader takes the section (finish) */
	case SEC_PMS:
		return pms_key(r, name, value);
	case SEC_FAULTS:
		return faults_key(r, name, value);
	default:
		return engine_key(r, name, value);
	}
}

/* Receiver names in text ("R1 R2", commas allowed) into a bit set. */
static int
resolve_list(plant_read *r, const ref_line *ref, const char *who,
             unsigned *out)
{
	const as_plant_desc *d = r->d;
	char buf[256], *save = NULL;
	unsigned bits = 0;

	snprintf(buf, sizeof buf, "%s", ref->text);
	for (char *w = strtok_r(buf, " ,\t", &save); w;
	     w = strtok_r(NULL, " ,\t", &save)) {
		int k = -1;
		const char *names[AS_PLANT_MAX_RECEIVERS + 1];

		for (int i = 0; i < d->nr; i++) {
			names[i] = d->rcv[i].name;
			if (strcasecmp(w, d->rcv[i].name) == 0)
				k = i;
		}
		names[d->nr] = NULL;
		if (k < 0 && d->nr == 0)
			return rd_fail_at(r, ref->line, "%s names receiver '%s', but the "
			                  "plant has no receivers; add a [receiver %s]",
			                  who, w, w);
		if (k < 0)
			return rd_fail_at(r, ref->line, "%s names receiver '%s', which "
			                  "does not exist; did you mean '%s'?", who, w,
			                  nearest(names, d->nr, w));
		bits |= 1u << k;
	}
	if (bits == 0)
		return rd_fail_at(r, ref->line, "%s names no receiver; give one or "
		                  "more receiver names", who);
	*out = bits;
	return 0;
}

/* [pms] standby's engine names into the PMS's order of asking. */
static int
resolve_standby(plant_read *r)
{
	as_plant_desc *d = r->d;
	as_pms *m = &d->pms;
	char buf[256], *save = NULL;
	const char *names[AS_PLANT_MAX_ENGINES + 1];

	for (int i = 0; i < d->ne; i++)
		names[i] = d->eng[i].name;
	names[d->ne] = NULL;
	snprintf(buf, sizeof buf, "%s", r->standby.text);
	m->nstandby = 0;
	for (char *w = strtok_r(buf, " ,\t", &save); w;
	     w = strtok_r(NULL, " ,\t", &save)) {
		int k = as_plant_desc_find(d, w);
		if (k < 0)
			return rd_fail_at(r, r->standby.line, "pms.standby names "
			                  "engine '%s', which does not exist; did you "
			                  "mean '%s'?", w, nearest(names, d->ne, w));
		for (int j = 0; j < m->nstandby; j++)
			if (m->standby[j] == k)
				return rd_fail_at(r, r->standby.line, "pms.standby names "
				                  "%s twice; name each engine once, in the "
				                  "order the PMS asks them", w);
		m->standby[m->nstandby++] = k;
	}
	if (m->nstandby == 0)
		return rd_fail_at(r, r->standby.line, "pms.standby names no "
		                  "engine; give the standby engines' names");
	return 0;
}

/* The sequence once the engines are known: the standby list (given, or
 * every generator set) and how many of them must run. */
static int
finish_pms(plant_read *r)
{
	as_pms *m = &r->d->pms, def;

	as_pms_default(r->d, &def);
	if (r->standby.line == 0) {
		m->nstandby = def.nstandby;
		memcpy(m->standby, def.standby, sizeof m->standby);
	} else if (resolve_standby(r) != 0)
		return -1;
	if (r->needed_line == 0)
		m->needed = m->nstandby;
	else if (m->needed > m->nstandby)
		return rd_fail_at(r, r->needed_line, "pms.needed = %d, but the "
		                  "plant has %d standby engine%s; at most %d can be "
		                  "needed", m->needed, m->nstandby,
		                  m->nstandby == 1 ? "" : "s", m->nstandby);
	return 0;
}

/* Engine i's scenario loaded and its overrides set. */
static int
load_engine(plant_read *r, int i)
{
	as_plant_desc *d = r->d;
	as_plant_engine *e = &d->eng[i];
	char path[AS_PATH_MAX * 2], err[700];

	plant_join(d->dir, e->scenario, path, sizeof path);
	d->sc[i] = as_scenario_load(path, err, sizeof err);
	if (d->sc[i] == NULL)
		return rd_fail_at(r, r->scen_line[i], "engine %s: scenario %s: %s",
		                  e->name, e->scenario, err);
	for (int k = 0; k < e->nsets; k++) {
		char buf[160], *sp;

		snprintf(buf, sizeof buf, "%s", e->sets[k]);
		sp = strpbrk(buf, " \t");
		if (sp == NULL)
			return rd_fail_at(r, r->set_line[i][k], "set needs a parameter "
			                  "and a value (set = fuel.logic crank)");
		*sp++ = '\0';
		while (*sp == ' ' || *sp == '\t')
			sp++;
		if (as_scenario_set(d->sc[i], buf, sp, err, sizeof err) != 0)
			return rd_fail_at(r, r->set_line[i][k], "engine %s: %s",
			                  e->name, err);
	}
	return 0;
}

/* After the last line: what every record needs, the names resolved,
 * the scenarios loaded. */
static int
finish(plant_read *r)
{
	as_plant_desc *d = r->d;
	static const char *const rk[3] = { "volume", "pressure", "temperature" };
	static const char *const ck[3] = { "rate", "cut_in", "cut_out" };
	char who[64];

	if (d->ne == 0)
		return rd_fail_at(r, r->at.line, "the plant has no engine; add an "
		                  "[engine NAME] with scenario, role and draws");
	for (int i = 0; i < d->nr; i++)
		for (int k = 0; k < 3; k++)
			if (!r->given[i][k])
				return rd_fail_at(r, r->at.line, "receiver %s has no %s; a "
				                  "receiver needs volume, pressure and "
				                  "temperature", d->rcv[i].name, rk[k]);
	for (int i = 0; i < d->nc; i++) {
		for (int k = 0; k < 3; k++)
			if (!r->cgiven[i][k])
				return rd_fail_at(r, r->at.line, "compressor %s has no %s; a "
				                  "compressor needs rate, cut_in, cut_out "
				                  "and charges", d->cmp[i].name, ck[k]);
		if (!(d->cmp[i].cut_in < d->cmp[i].cut_out))
			return rd_fail_at(r, r->at.line, "compressor %s: cut_in must be "
			                  "below cut_out", d->cmp[i].name);
		snprintf(who, sizeof who, "compressor %s: charges", d->cmp[i].name);
		if (r->charges[i].line == 0)
			return rd_fail_at(r, r->at.line, "compressor %s has no charges; "
			                  "name the receivers it charges",
			                  d->cmp[i].name);
		if (resolve_list(r, &r->charges[i], who, &d->cmp[i].charges) != 0)
			return -1;
	}
	for (int i = 0; i < d->ne; i++) {
		snprintf(who, sizeof who, "engine %s: draws", d->eng[i].name);
		if (!r->scen_line[i])
			return rd_fail_at(r, r->sec_line[i], "engine %s has no "
			                  "scenario; give scenario = FILE.ini",
			                  d->eng[i].name);
		if (!r->role_line[i])
			return rd_fail_at(r, r->sec_line[i], "engine %s has no role; "
			                  "give role = genset, prop-reversible, "
			                  "prop-clutched or emergency", d->eng[i].name);
		if (r->draws[i].line == 0)
			return rd_fail_at(r, r->sec_line[i], "engine %s draws on no "
			                  "receiver; give draws = RECEIVER ...",
			                  d->eng[i].name);
		if (resolve_list(r, &r->draws[i], who, &d->eng[i].draws) != 0 ||
		    load_engine(r, i) != 0)
			return -1;
	}
	if (finish_faults(r) != 0)
		return -1;
	return finish_pms(r);
}

static as_plant_desc *
desc_new(const char *path)
{
	as_plant_desc *d = calloc(1, sizeof *d);
	const char *base;

	if (d == NULL)
		return NULL;
	snprintf(d->path, sizeof d->path, "%s", path);
	sc_dir_part(path, d->dir, sizeof d->dir);
	base = strrchr(path, '/');
	snprintf(d->name, sizeof d->name, "%s", base ? base + 1 : path);
	char *dot = strrchr(d->name, '.');
	if (dot && strcmp(dot, ".ini") == 0)
		*dot = '\0';
	d->sync = PLANT_SYNC_DEFAULT;
	as_rules_default(&d->rules);
	as_pms_default(d, &d->pms);
	return d;
}

as_plant_desc *
as_plant_desc_parse(const char *text, const char *path, char *err,
                    size_t errlen)
{
	plant_read *r = calloc(1, sizeof *r);
	as_plant_desc *d = desc_new(path);
	unit_locale loc;
	int rc;

	if (r == NULL || d == NULL) {
		free(r);
		free(d);
		snprintf(err, errlen, "%s: out of memory", path);
		return NULL;
	}
	r->d = d;
	r->at.pos = text;
	unit_locale_push(&loc);
	rc = ini_parse_stream(rd_reader, r, rd_handler, r);
	if (rc > 0 && !r->at.err_line) {
		r->at.err_line = rc;
		snprintf(r->at.msg, sizeof r->at.msg, "not an INI line; use [section], "
		         "key = value or a # comment");
	}
	if (!r->at.err_line)
		finish(r);
	unit_locale_pop(&loc);
	if (r->at.err_line) {
		snprintf(err, errlen, "%s:%d: %s", path, r->at.err_line, r->at.msg);
		free(r);
		as_plant_desc_free(d);
		return NULL;
	}
	free(r);
	/* [rules] is the class rules' own format (class_rules_ini.c), read
	 * by their reader over the whole text: it skips the plant's sections
	 * and names its own lines */
	if (as_rules_load_text(&d->rules, path, text, 0, err, errlen) != 0) {
		as_plant_desc_free(d);
		return NULL;
	}
	return d;
}

as_plant_desc *
as_plant_desc_load(const char *path, char *err, size_t errlen)
{
	sc_source src;
	as_plant_desc *d;

	if (sc_source_open("", 0, path, &src, err, errlen) != 0)
		return NULL;
	if (src.embedded) {
		snprintf(err, errlen, "cannot read '%s': no such plant file", path);
		sc_source_free(&src);
		return NULL;
	}
	d = as_plant_desc_parse(src.text, path, err, errlen);
	sc_source_free(&src);
	return d;
}
