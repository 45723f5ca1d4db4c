/*
 * plant_fault_parse.c - a plant's fault in the words an instructor types:
 * "receiver R1 isolated", "receiver R2 leak 0.05 kg/s after 2 s",
 * "compressor C1 failed when bottle < 26 bar", and an engine's fault for
 * one engine; and the words to show them by.
 */
#include "sim/plant_impl.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "airstart/params.h"
#include "airstart/words.h"
#include "sim/faults.h"

#define WORDS_MAX 80

int
plant_desc_cylinders(const as_plant_desc *d, int i)
{
	char buf[32];

	if (as_scenario_format(d->sc[i], "engine.cylinders", buf,
	                       sizeof buf) != 0)
		return 0;
	return (int)strtol(buf, NULL, 10);
}

int
as_plant_engine_fault_parse(const as_plant *p, int i, const char *text,
                            as_plant_fault *out, char *err, size_t errlen)
{
	const as_sim *s;
	const as_metrics *m;
	double now = 0.0;

	if (i < 0 || i >= p->d->ne) {
		snprintf(err, errlen, "no engine %d in the plant", i + 1);
		return -1;
	}
	s = p->sim[i];
	m = as_sim_metrics(s);
	/* "after T" counts from the engine's clock in a start under way */
	if (m->started && !m->ended && as_sim_state(s) != AS_SEQ_STOPPED)
		now = plant_seam_time(s);
	memset(out, 0, sizeof *out);
	out->part = AS_PP_ENGINE;
	out->index = i;
	out->kind = AS_PF_ENGINE;
	return as_fault_parse(text, plant_desc_cylinders(p->d, i), now, &out->f,
	                      err, errlen);
}

/* The receiver or compressor named (case-insensitive), or -1 with the
 * nearest name and every one there is in err. */
static int
part_named(const as_plant_desc *d, as_plant_part part, const char *name,
           char *err, size_t errlen)
{
	int n = part == AS_PP_RECEIVER ? d->nr : d->nc, best = -1, bd = 1 << 30;
	char list[AS_PLANT_MAX_RECEIVERS * (AS_PLANT_NAME_MAX + 2) + 8] = "";
	const char *what = part == AS_PP_RECEIVER ? "receiver" : "compressor";

	for (int k = 0; k < n; k++) {
		const char *nm = part == AS_PP_RECEIVER ? d->rcv[k].name :
		                 d->cmp[k].name;
		int dist;
		if (strcasecmp(nm, name) == 0)
			return k;
		dist = as_edit_distance(name, nm);
		if (dist < bd) {
			bd = dist;
			best = k;
		}
		strcat(list, k ? ", " : "");
		strcat(list, nm);
	}
	if (n == 0) {
		snprintf(err, errlen, "plant %s has no %ss", d->name, what);
		return -1;
	}
	if (best >= 0 && bd <= 2)
		snprintf(err, errlen, "no %s '%s' in plant %s; did you mean '%s'? "
		         "(its %ss: %s)", what, name, d->name, part ==
		         AS_PP_RECEIVER ? d->rcv[best].name : d->cmp[best].name,
		         what, list);
	else
		snprintf(err, errlen, "no %s '%s' in plant %s; its %ss: %s", what,
		         name, d->name, what, list);
	return -1;
}

static int
is_trigger_word(const char *w)
{
	return strcmp(w, "at") == 0 || strcmp(w, "after") == 0 ||
	       strcmp(w, "on") == 0 || strcmp(w, "for") == 0 ||
	       strcmp(w, "when") == 0;
}

/* The words from k on joined with blanks. */
static void
join_from(char **w, int n, int k, char *out, size_t len)
{
	out[0] = '\0';
	for (; k < n; k++) {
		strncat(out, out[0] ? " " : "", len - strlen(out) - 1);
		strncat(out, w[k], len - strlen(out) - 1);
	}
}

/* A condition of the plant's own faults reads the plant's time, the
 * part's pressure and events; an engine's speed or turns are not the
 * receiver's. */
static int
when_for_plant(const as_fault *f, char *err, size_t errlen)
{
	if (f->trigger != AS_TRIG_WHEN)
		return 0;
	for (int k = 0; k < f->when.n; k++)
		if (f->when.atom[k].var == AS_CV_SPEED ||
		    f->when.atom[k].var == AS_CV_REVS) {
			snprintf(err, errlen, "fault trigger: %s belongs to an "
			         "engine; a fault of the plant's air reads time (the "
			         "plant's clock), bottle (its receiver's pressure) "
			         "and event NAME (of any engine)",
			         as_cond_var_name(f->when.atom[k].var));
			return -1;
		}
	return 0;
}

/* "leak RATE": the rate's words up to the trigger, kg/s by default. */
static int
leak_rate(char **w, int n, int *k, double *out, char *err, size_t errlen)
{
	char text[128] = "", msg[256];
	int j = *k;

	for (; j < n && !is_trigger_word(w[j]); j++) {
		strncat(text, text[0] ? " " : "", sizeof text - strlen(text) - 1);
		strncat(text, w[j], sizeof text - strlen(text) - 1);
	}
	if (j == *k) {
		snprintf(err, errlen, "receiver leak: how much? e.g. leak 0.05 "
		         "kg/s (allowed %g .. %g kg/s)", AS_PLANT_LEAK_MIN,
		         AS_PLANT_LEAK_MAX);
		return -1;
	}
	*k = j;
	if (as_unit_parse(AS_QTY_MASS_FLOW, "kg/s", text, out, msg,
	                  sizeof msg) != 0) {
		snprintf(err, errlen, "receiver leak rate: %s", msg);
		return -1;
	}
	if (!(*out >= AS_PLANT_LEAK_MIN && *out <= AS_PLANT_LEAK_MAX)) {
		snprintf(err, errlen, "receiver leak rate %g kg/s is out of "
		         "range; allowed %g .. %g kg/s", *out, AS_PLANT_LEAK_MIN,
		         AS_PLANT_LEAK_MAX);
		return -1;
	}
	return 0;
}

/* After the part and its name: the kind's word and its arguments. */
static int
kind_args(as_plant_part part, char **w, int n, int *k, as_plant_fault *out,
          char *err, size_t errlen)
{
	const char *kw = *k < n ? w[*k] : "";

	(*k)++;
	if (part == AS_PP_COMPRESSOR) {
		if (strcmp(kw, "failed") == 0) {
			out->kind = AS_PF_FAILED;
			return 0;
		}
		snprintf(err, errlen, "compressor %s: '%s'; a compressor's fault "
		         "is: failed", w[1], kw);
		return -1;
	}
	if (strcmp(kw, "isolated") == 0) {
		out->kind = AS_PF_ISOLATED;
		return 0;
	}
	if (strcmp(kw, "leak") == 0) {
		out->kind = AS_PF_LEAK;
		return leak_rate(w, n, k, &out->f.value, err, errlen);
	}
	snprintf(err, errlen, "receiver %s: '%s'; a receiver's faults are: "
	         "isolated, leak RATE", w[1], kw);
	return -1;
}

int
as_plant_fault_parse(const as_plant *p, const char *text,
                     as_plant_fault *out, char *err, size_t errlen)
{
	return plant_fault_parse_desc(p->d, p->t, text, out, err, errlen);
}

int
plant_fault_parse_desc(const as_plant_desc *d, double now, const char *text,
                       as_plant_fault *out, char *err, size_t errlen)
{
	char buf[512], *w[WORDS_MAX], *save = NULL, trig[512];
	int n = 0, k = 2;
	as_plant_fault pf;
	as_fault tf;
	double value;

	if (strlen(text) >= sizeof buf) {
		snprintf(err, errlen, "a fault of at most %zu characters",
		         sizeof buf - 1);
		return -1;
	}
	strcpy(buf, text);
	for (char *s = strtok_r(buf, " \t\r\n", &save); s != NULL && n < WORDS_MAX;
	     s = strtok_r(NULL, " \t\r\n", &save))
		w[n++] = s;
	memset(&pf, 0, sizeof pf);
	if (n < 1 || (strcmp(w[0], "receiver") != 0 &&
	              strcmp(w[0], "compressor") != 0)) {
		snprintf(err, errlen, "usage: receiver NAME isolated|leak RATE, "
		         "or compressor NAME failed, then [WHEN] [for D]");
		return -1;
	}
	pf.part = w[0][0] == 'r' ? AS_PP_RECEIVER : AS_PP_COMPRESSOR;
	if (n < 3) {
		snprintf(err, errlen, "usage: %s", pf.part == AS_PP_RECEIVER ?
		         "receiver NAME isolated|leak RATE [WHEN] [for D]" :
		         "compressor NAME failed [WHEN] [for D]");
		return -1;
	}
	if ((pf.index = part_named(d, pf.part, w[1], err, errlen)) < 0 ||
	    kind_args(pf.part, w, n, &k, &pf, err, errlen) != 0)
		return -1;
	if (k < n && !is_trigger_word(w[k])) {
		snprintf(err, errlen, "unexpected '%s'; after the fault come at T, "
		         "after T, on EVENT [+ DELAY], when COND and for D", w[k]);
		return -1;
	}
	join_from(w, n, k, trig, sizeof trig);
	if (fault_parse_trigger(trig, now, &tf, err, errlen) != 0 ||
	    when_for_plant(&tf, err, errlen) != 0)
		return -1;
	value = pf.f.value;
	pf.f = tf;
	pf.f.value = value;
	*out = pf;
	return 0;
}

void
as_plant_fault_describe(const as_plant_fault *pf, char *buf, size_t len)
{
	switch (pf->kind) {
	case AS_PF_ISOLATED:
		snprintf(buf, len, "isolated");
		break;
	case AS_PF_LEAK:
		snprintf(buf, len, "leak %g kg/s", pf->f.value);
		break;
	case AS_PF_FAILED:
		snprintf(buf, len, "failed");
		break;
	default:
		as_fault_describe(&pf->f, buf, len);
		break;
	}
}

const char *
as_plant_fault_part_name(const as_plant *p, const as_plant_fault *pf)
{
	switch (pf->part) {
	case AS_PP_ENGINE:
		return pf->index >= 0 && pf->index < p->d->ne ?
		       p->d->eng[pf->index].name : "?";
	case AS_PP_RECEIVER:
		return pf->index >= 0 && pf->index < p->d->nr ?
		       p->d->rcv[pf->index].name : "?";
	default:
		return pf->index >= 0 && pf->index < p->d->nc ?
		       p->d->cmp[pf->index].name : "?";
	}
}
