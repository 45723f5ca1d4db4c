/*
 * plant_pms_image.c - the sequence under way as bytes in its plant's
 * image (plant_image.c), so that a snapshot file taken while starts or a
 * blackout are under way goes on as the session would: the run's plain
 * part with its pointers cleared, then its events and their order keys.
 * The same build only, as the plant's image; every field read back is
 * checked before use (a file is input like any other).
 */
#include "sim/plant_pms_impl.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void *
plant_pms_run_image(const pms_run *b, size_t *len)
{
	size_t n = (size_t)b->out_v.nev;
	size_t ev = n * sizeof *b->out_v.ev, sq = n * sizeof *b->ev_seq;
	pms_run plain = *b;
	unsigned char *out;

	plain.p = NULL;
	plain.pms = NULL;
	plain.out = NULL;
	plain.out_v.ev = NULL;
	plain.ev_seq = NULL;
	plain.ev_cap = (int)n;
	*len = sizeof plain + ev + sq;
	if ((out = malloc(*len)) == NULL)
		return NULL;
	memcpy(out, &plain, sizeof plain);
	if (n > 0) {
		memcpy(out + sizeof plain, b->out_v.ev, ev);
		memcpy(out + sizeof plain + ev, b->ev_seq, sq);
	}
	return out;
}

static int
flag(int v)
{
	return v == 0 || v == 1;
}

/* The engines' part of the run read back: 0, or -1 with why. */
static int
engines_valid(const pms_run *q, const as_plant *p, char *why, size_t len)
{
	unsigned ranks = 0;

	for (int i = 0; i < AS_PLANT_MAX_ENGINES; i++) {
		int here = i < p->d->ne;
		if (q->phase[i] < PH_IDLE || q->phase[i] > PH_GAVE_UP ||
		    !flag(q->opr[i]) || !flag(q->own[i]) ||
		    (!here && (q->phase[i] || q->opr[i] || q->own[i]))) {
			snprintf(why, len, "engine %d's phase", i + 1);
			return -1;
		}
		if (!here)
			continue;
		if (q->seen[i] < 0 ||
		    q->seen[i] > as_sim_event_count(p->sim[i])) {
			snprintf(why, len, "engine %s: its events read", p->d->eng[i].name);
			return -1;
		}
		if (q->rank[i] < 0 || q->rank[i] >= p->d->ne ||
		    (ranks & (1u << q->rank[i]))) {
			snprintf(why, len, "the engines' ranks are not a permutation");
			return -1;
		}
		ranks |= 1u << q->rank[i];
	}
	return 0;
}

/* The plain part read back fits plant p: 0, or -1 with why. */
static int
plain_valid(const pms_run *q, const as_plant *p, char *why, size_t len)
{
	const as_pms *m = &q->pms_v;

	if (!flag(q->blackout) || !flag(q->ended) || !flag(q->whole) ||
	    !flag(q->pressed_any) || !flag(q->oom) || q->out_v.nev < 0 ||
	    q->nfinal < 0 || q->nfinal > q->out_v.nev || q->seq < q->out_v.nev ||
	    q->out_v.nengines != p->d->ne || q->out_v.nreceivers != p->d->nr) {
		snprintf(why, len, "its counts");
		return -1;
	}
	if (!(isfinite(q->tb) && isfinite(q->t_begin) &&
	      q->t_begin <= p->t && q->tb <= p->t && isfinite(q->last_press) &&
	      !isnan(q->next))) {
		snprintf(why, len, "its clock");
		return -1;
	}
	if (m->nstandby < 0 || m->nstandby > p->d->ne || m->needed < 0 ||
	    m->needed > m->nstandby || m->attempts < (q->blackout ? 1 : 0) ||
	    (unsigned)m->mode > AS_PMS_STAGGERED ||
	    (unsigned)m->on_failure > AS_PMS_NEXT) {
		snprintf(why, len, "its sequence");
		return -1;
	}
	for (int k = 0; k < m->nstandby; k++)
		if (m->standby[k] < 0 || m->standby[k] >= p->d->ne) {
			snprintf(why, len, "its standby engines");
			return -1;
		}
	return engines_valid(q, p, why, len);
}

static int
events_valid(const pms_run *b, int ne, char *why, size_t len)
{
	for (int k = 0; k < b->out_v.nev; k++) {
		const as_pms_event *e = &b->out_v.ev[k];
		if (!isfinite(e->t) || e->engine < -1 || e->engine >= ne ||
		    e->kind < -1 || e->kind >= (int)AS_EV_COUNT ||
		    memchr(e->text, '\0', sizeof e->text) == NULL ||
		    b->ev_seq[k] < 0 || b->ev_seq[k] >= b->seq) {
			snprintf(why, len, "its event %d", k + 1);
			return -1;
		}
	}
	return 0;
}

pms_run *
plant_pms_run_from_image(const as_plant *p, const void *img, size_t len,
                         char *err, size_t errlen)
{
	const unsigned char *at = img;
	char why[200];
	pms_run plain, *b;
	size_t n, ev, sq;

	if (len < sizeof plain) {
		snprintf(err, errlen, "the sequence under way: too short");
		return NULL;
	}
	memcpy(&plain, at, sizeof plain);
	n = plain.out_v.nev > 0 ? (size_t)plain.out_v.nev : 0;
	ev = n * sizeof *plain.out_v.ev;
	sq = n * sizeof *plain.ev_seq;
	if (plain.ev_cap != plain.out_v.nev || len != sizeof plain + ev + sq ||
	    plain_valid(&plain, p, why, sizeof why) != 0) {
		snprintf(err, errlen, "the sequence under way: %s",
		         plain.ev_cap != plain.out_v.nev ||
		         len != sizeof plain + ev + sq ? "its events do not fit" :
		         why);
		return NULL;
	}
	if ((b = malloc(sizeof *b)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	*b = plain;
	b->out_v.ev = n > 0 ? malloc(ev) : NULL;
	b->ev_seq = n > 0 ? malloc(sq) : NULL;
	if (n > 0 && (b->out_v.ev == NULL || b->ev_seq == NULL)) {
		plant_pms_run_free(b);
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	if (n > 0) {
		memcpy(b->out_v.ev, at + sizeof plain, ev);
		memcpy(b->ev_seq, at + sizeof plain + ev, sq);
	}
	if (events_valid(b, p->d->ne, why, sizeof why) != 0) {
		plant_pms_run_free(b);
		snprintf(err, errlen, "the sequence under way: %s", why);
		return NULL;
	}
	return b;
}
