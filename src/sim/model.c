/*
 * model.c - building, sharing and checking a simulation's immutable model,
 * and the catalogue in its packed form for images.
 */
#include "sim/model.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

uint64_t
fnv1a_more(uint64_t h, const void *p, size_t n)
{
	const unsigned char *b = p;

	while (n-- > 0)
		h = (h ^ *b++) * 1099511628211ull;
	return h;
}

/* The catalogue's cells in use, in pack order: each array and how many of
 * its doubles count.  One list drives the size, the pack, the unpack, the
 * copy and the comparison, so a field added to the table is added here
 * once. */
typedef struct cat_span {
	double *v;
	size_t n;
} cat_span;

enum { CAT_SPANS = 9 };

static void
cat_spans(const as_catalogue *c, int ns, int np, cat_span sp[CAT_SPANS])
{
	/* the spans only read through a const catalogue's arrays; the cast
	 * lets one table serve packing (reads) and unpacking (writes) */
	as_catalogue *w = (as_catalogue *)(uintptr_t)c;
	size_t cells = (size_t)ns * (size_t)np;

	sp[0] = (cat_span){ w->speed, (size_t)ns };
	sp[1] = (cat_span){ w->pressure, (size_t)np };
	sp[2] = (cat_span){ w->torque, cells };
	sp[3] = (cat_span){ w->flow, cells };
	sp[4] = (cat_span){ w->free_speed, (size_t)np };
	sp[5] = (cat_span){ &w->speed_guess, 1 };
	sp[6] = (cat_span){ &w->pressure_guess, 1 };
	sp[7] = (cat_span){ w->inv_dspeed, (size_t)ns };
	sp[8] = (cat_span){ w->inv_dpressure, (size_t)np };
}

static int
cat_dims_ok(int ns, int np)
{
	return ns >= 0 && ns <= AS_CAT_MAX_NODES && np >= 0 &&
	       np <= AS_CAT_MAX_NODES;
}

size_t
cat_pack_size(const as_catalogue *c)
{
	cat_span sp[CAT_SPANS];
	size_t n = 3 * sizeof(int32_t);

	cat_spans(c, c->n_speed, c->n_pressure, sp);
	for (int i = 0; i < CAT_SPANS; i++)
		n += sp[i].n * sizeof(double);
	return n;
}

void
cat_pack(const as_catalogue *c, unsigned char *out)
{
	int32_t head[3] = { c->n_speed, c->n_pressure, c->prepared };
	cat_span sp[CAT_SPANS];

	memcpy(out, head, sizeof head);
	out += sizeof head;
	cat_spans(c, c->n_speed, c->n_pressure, sp);
	for (int i = 0; i < CAT_SPANS; i++) {
		memcpy(out, sp[i].v, sp[i].n * sizeof(double));
		out += sp[i].n * sizeof(double);
	}
}

int
cat_unpack(const unsigned char *in, size_t len, as_catalogue *c, char *err,
           size_t errlen)
{
	int32_t head[3];
	cat_span sp[CAT_SPANS];

	if (len < sizeof head) {
		snprintf(err, errlen, "catalogue: %zu bytes, too short", len);
		return -1;
	}
	memcpy(head, in, sizeof head);
	if (!cat_dims_ok(head[0], head[1])) {
		snprintf(err, errlen, "catalogue: %d x %d nodes (at most %d "
		         "each)", (int)head[0], (int)head[1], AS_CAT_MAX_NODES);
		return -1;
	}
	memset(c, 0, sizeof *c);
	c->n_speed = head[0];
	c->n_pressure = head[1];
	c->prepared = head[2] != 0;
	if (cat_pack_size(c) != len) {
		snprintf(err, errlen, "catalogue: %zu bytes where %d x %d nodes "
		         "take %zu", len, c->n_speed, c->n_pressure,
		         cat_pack_size(c));
		return -1;
	}
	in += sizeof head;
	cat_spans(c, c->n_speed, c->n_pressure, sp);
	for (int i = 0; i < CAT_SPANS; i++) {
		memcpy(sp[i].v, in, sp[i].n * sizeof(double));
		in += sp[i].n * sizeof(double);
	}
	return 0;
}

/* The cells of src in use into a zeroed dst, so two models built from the
 * same table have the same bytes (the sum compares bytes). */
static void
cat_copy_used(as_catalogue *dst, const as_catalogue *src)
{
	cat_span from[CAT_SPANS], to[CAT_SPANS];

	memset(dst, 0, sizeof *dst);
	dst->n_speed = src->n_speed;
	dst->n_pressure = src->n_pressure;
	dst->prepared = src->prepared;
	cat_spans(src, src->n_speed, src->n_pressure, from);
	cat_spans(dst, dst->n_speed, dst->n_pressure, to);
	for (int i = 0; i < CAT_SPANS; i++)
		memcpy(to[i].v, from[i].v, from[i].n * sizeof(double));
}

uint64_t
sim_model_sum(const sim_model *m)
{
	const unsigned char *from = (const unsigned char *)&m->p;
	const unsigned char *end = (const unsigned char *)(m + 1);

	return fnv1a_more(FNV_START, from, (size_t)(end - from));
}

sim_model *
sim_model_new(const as_params *p, const as_catalogue *cat)
{
	sim_model *m;

	if (!cat_dims_ok(cat->n_speed, cat->n_pressure) ||
	    (m = calloc(1, sizeof *m)) == NULL)
		return NULL;
	atomic_init(&m->refs, 1);
	m->p = *p;
	cat_copy_used(&m->cat, cat);
	cat_prepare(&m->cat);   /* cheap, and sure for a table built by hand */
	engine_model_init(&m->em, &m->p);
	air_consts_init(&m->air_k, &m->p);
	m->sum = sim_model_sum(m);
	return m;
}

sim_model *
sim_model_ref(sim_model *m)
{
	atomic_fetch_add_explicit(&m->refs, 1, memory_order_relaxed);
	return m;
}

void
sim_model_unref(sim_model *m)
{
	/* release, and acquire at the last, so every thread's reads of the
	 * model happen before its free */
	if (m != NULL &&
	    atomic_fetch_sub_explicit(&m->refs, 1, memory_order_acq_rel) == 1)
		free(m);
}

int
sim_model_is(const sim_model *m, const as_params *p,
             const as_catalogue *cat)
{
	return memcmp(&m->p, p, sizeof *p) == 0 && cat_same_data(&m->cat, cat);
}

int
cat_same_data(const as_catalogue *a, const as_catalogue *b)
{
	cat_span sa[CAT_SPANS], sb[CAT_SPANS];

	if (a->n_speed != b->n_speed || a->n_pressure != b->n_pressure ||
	    !cat_dims_ok(a->n_speed, a->n_pressure))
		return 0;
	/* the derived cells (cat_prepare's) follow from the data: compare
	 * the data, the first four spans */
	cat_spans(a, a->n_speed, a->n_pressure, sa);
	cat_spans(b, b->n_speed, b->n_pressure, sb);
	for (int i = 0; i < 4; i++)
		if (memcmp(sa[i].v, sb[i].v, sa[i].n * sizeof(double)) != 0)
			return 0;
	return 1;
}
