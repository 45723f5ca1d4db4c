/*
 * plant_fault_file.c - a plant's faults in its file: the [faults]
 * section (ID = WORDS, the words `inject' takes with the part named
 * first: "engine G2 misfire 3", "receiver R1 leak 0.01 kg/s at 2 s"),
 * written from a running plant's table (as_plant_save) and read back
 * into the description, whose faults every plant made from it starts
 * with.  A scenario file holds one engine's faults; the plant's own
 * (a receiver's, a compressor's) and those injected into one engine of
 * the plant belong to the plant, so its file keeps them.
 */
#include "sim/plant_impl.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/words.h"
#include "sim/units.h"

/* inih's longest line less its end: a fault saved as one line. */
#define PF_LINE_MAX 198

/* " for D s" when the fault lasts D. */
static void
duration_words(const as_fault *f, char *buf, size_t len)
{
	char d[40];

	buf[0] = '\0';
	if (f->duration > 0) {
		unit_shortest(f->duration, d, sizeof d);
		snprintf(buf, len, " for %s s", d);
	}
}

int
plant_fault_words(const as_plant_desc *d, const as_plant_fault *pf,
                  char *buf, size_t len)
{
	char what[64], trig[512] = "", dur[48], rate[40];

	if (pf->part == AS_PP_ENGINE) {
		char f[600];
		as_fault_format(&pf->f, f, sizeof f);
		return snprintf(buf, len, "engine %s %s", d->eng[pf->index].name, f);
	}
	if (pf->kind == AS_PF_LEAK) {
		unit_shortest(pf->f.value, rate, sizeof rate);
		snprintf(what, sizeof what, "leak %s kg/s", rate);
	} else {
		snprintf(what, sizeof what, "%s", pf->kind == AS_PF_ISOLATED ?
		         "isolated" : "failed");
	}
	as_fault_trigger_format(&pf->f, trig, sizeof trig);
	duration_words(&pf->f, dur, sizeof dur);
	return snprintf(buf, len, "%s %s %s%s%s%s", pf->part == AS_PP_RECEIVER ?
	                "receiver" : "compressor", pf->part == AS_PP_RECEIVER ?
	                d->rcv[pf->index].name : d->cmp[pf->index].name, what,
	                trig[0] ? " " : "", trig, dur);
}

/* "engine NAME FAULT...": the engine's fault for that engine. */
static int
read_engine(const as_plant_desc *d, double now, const char *text,
            as_plant_fault *out, char *err, size_t errlen)
{
	char name[AS_PLANT_NAME_MAX + 8];
	const char *rest = text + strlen("engine");
	size_t n;
	int i;

	rest += strspn(rest, " \t");
	n = strcspn(rest, " \t");
	if (n == 0 || n >= sizeof name) {
		snprintf(err, errlen, "engine which? e.g. engine %s misfire 3",
		         d->eng[0].name);
		return -1;
	}
	memcpy(name, rest, n);
	name[n] = '\0';
	if ((i = as_plant_desc_find(d, name)) < 0) {
		snprintf(err, errlen, "no engine '%s' in plant %s", name, d->name);
		return -1;
	}
	rest += n;
	rest += strspn(rest, " \t");
	memset(out, 0, sizeof *out);
	out->part = AS_PP_ENGINE;
	out->index = i;
	out->kind = AS_PF_ENGINE;
	return as_fault_parse(rest, plant_desc_cylinders(d, i), now, &out->f,
	                      err, errlen);
}

int
plant_fault_read(const as_plant_desc *d, double now, const char *text,
                 as_plant_fault *out, char *err, size_t errlen)
{
	text += strspn(text, " \t");
	if (strncmp(text, "engine", 6) == 0 && (text[6] == ' ' ||
	                                        text[6] == '\t'))
		return read_engine(d, now, text, out, err, errlen);
	if (strncmp(text, "receiver", 8) != 0 &&
	    strncmp(text, "compressor", 10) != 0) {
		snprintf(err, errlen, "a plant's fault begins with the part it is "
		         "for: engine NAME FAULT, receiver NAME isolated|leak "
		         "RATE, or compressor NAME failed, then [WHEN] [for D]");
		return -1;
	}
	return plant_fault_parse_desc(d, now, text, out, err, errlen);
}

void
plant_faults_write(FILE *fp, const as_plant_desc *d)
{
	char words[700];

	if (d->nfaults == 0)
		return;
	fprintf(fp, "\n[faults]\n# the plant's prepared faults, ID = the part "
	        "and the words 'inject' takes\n");
	for (int k = 0; k < d->nfaults; k++) {
		plant_fault_words(d, &d->faults[k].pf, words, sizeof words);
		fprintf(fp, "%d = %s\n", d->faults[k].id, words);
	}
}

int
plant_faults_same(const as_plant_desc *a, const as_plant_desc *b)
{
	char x[700], y[700];

	if (a->nfaults != b->nfaults)
		return 0;
	for (int k = 0; k < a->nfaults; k++) {
		plant_fault_words(a, &a->faults[k].pf, x, sizeof x);
		plant_fault_words(b, &b->faults[k].pf, y, sizeof y);
		if (a->faults[k].id != b->faults[k].id || strcmp(x, y) != 0)
			return 0;
	}
	return 1;
}

/* p's description with the faults of p's table in place of its own:
 * what a plant file of p says (NULL with why). */
static as_plant_desc *
desc_with_table(const as_plant *p, char *err, size_t errlen)
{
	as_plant_desc *d = as_plant_desc_dup(p->d);
	char words[700];

	if (d == NULL) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	d->nfaults = p->faults.n;
	for (int k = 0; k < p->faults.n; k++) {
		const plant_fslot *sl = &p->faults.slot[k];
		int n = snprintf(NULL, 0, "%d = ", sl->id) +
		        plant_fault_words(d, &sl->pf, words, sizeof words);
		if (n > PF_LINE_MAX) {
			snprintf(err, errlen, "fault #%d takes %d characters in a "
			         "plant file, and a line holds %d: shorten its "
			         "condition", sl->id, n, PF_LINE_MAX);
			as_plant_desc_free(d);
			return NULL;
		}
		d->faults[k].id = sl->id;
		d->faults[k].pf = sl->pf;
	}
	return d;
}

char *
as_plant_text(const as_plant *p, const char *dir, char *err, size_t errlen)
{
	as_plant_desc *d = desc_with_table(p, err, errlen);
	char *t;

	if (d == NULL)
		return NULL;
	if ((t = as_plant_desc_text(d, dir)) == NULL)
		snprintf(err, errlen, "out of memory");
	as_plant_desc_free(d);
	return t;
}

int
as_plant_save(const as_plant *p, const char *path, char *err, size_t errlen)
{
	as_plant_desc *d = desc_with_table(p, err, errlen);
	int rc;

	if (d == NULL)
		return -1;
	rc = as_plant_desc_save(d, path, err, errlen);
	as_plant_desc_free(d);
	return rc;
}
