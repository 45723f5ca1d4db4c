/*
 * snapshot_file.c - a snapshot to a file and back.  The file is a magic
 * line and tagged records (a 4-byte tag, a 64-bit length, the bytes, their
 * runs of zeros squeezed out and a checksum over them: airstart/zrun.h);
 * the scenario and simulation records are the engine's own images
 * (checked there for build and damage), the scenario as set (SCEN) first
 * and whole, the scenario as loaded and the simulation after it, leaving
 * out the starter table they share with it.  Written with as_file_write,
 * so a failed save never leaves half a snapshot over a good one.
 */
#include "cli/snapshot.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <stddef.h>
#include <string.h>

#include "airstart/files.h"
#include "airstart/plant.h"
#include "airstart/zrun.h"
#include "cli/runs.h"

#define SNAP_MAGIC "airstart snapshot 2\n"
#define SNAP_FILE_MAX (256L << 20)   /* bytes: far above any session */

/*
 * The file names each field of the session (session.h) in its own record,
 * as the reader must check each: a field added to cmd_session needs its
 * record here too.  The build stops until it has one: the fields written
 * below are the whole struct (which has no padding to hide one in).
 */
#define SES_SIZE(f) sizeof ((cmd_session *)0)->f
_Static_assert(sizeof(cmd_session) ==
               SES_SIZE(sc) + SES_SIZE(loaded) + SES_SIZE(sim) +
               SES_SIZE(runs) + SES_SIZE(plant) + SES_SIZE(plant_sel) +
               SES_SIZE(events_shown) +
               SES_SIZE(ncampaigns) + SES_SIZE(campaigns) + SES_SIZE(ex) +
               SES_SIZE(answers),
               "cmd_session has a field the snapshot file does not write "
               "(or padding): give it a record here");

/* An ANSW record is the table with room for up to ANSWERS_MAX entries: a
 * snapshot written when the table was smaller (128) still loads. */
static size_t
answers_rec_holds(size_t n)
{
	return (n - offsetof(ses_answers, a)) / sizeof(ses_answer);
}

static int
answers_rec_fits(size_t n)
{
	size_t head = offsetof(ses_answers, a);

	return n >= head && (n - head) % sizeof(ses_answer) == 0 &&
	       answers_rec_holds(n) <= ANSWERS_MAX;
}

/* The snapshot's small fields, as one record. */
typedef struct snap_meta {
	double t;
	int32_t starts, state, events_shown, ncampaigns;
	int64_t taken;
} snap_meta;

/* A record: its tag, the length of what follows, the n bytes at p
 * zero-run encoded; -1 with errno. */
static int
put_rec(FILE *fp, const char tag[4], const void *p, size_t n)
{
	unsigned char *enc;
	size_t elen;
	uint64_t len;
	int r;

	if (as_zrun_encode(p, n, &enc, &elen) != 0) {
		errno = ENOMEM;
		return -1;
	}
	len = elen;
	r = fwrite(tag, 1, 4, fp) == 4 && fwrite(&len, sizeof len, 1, fp) == 1 &&
	    fwrite(enc, 1, elen, fp) == elen ? 0 : -1;
	free(enc);
	return r;
}

/* An image record (img made by the engine, n its length, freed here);
 * -1 with errno. */
static int
put_image(FILE *fp, const char tag[4], void *img, size_t n)
{
	int r;

	if (img == NULL) {
		errno = ENOMEM;
		return -1;
	}
	r = put_rec(fp, tag, img, n);
	free(img);
	return r;
}

/* The records' head as the file keeps it (RUNH). */
typedef struct runs_head {
	int32_t n, first, pending;
	char mode[24];
} runs_head;

/* The start records laid flat: RUNH, then the records, their events and
 * their alarms (RUNR, RUNE, RUNA); -1 with errno. */
static int
write_runs(FILE *fp, const runs_list *rl)
{
	runs_flat f;
	runs_head h;
	int r;

	if (runs_flatten(rl, &f) != 0) {
		errno = ENOMEM;
		return -1;
	}
	memset(&h, 0, sizeof h);
	h.n = f.n;
	h.first = f.first;
	h.pending = f.pending;
	memcpy(h.mode, f.mode, sizeof h.mode);
	r = put_rec(fp, "RUNH", &h, sizeof h) != 0 ||
	    put_rec(fp, "RUNR", f.r, (size_t)f.nrec * sizeof f.r[0]) != 0 ||
	    put_rec(fp, "RUNE", f.ev, (size_t)f.nev * sizeof f.ev[0]) != 0 ||
	    put_rec(fp, "RUNA", f.al, (size_t)f.nal * sizeof f.al[0]) != 0 ?
	    -1 : 0;
	runs_flat_free(&f);
	return r;
}

/* The plant as its file's text (PLNT: the path it was read from, a NUL,
 * the text), read again on restore; the engine chosen (PLSL); and the
 * running plant's state on that description (PLST: as_plant_image). */
static int
write_plant(FILE *fp, const cmd_session *ses)
{
	const as_plant_desc *d = as_plant_desc_of(ses->plant);
	char *text = as_plant_desc_text(d, NULL), *rec;
	size_t pl = strlen(as_plant_desc_path(d)), tl;
	int64_t sel = ses->plant_sel;
	int r;

	if (text == NULL || (rec = malloc(pl + 1 + (tl = strlen(text)))) == NULL) {
		free(text);
		errno = ENOMEM;
		return -1;
	}
	memcpy(rec, as_plant_desc_path(d), pl + 1);
	memcpy(rec + pl + 1, text, tl);
	size_t in = 0;
	void *img = as_plant_image(ses->plant, &in);

	r = put_rec(fp, "PLNT", rec, pl + 1 + tl) != 0 ||
	    put_rec(fp, "PLSL", &sel, sizeof sel) != 0 ? -1 : 0;
	free(rec);
	free(text);
	if (r == 0)
		r = put_image(fp, "PLST", img, in);
	else
		free(img);
	return r;
}

/* A PLNT record back into a plant at rest; NULL with why. */
static as_plant *
read_plant(const unsigned char *p, size_t n, char *why, size_t len)
{
	const unsigned char *nul = memchr(p, '\0', n);
	char *text;
	as_plant_desc *d;
	as_plant *pl;

	if (nul == NULL) {
		snprintf(why, len, "no path");
		return NULL;
	}
	if ((text = malloc(n - (size_t)(nul - p))) == NULL) {
		snprintf(why, len, "out of memory");
		return NULL;
	}
	memcpy(text, nul + 1, n - (size_t)(nul - p) - 1);
	text[n - (size_t)(nul - p) - 1] = '\0';
	d = as_plant_desc_parse(text, (const char *)p, why, len);
	free(text);
	if (d == NULL)
		return NULL;
	pl = as_plant_new(d, why, len);
	as_plant_desc_free(d);
	return pl;
}

static int
write_snap(FILE *fp, const void *ud)
{
	const session_snap *s = ud;
	snap_meta m;
	size_t n = 0;
	void *img;

	memset(&m, 0, sizeof m);
	m.t = s->t;
	m.starts = s->starts;
	m.state = (int32_t)s->state;
	m.events_shown = s->ses.events_shown;
	m.ncampaigns = s->ses.ncampaigns;
	m.taken = (int64_t)s->taken;
	if (fputs(SNAP_MAGIC, fp) == EOF ||
	    put_rec(fp, "NAME", s->name, strlen(s->name)) != 0 ||
	    put_rec(fp, "META", &m, sizeof m) != 0)
		return -1;
	/* each image made before its length is read */
	img = as_scenario_image(s->ses.sc, &n);
	if (put_image(fp, "SCEN", img, n) != 0)
		return -1;
	/* the scenario as loaded and the simulation leave out a starter
	 * table that is the scenario's: SCEN comes first to read them on */
	if (s->ses.loaded != NULL) {
		img = as_scenario_image_on(s->ses.loaded, s->ses.sc, &n);
		if (put_image(fp, "LOAD", img, n) != 0)
			return -1;
	}
	if (s->ses.sim != NULL) {
		img = as_sim_image_on(s->ses.sim, s->ses.sc, &n);
		if (put_image(fp, "SIMU", img, n) != 0)
			return -1;
	}
	if (s->ses.runs != NULL && write_runs(fp, s->ses.runs) != 0)
		return -1;
	if (s->ses.plant != NULL && write_plant(fp, &s->ses) != 0)
		return -1;
	if (put_rec(fp, "CAMP", s->ses.campaigns, sizeof s->ses.campaigns) != 0 ||
	    put_rec(fp, "EXER", &s->ses.ex, sizeof s->ses.ex) != 0 ||
	    put_rec(fp, "ANSW", &s->ses.answers, sizeof s->ses.answers) != 0)
		return -1;
	return put_rec(fp, "END.", NULL, 0);
}

int
snap_write(const session_snap *s, const char *path, char *err,
           size_t errlen)
{
	return as_file_write(path, write_snap, s, err, errlen);
}

/* The whole file in memory; NULL with the reason. */
static unsigned char *
slurp(const char *path, size_t *len, char *err, size_t errlen)
{
	FILE *fp = as_file_read(path, SNAP_FILE_MAX, err, errlen);
	unsigned char *buf = NULL;
	size_t n = 0, cap = 0;

	if (fp == NULL)
		return NULL;
	for (;;) {
		if (n == cap) {
			unsigned char *nb;

			if (cap >= (size_t)SNAP_FILE_MAX) {
				snprintf(err, errlen, "%s: larger than %ld MB: not "
				         "a snapshot", path, SNAP_FILE_MAX >> 20);
				goto fail;
			}
			cap = cap ? 2 * cap : 1 << 16;
			if ((nb = realloc(buf, cap)) == NULL) {
				snprintf(err, errlen, "%s: out of memory", path);
				goto fail;
			}
			buf = nb;
		}
		size_t got = fread(buf + n, 1, cap - n, fp);
		n += got;
		if (got == 0)
			break;
	}
	if (ferror(fp)) {
		snprintf(err, errlen, "%s: cannot read: %s", path,
		         strerror(errno));
		goto fail;
	}
	fclose(fp);
	*len = n;
	return buf;
fail:
	fclose(fp);
	free(buf);
	return NULL;
}

/* The n bytes at p into *base (what a damaged file gave before is
 * dropped); 0, or -1 out of memory. */
static int
pool_in(void **base, const unsigned char *p, size_t n)
{
	free(*base);
	*base = NULL;
	if (n > 0 && (*base = malloc(n)) == NULL)
		return -1;
	if (n > 0)
		memcpy(*base, p, n);
	return 0;
}

/* The session's small fields read back (META, CAMP) against what the
 * rest holds: the sequence state is an index into names, the events shown
 * one into the simulation's log; 0, or -1 with the reason. */
static int
session_check(const session_snap *out, char *err, size_t errlen)
{
	int nev = out->ses.sim != NULL ? as_sim_event_count(out->ses.sim) : 0;

	if ((int)out->state < AS_SEQ_READY || out->state > AS_SEQ_STOPPED) {
		snprintf(err, errlen, "record META: sequence state %d (allowed "
		         "%d .. %d)", (int)out->state, AS_SEQ_READY, AS_SEQ_STOPPED);
		return -1;
	}
	if (!isfinite(out->t) || out->starts < 0) {
		snprintf(err, errlen, "record META: time %g s, %d starts (allowed "
		         "a finite time, 0 or more starts)", out->t, out->starts);
		return -1;
	}
	if (out->ses.events_shown < 0 || out->ses.events_shown > nev) {
		snprintf(err, errlen, "record META: %d events shown (allowed 0 .. "
		         "%d, the simulation's)", out->ses.events_shown, nev);
		return -1;
	}
	if (out->ses.ncampaigns < 0 || out->ses.ncampaigns > CTX_CAMPAIGNS) {
		snprintf(err, errlen, "record META: %d campaigns (allowed 0 .. %d)",
		         out->ses.ncampaigns, CTX_CAMPAIGNS);
		return -1;
	}
	for (int i = 0; i < CTX_CAMPAIGNS; i++) {
		const ctx_campaign *c = &out->ses.campaigns[i];

		if (memchr(c->key, '\0', sizeof c->key) == NULL ||
		    c->starts < 0 || c->starts_ok < 0 ||
		    c->starts_ok > c->starts || isnan(c->air_used_kg)) {
			snprintf(err, errlen, "record CAMP: campaign %d: its key "
			         "unterminated or %d of %d starts (allowed 0 .. the "
			         "starts)", i + 1, c->starts_ok, c->starts);
			return -1;
		}
	}
	return 0;
}

/* The records of buf into *out, the start records laid flat into *flat
 * (*have_runs set when there are any); 0, or -1 with the reason (which
 * names the record). */
static int
parse_records(const unsigned char *buf, size_t len, session_snap *out,
              runs_flat *fl, int *have, char *err, size_t errlen)
{
	size_t at = strlen(SNAP_MAGIC), ml = at;
	int have_meta = 0, ended = 0;

	if (len < ml || memcmp(buf, SNAP_MAGIC, ml) != 0) {
		snprintf(err, errlen, "not an airstart snapshot (no '%.*s' "
		         "line)", (int)ml - 1, SNAP_MAGIC);
		return -1;
	}
	while (!ended) {
		char tag[5] = "";
		uint64_t n;
		const unsigned char *p;
		unsigned char *raw = NULL;
		size_t rawlen;
		char why[200] = "";

		if (len - at < 12) {
			snprintf(err, errlen, "truncated at byte %zu (no end "
			         "record)", at);
			return -1;
		}
		memcpy(tag, buf + at, 4);
		memcpy(&n, buf + at + 4, sizeof n);
		at += 12;
		if (n > len - at) {
			snprintf(err, errlen, "record %s at byte %zu runs past the "
			         "end of the file", tag, at - 12);
			return -1;
		}
		if (as_zrun_decode(buf + at, n, SNAP_FILE_MAX, &raw, &rawlen, why,
		                   sizeof why) != 0)
			goto bad;
		at += n;
		p = raw;
		n = rawlen;
		if (strcmp(tag, "NAME") == 0) {
			snprintf(out->name, sizeof out->name, "%.*s", (int)n,
			         (const char *)p);
		} else if (strcmp(tag, "META") == 0 && n == sizeof(snap_meta)) {
			snap_meta m;

			memcpy(&m, p, sizeof m);
			out->t = m.t;
			out->starts = m.starts;
			out->state = (as_seq_state)m.state;
			out->ses.events_shown = m.events_shown;
			out->ses.ncampaigns = m.ncampaigns;
			out->taken = (time_t)m.taken;
			have_meta = 1;
		} else if (strcmp(tag, "SCEN") == 0 || strcmp(tag, "LOAD") == 0) {
			as_scenario **dst = tag[0] == 'S' ? &out->ses.sc : &out->ses.loaded;
			as_scenario *fresh = tag[0] == 'S' ?
			        as_scenario_from_image(p, n, why, sizeof why) :
			        as_scenario_from_image_on(p, n, out->ses.sc, why,
			                                  sizeof why);

			as_scenario_free(*dst);
			*dst = fresh;
			if (*dst == NULL)
				goto bad;
		} else if (strcmp(tag, "SIMU") == 0) {
			as_sim_free(out->ses.sim);
			out->ses.sim = as_sim_from_image_on(p, n, out->ses.sc, why,
			                                sizeof why);
			if (out->ses.sim == NULL)
				goto bad;
		} else if (strcmp(tag, "RUNH") == 0 && n == sizeof(runs_head)) {
			runs_head h;

			memcpy(&h, p, sizeof h);
			runs_flat_free(fl);
			fl->n = h.n;
			fl->first = h.first;
			fl->pending = h.pending;
			memcpy(fl->mode, h.mode, sizeof fl->mode);
			*have = 1;
			if (h.n < 0 || h.first < 0 || h.first > h.n ||
			    h.n - h.first > RUNS_KEEP)
				goto bad;
			fl->nrec = h.n - h.first;
		} else if (strcmp(tag, "RUNR") == 0 && *have &&
		           n == (size_t)fl->nrec * sizeof fl->r[0]) {
			if (pool_in((void **)&fl->r, p, n))
				goto nomem;
		} else if (strcmp(tag, "RUNE") == 0 && *have &&
		           n % sizeof fl->ev[0] == 0) {
			fl->nev = (int)(n / sizeof fl->ev[0]);
			if (pool_in((void **)&fl->ev, p, n))
				goto nomem;
		} else if (strcmp(tag, "RUNA") == 0 && *have &&
		           n % sizeof fl->al[0] == 0) {
			fl->nal = (int)(n / sizeof fl->al[0]);
			if (pool_in((void **)&fl->al, p, n))
				goto nomem;
		} else if (strcmp(tag, "PLNT") == 0) {
			as_plant_free(out->ses.plant);
			out->ses.plant = read_plant(p, n, why, sizeof why);
			if (out->ses.plant == NULL)
				goto bad;
		} else if (strcmp(tag, "PLST") == 0 && out->ses.plant != NULL) {
			as_plant *run = as_plant_from_image(
			        as_plant_desc_of(out->ses.plant), p, n, why,
			        sizeof why);

			if (run == NULL)
				goto bad;
			as_plant_free(out->ses.plant);
			out->ses.plant = run;
		} else if (strcmp(tag, "PLSL") == 0 && n == sizeof(int64_t) &&
		           out->ses.plant != NULL) {
			int64_t sel;

			memcpy(&sel, p, sizeof sel);
			if (sel < 0 || sel >= as_plant_desc_engines(
			        as_plant_desc_of(out->ses.plant)))
				goto bad;
			out->ses.plant_sel = (long)sel;
		} else if (strcmp(tag, "CAMP") == 0 &&
		           n == sizeof out->ses.campaigns) {
			memcpy(out->ses.campaigns, p, n);
		} else if (strcmp(tag, "EXER") == 0 && n == sizeof out->ses.ex) {
			memcpy(&out->ses.ex, p, n);
			if (exercise_valid(&out->ses.ex, why, sizeof why) != 0)
				goto bad;
		} else if (strcmp(tag, "ANSW") == 0 && answers_rec_fits(n)) {
			memset(&out->ses.answers, 0, sizeof out->ses.answers);
			memcpy(&out->ses.answers, p, n);
			if (answers_valid(&out->ses.answers, why, sizeof why) != 0)
				goto bad;
			if ((size_t)out->ses.answers.n > answers_rec_holds(n)) {
				snprintf(why, sizeof why, "%lld answers in a record "
				         "of %llu", (long long)out->ses.answers.n,
				         (unsigned long long)answers_rec_holds(n));
				goto bad;
			}
		} else if (strcmp(tag, "END.") == 0) {
			ended = 1;
		} else {
			snprintf(why, sizeof why, "unknown or wrong-sized record "
			         "(%llu bytes)", (unsigned long long)n);
			goto bad;
		}
		free(raw);
		continue;
	bad:
		snprintf(err, errlen, "record %s: %s", tag,
		         why[0] ? why : "malformed");
		free(raw);
		return -1;
	nomem:
		snprintf(err, errlen, "out of memory");
		free(raw);
		return -1;
	}
	if (!have_meta || out->ses.sc == NULL) {
		snprintf(err, errlen, "incomplete: no %s record",
		         !have_meta ? "META" : "SCEN");
		return -1;
	}
	return session_check(out, err, errlen);
}

#define TERMINATED(a) (memchr((a), '\0', sizeof (a)) != NULL)

/* The start records' text and words read back (runs_valid checks their
 * counts): every string ends inside its buffer, every kind and state
 * names one; 0, or -1 with the reason. */
static int
runs_fields_check(const runs_flat *f, char *err, size_t errlen)
{
	for (int i = 0; i < f->nrec; i++) {
		const run_record *r = &f->r[i];

		if (!TERMINATED(r->scenario) || !TERMINATED(r->mode) ||
		    !TERMINATED(r->outcome) || !TERMINATED(r->reason) ||
		    !TERMINATED(r->settings) || !TERMINATED(r->faults) ||
		    !TERMINATED(r->m.reason) || !TERMINATED(r->engine) ||
		    r->events_total < 0 || r->attempt < 0) {
			snprintf(err, errlen, "record RUNR: start %d: a text runs "
			         "past its buffer, or %d events or attempt %d "
			         "(allowed 0 or more)", f->first + i + 1,
			         r->events_total, r->attempt);
			return -1;
		}
	}
	for (int i = 0; i < f->nev; i++)
		if ((int)f->ev[i].kind < 0 || f->ev[i].kind >= AS_EV_COUNT ||
		    !TERMINATED(f->ev[i].text)) {
			snprintf(err, errlen, "record RUNE: event %d: kind %d (allowed "
			         "0 .. %d) or its text past its buffer", i + 1,
			         (int)f->ev[i].kind, AS_EV_COUNT - 1);
			return -1;
		}
	for (int i = 0; i < f->nal; i++)
		if ((int)f->al[i].kind < 0 || f->al[i].kind >= AS_AK_COUNT ||
		    (int)f->al[i].state < AS_AL_ACTIVE ||
		    f->al[i].state > AS_AL_CLEARED || !TERMINATED(f->al[i].text)) {
			snprintf(err, errlen, "record RUNA: alarm %d: kind %d, state "
			         "%d (allowed 0 .. %d, 0 .. %d) or its text past its "
			         "buffer", i + 1, (int)f->al[i].kind,
			         (int)f->al[i].state, AS_AK_COUNT - 1, AS_AL_CLEARED);
			return -1;
		}
	return 0;
}

/* The records of buf into *out, the start records checked and rebuilt;
 * 0, or -1 with the reason. */
static int
parse_snap(const unsigned char *buf, size_t len, session_snap *out,
           char *err, size_t errlen)
{
	runs_flat flat;
	int have = 0, r;

	memset(&flat, 0, sizeof flat);
	r = parse_records(buf, len, out, &flat, &have, err, errlen);
	if (r == 0 && have) {
		char why[200];

		if (runs_valid(&flat, why, sizeof why) == 0 &&
		    runs_fields_check(&flat, err, errlen) != 0) {
			runs_flat_free(&flat);
			return -1;
		}
		out->ses.runs = runs_from_flat(&flat, why, sizeof why);
		if (out->ses.runs == NULL) {
			snprintf(err, errlen, "records RUNH, RUNR, RUNE, RUNA: %s",
			         why);
			r = -1;
		}
	}
	runs_flat_free(&flat);
	return r;
}

int
snap_read(session_snap *out, const char *path, char *err, size_t errlen)
{
	size_t len;
	unsigned char *buf = slurp(path, &len, err, errlen);
	char why[300];
	int r;

	memset(out, 0, sizeof *out);
	if (buf == NULL)
		return -1;
	r = parse_snap(buf, len, out, why, sizeof why);
	free(buf);
	if (r != 0) {
		snap_free(out);
		snprintf(err, errlen, "%s: %s", path, why);
	}
	return r;
}
