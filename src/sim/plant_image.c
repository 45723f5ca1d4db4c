/*
 * plant_image.c - a running plant as bytes for a snapshot file, and back.
 *
 * The image is the plant's plain part (struct as_plant with its pointers
 * cleared: the same build only, as as_sim_image) and each engine's own
 * as_sim_image after it, each preceded by its length, then the sequence
 * under way (plant_pms_image.c), preceded by its length (0: none).  The description
 * is not in it: the snapshot keeps that as the plant file's text, and a
 * reader hands it in.  Every field read back is checked before use (a
 * file is input like any other): the counts against the description, the
 * engines' order a permutation, the receivers' air finite and positive,
 * the compressors' switches within their receivers; each engine's image
 * is checked by as_sim_from_image.
 */
#include "sim/plant_impl.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PLANT_IMG_MAGIC 0x504c4e31u  /* "PLN1" */

typedef struct img_head {
	uint32_t magic;
	uint32_t ne;
	uint64_t plain;      /* sizeof(struct as_plant) */
} img_head;

void *
as_plant_image(const as_plant *p, size_t *len)
{
	void *simg[AS_PLANT_MAX_ENGINES] = { 0 }, *rimg = NULL;
	size_t sl[AS_PLANT_MAX_ENGINES], total, rl = 0;
	struct as_plant plain;
	img_head h = { PLANT_IMG_MAGIC, 0, sizeof plain };
	unsigned char *out = NULL, *at;
	int ne = p->d->ne;

	h.ne = (uint32_t)ne;
	total = sizeof h + sizeof plain;
	for (int i = 0; i < ne; i++) {
		if ((simg[i] = as_sim_image(p->sim[i], &sl[i])) == NULL)
			goto done;
		total += sizeof(uint64_t) + sl[i];
	}
	if (p->run != NULL && (rimg = plant_pms_run_image(p->run, &rl)) == NULL)
		goto done;
	total += sizeof(uint64_t) + rl;
	if ((out = malloc(total)) == NULL)
		goto done;
	plain = *p;
	plain.base = NULL;
	plain.d = NULL;
	plain.run = NULL;
	plain.was = NULL;
	memset(plain.sim, 0, sizeof plain.sim);
	at = out;
	memcpy(at, &h, sizeof h);
	at += sizeof h;
	memcpy(at, &plain, sizeof plain);
	at += sizeof plain;
	for (int i = 0; i < ne; i++) {
		uint64_t n = sl[i];
		memcpy(at, &n, sizeof n);
		at += sizeof n;
		memcpy(at, simg[i], sl[i]);
		at += sl[i];
	}
	{
		uint64_t n = rl;
		memcpy(at, &n, sizeof n);
		at += sizeof n;
		if (rl > 0)
			memcpy(at, rimg, rl);
	}
	*len = total;
done:
	for (int i = 0; i < ne; i++)
		free(simg[i]);
	free(rimg);
	return out;
}

/* The plain part read back fits the description d: 0, or -1 with why. */
static int
plain_valid(const struct as_plant *q, const as_plant_desc *d, char *why,
            size_t len)
{
	unsigned seen = 0, all_r = d->nr >= 32 ? ~0u : (1u << d->nr) - 1u;

	if (q->coupled != (d->ne > 1)) {
		snprintf(why, len, "coupled %d for a plant of %d engines",
		         q->coupled, d->ne);
		return -1;
	}
	for (int i = 0; i < d->ne; i++) {
		int o = q->order[i];
		if (o < 0 || o >= d->ne || (seen & (1u << o))) {
			snprintf(why, len, "the engines' order is not a permutation");
			return -1;
		}
		seen |= 1u << o;
	}
	if (!(isfinite(q->t) && q->t >= 0.0)) {
		snprintf(why, len, "clock %g s", q->t);
		return -1;
	}
	for (int i = 0; i < d->ne; i++)
		if (!(isfinite(q->t0[i]) && q->t0[i] >= 0.0 && q->t0[i] <= q->t)) {
			snprintf(why, len, "engine %s's clock", d->eng[i].name);
			return -1;
		}
	for (int i = 0; i < d->ne; i++)
		if (!(isfinite(q->m_at[i]) && q->m_at[i] > 0.0 &&
		      isfinite(q->a_at[i]) && q->a_at[i] >= 0.0 &&
		      isfinite(q->prev_gm[i]) && isfinite(q->prev_drawn[i]))) {
			snprintf(why, len, "engine %s's air at the plant's clock",
			         d->eng[i].name);
			return -1;
		}
	if (!(isfinite(q->prev_dt) && q->prev_dt >= 0.0)) {
		snprintf(why, len, "the last interval, %g s", q->prev_dt);
		return -1;
	}
	for (int r = 0; r < d->nr; r++)
		if (!(isfinite(q->r[r].m) && q->r[r].m > 0.0 &&
		      isfinite(q->r[r].temp) && q->r[r].temp > 0.0)) {
			snprintf(why, len, "receiver %s holds %g kg at %g K",
			         d->rcv[r].name, q->r[r].m, q->r[r].temp);
			return -1;
		}
	for (int c = 0; c < d->nc; c++)
		if ((q->comp_on[c] != 0 && q->comp_on[c] != 1) ||
		    (q->comp_full[c] & ~all_r)) {
			snprintf(why, len, "compressor %s's switch", d->cmp[c].name);
			return -1;
		}
	if (!(isfinite(q->r_gas) && q->r_gas > 0 && isfinite(q->kappa) &&
	      q->kappa > 1 && isfinite(q->p_atm) && q->p_atm > 0 &&
	      isfinite(q->rho_atm) && q->rho_atm > 0)) {
		snprintf(why, len, "the air's constants");
		return -1;
	}
	return plant_faults_valid(&q->faults, d, q->t, why, len);
}

/* The sequence under way after the engines (its length, 0: none) onto
 * p, *at moved past it: 0, or -1 with why. */
static int
read_run(as_plant *p, const unsigned char **at, const unsigned char *end,
         char *err, size_t errlen)
{
	char why[300];
	uint64_t n;

	if ((size_t)(end - *at) < sizeof n) {
		snprintf(err, errlen, "plant image: the sequence under way "
		         "missing");
		return -1;
	}
	memcpy(&n, *at, sizeof n);
	*at += sizeof n;
	if (n > (uint64_t)(end - *at)) {
		snprintf(err, errlen, "plant image: the sequence under way runs "
		         "past the end");
		return -1;
	}
	if (n > 0 && (p->run = plant_pms_run_from_image(p, *at, (size_t)n, why,
	                                                sizeof why)) == NULL) {
		snprintf(err, errlen, "plant image: %s", why);
		return -1;
	}
	*at += n;
	return 0;
}

as_plant *
as_plant_from_image(const as_plant_desc *d, const void *img, size_t len,
                    char *err, size_t errlen)
{
	const unsigned char *at = img, *end = at + len;
	struct as_plant plain;
	img_head h;
	as_plant *p;
	char why[300];

	if (len < sizeof h + sizeof plain) {
		snprintf(err, errlen, "plant image: too short (%zu bytes)", len);
		return NULL;
	}
	memcpy(&h, at, sizeof h);
	at += sizeof h;
	if (h.magic != PLANT_IMG_MAGIC || h.plain != sizeof plain ||
	    h.ne != (uint32_t)d->ne) {
		snprintf(err, errlen, "plant image: not of this build or not of "
		         "plant %s (%u engines)", d->name, (unsigned)h.ne);
		return NULL;
	}
	memcpy(&plain, at, sizeof plain);
	at += sizeof plain;
	if (plain_valid(&plain, d, why, sizeof why) != 0) {
		snprintf(err, errlen, "plant image: %s", why);
		return NULL;
	}
	if ((p = calloc(1, sizeof *p)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	/* a base with no engines at rest: the first reset makes them */
	if ((plain.base = plant_base_new(d, 0, err, errlen)) == NULL) {
		free(p);
		return NULL;
	}
	plain.d = plain.base->d;
	plain.run = NULL;
	plain.was = NULL;
	memset(plain.sim, 0, sizeof plain.sim);
	*p = plain;
	for (int i = 0; i < d->ne; i++) {
		uint64_t n;
		if ((size_t)(end - at) < sizeof n) {
			snprintf(err, errlen, "plant image: engine %s missing",
			         d->eng[i].name);
			goto fail;
		}
		memcpy(&n, at, sizeof n);
		at += sizeof n;
		if (n > (uint64_t)(end - at)) {
			snprintf(err, errlen, "plant image: engine %s runs past the "
			         "end", d->eng[i].name);
			goto fail;
		}
		p->sim[i] = as_sim_from_image(at, (size_t)n, why, sizeof why);
		if (p->sim[i] == NULL) {
			snprintf(err, errlen, "plant image: engine %s: %s",
			         d->eng[i].name, why);
			goto fail;
		}
		at += n;
		/* the plant's faults have read no more of its log than it
		 * holds */
		if (p->faults.ev_seen[i] > as_sim_event_count(p->sim[i])) {
			snprintf(err, errlen, "plant image: engine %s: the faults "
			         "read %d events of its %d", d->eng[i].name,
			         p->faults.ev_seen[i], as_sim_event_count(p->sim[i]));
			goto fail;
		}
	}
	if (read_run(p, &at, end, err, errlen) != 0)
		goto fail;
	if (at != end) {
		snprintf(err, errlen, "plant image: %zu bytes after the sequence "
		         "under way", (size_t)(end - at));
		goto fail;
	}
	return p;
fail:
	as_plant_free(p);
	return NULL;
}
