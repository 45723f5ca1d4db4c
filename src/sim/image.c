/*
 * image.c - a simulation's and a scenario's value as bytes, for snapshot
 * files.  Both are plain structs with no pointers into themselves, so the
 * image is the struct itself with its pointers cleared, then what they
 * pointed at, in a form that does not waste the file:
 *   - a simulation's shared model (model.h) is not written out: the image
 *     carries what it was built from (its parameters and the catalogue's
 *     cells in use) and its checksum, and reading rebuilds it and checks
 *     the sum, so a snapshot continues bit for bit or is refused;
 *   - a catalogue (the scenario's, the model's) is written packed, its
 *     cells in use only (the table has room for 64 x 64 nodes);
 *   - then the event log.
 * The price of writing structs is that an image is only good for the
 * build that wrote it: the header carries a fingerprint of the layout
 * (the size and place of every member, not the size alone), and a
 * checksum catches a damaged file.
 */
#include "sim/engine_impl.h"
#include "sim/scenario_impl.h"
#include "sim/image.h"
#include "sim/image_check.h"
#include "sim/param_check.h"

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* One stretch of bytes of an image. */
typedef struct img_seg {
	const void *p;
	size_t n;
} img_seg;

/* The place and size of every member the images hold, and the sizes of
 * the structs inside them: a member added, moved or resized anywhere in
 * them changes the fingerprint, where the struct's size alone misses a
 * reordering or two changes that cancel.  A new member of as_sim shifts
 * the ones after it, so listing it here is good, not needed. */
#define M(T, f) offsetof(T, f), sizeof(((T *)0)->f)
static const size_t img_members[] = {
	sizeof(as_sim), M(as_sim, model), M(as_sim, p), M(as_sim, scenario),
	M(as_sim, ny), M(as_sim, t), M(as_sim, y), M(as_sim, f),
	M(as_sim, atol), M(as_sim, h), M(as_sim, steps), M(as_sim, kept),
	M(as_sim, ext_rate), M(as_sim, air_last),
	M(as_sim, stuck),
	M(as_sim, cyl), M(as_sim, misfire), M(as_sim, valve), M(as_sim, seq),
	M(as_sim, gov), M(as_sim, ctl), M(as_sim, gas), M(as_sim, phi0),
	M(as_sim, omega_success), M(as_sim, p_break), M(as_sim, strobe_w),
	M(as_sim, al), M(as_sim, n_crank), M(as_sim, crank),
	M(as_sim, crank_next), M(as_sim, crank_base), M(as_sim, m),
	M(as_sim, n_events), M(as_sim, log_full), M(as_sim, events),
	M(as_sim, ev_seen), M(as_sim, pend), M(as_sim, bottle_starts),
	M(as_sim, turning_gear), M(as_sim, shutdown), M(as_sim, t_room),
	M(as_sim, air_final), M(as_sim, gw_level), M(as_sim, gw_on),
	M(as_sim, gw_t), M(as_sim, gw_lel), M(as_sim, comp_mode), M(as_sim, bottle_own),
	M(as_sim, recv_use), M(as_sim, vol), M(as_sim, faults),
	M(as_sim, books), M(as_sim, att),
	sizeof(sim_model), M(sim_model, p), M(sim_model, cat),
	M(sim_model, em), M(sim_model, air_k),
	sizeof(as_scenario), M(as_scenario, p), M(as_scenario, cat),
	M(as_scenario, name), M(as_scenario, dir),
	M(as_scenario, catalogue_path), M(as_scenario, nfaults),
	M(as_scenario, fault_id), M(as_scenario, faults),
	M(as_scenario, least_known), M(as_scenario, least_pa),
	M(as_scenario, least_for),
	sizeof(as_params), sizeof(as_catalogue), sizeof(as_event),
	sizeof(as_metrics), sizeof(as_fault), sizeof(faults_state),
	sizeof(sim_alarms), sizeof(ctl_state), sizeof(seq), sizeof(governor),
	sizeof(cyl_state), sizeof(engine_model), sizeof(img_model),
};
#undef M

static uint64_t
img_layout(void)
{
	return fnv1a_more(FNV_START, img_members, sizeof img_members);
}

/* The header h (kind, flags, body_size, n_items, item_size set) and the
 * segments after it, body first, into one block (*len its length); the
 * lengths, layout and sum are filled here. */
static void *
image_make(img_head *h, const img_seg *seg, int nseg, int nbody,
           size_t *len)
{
	size_t total = sizeof *h;
	unsigned char *img, *at;

	memcpy(h->magic, IMG_MAGIC, sizeof h->magic);
	h->version = IMG_VERSION;
	h->layout = img_layout();
	h->body_len = h->extra_size = 0;
	for (int i = 0; i < nseg; i++) {
		total += seg[i].n;
		if (i < nbody)
			h->body_len += seg[i].n;
		else
			h->extra_size += seg[i].n;
	}
	h->extra_size -= h->n_items * h->item_size;   /* the last: items */
	if ((img = calloc(1, total)) == NULL)
		return NULL;
	at = img + sizeof *h;
	for (int i = 0; i < nseg; i++) {
		if (seg[i].n > 0)
			memcpy(at, seg[i].p, seg[i].n);
		at += seg[i].n;
	}
	h->sum = fnv1a_more(FNV_START, img + sizeof *h, total - sizeof *h);
	memcpy(img, h, sizeof *h);
	*len = total;
	return img;
}

/* The header of img checked against what this build would write; 0, or
 * -1 with the reason. */
static int
image_check(const void *img, size_t len, unsigned kind, size_t size,
            size_t body_len, size_t item_size, img_head *h, char *err,
            size_t errlen)
{
	const char *what = kind == IMG_SIM ? "simulation" : "scenario";
	uint64_t room;

	if (len < sizeof *h) {
		snprintf(err, errlen, "not a snapshot image: %zu bytes, too "
		         "short", len);
		return -1;
	}
	memcpy(h, img, sizeof *h);
	if (memcmp(h->magic, IMG_MAGIC, sizeof h->magic) != 0) {
		snprintf(err, errlen, "not a snapshot image (no %s header)",
		         IMG_MAGIC);
		return -1;
	}
	if (h->kind != kind) {
		snprintf(err, errlen, "the image holds no %s", what);
		return -1;
	}
	if (h->version != IMG_VERSION || h->layout != img_layout() ||
	    h->body_size != size || h->body_len != body_len ||
	    (h->n_items > 0 && h->item_size != item_size)) {
		snprintf(err, errlen, "the %s image was written by another "
		         "build of airstart (image version %u, layout %016llx; "
		         "this build's %u, %016llx): snapshots load only into the "
		         "build that saved them", what, (unsigned)h->version,
		         (unsigned long long)h->layout, IMG_VERSION,
		         (unsigned long long)img_layout());
		return -1;
	}
	room = len - sizeof *h - body_len;
	if (len < sizeof *h + body_len || h->extra_size > room ||
	    h->n_items > (room - h->extra_size) / (item_size ? item_size : 1) ||
	    room != h->extra_size + h->n_items * item_size) {
		snprintf(err, errlen, "the %s image is truncated or has bytes "
		         "over (%zu bytes)", what, len);
		return -1;
	}
	if (fnv1a_more(FNV_START, (const unsigned char *)img + sizeof *h,
	               len - sizeof *h) != h->sum) {
		snprintf(err, errlen, "the %s image is damaged (checksum)", what);
		return -1;
	}
	return 0;
}

/* The model's record: what it was built from, its sum, and the
 * catalogue packed unless it is base's (*based then); malloc'd, *n its
 * length. */
static unsigned char *
model_record(const sim_model *m, const as_scenario *base, size_t *n,
             int *based)
{
	img_model im;
	unsigned char *rec;

	*based = base != NULL && cat_same_data(&m->cat, &base->cat);
	*n = sizeof im + (*based ? 0 : cat_pack_size(&m->cat));
	if ((rec = calloc(1, *n)) == NULL)
		return NULL;
	memset(&im, 0, sizeof im);
	im.p = m->p;
	im.sum = m->sum;
	memcpy(rec, &im, sizeof im);
	if (!*based)
		cat_pack(&m->cat, rec + sizeof im);
	return rec;
}

/* The model rebuilt from its record (its catalogue base's when based)
 * and checked against the sum saved; NULL with the reason. */
static sim_model *
model_rebuild(const unsigned char *rec, size_t n, const as_catalogue *base,
              char *err, size_t errlen)
{
	const as_param_info *names[PARAM_CHECK_NAMES + 1];
	img_model im;
	as_catalogue *cat = NULL;
	sim_model *m = NULL;
	char why[160];

	if (n < sizeof im) {
		snprintf(err, errlen, "the simulation image's model is short");
		return NULL;
	}
	memcpy(&im, rec, sizeof im);
	/* the tables are built from these: what as_sim_new would refuse is
	 * refused here, before a loop sized by them runs */
	if (im.p.cylinders < 1 || im.p.cylinders > AS_MAX_CYLINDERS ||
	    params_check(&im.p, names, why, sizeof why) != 0) {
		snprintf(err, errlen, "the simulation image's model has "
		         "parameters no simulation is made with");
		return NULL;
	}
	if (base == NULL && (cat = malloc(sizeof *cat)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	if (base != NULL && n != sizeof im)
		snprintf(err, errlen, "the simulation image's model has bytes "
		         "over");
	else if (base == NULL && (cat_unpack(rec + sizeof im, n - sizeof im,
	                                     cat, why, sizeof why) != 0 ||
	                          img_check_catalogue(cat, why, sizeof why) != 0))
		snprintf(err, errlen, "the simulation image's model: %s", why);
	else if ((m = sim_model_new(&im.p, base ? base : cat)) == NULL)
		snprintf(err, errlen, "out of memory");
	else if (m->sum != im.sum) {
		snprintf(err, errlen, "the model rebuilt from the simulation "
		         "image differs from the one saved (checksum): a snapshot "
		         "continues only on the build that saved it");
		sim_model_unref(m);
		m = NULL;
	}
	free(cat);
	return m;
}

/* The base an image names checked against the one given: 0, or -1 with
 * the reason. */
static int
base_check(const img_head *h, const as_scenario *base, const char *what,
           char *err, size_t errlen)
{
	if ((h->flags & IMG_CAT_BASED) && base == NULL) {
		snprintf(err, errlen, "the %s image shares its starter catalogue "
		         "with a scenario that was not given", what);
		return -1;
	}
	return 0;
}

void *
as_sim_image_on(const as_sim *s, const as_scenario *base, size_t *len)
{
	as_sim *body = malloc(sizeof *body);
	unsigned char *rec = NULL;
	size_t n = 0;
	int based = 0;
	void *img = NULL;

	if (body != NULL &&
	    (rec = model_record(s->model, base, &n, &based)) != NULL) {
		img_head h;
		img_seg seg[3];

		*body = *s;
		memset(&body->att, 0, sizeof body->att);
		body->events = NULL;
		body->model = NULL;
		memset(&h, 0, sizeof h);
		h.kind = IMG_SIM;
		h.flags = based ? IMG_CAT_BASED : 0;
		h.body_size = sizeof *body;
		h.n_items = (size_t)s->n_events;
		h.item_size = sizeof s->events[0];
		seg[0] = (img_seg){ body, sizeof *body };
		seg[1] = (img_seg){ rec, n };
		seg[2] = (img_seg){ s->events, h.n_items * h.item_size };
		img = image_make(&h, seg, 3, 1, len);
	}
	free(rec);
	free(body);
	return img;
}

void *
as_sim_image(const as_sim *s, size_t *len)
{
	return as_sim_image_on(s, NULL, len);
}

as_sim *
as_sim_from_image_on(const void *img, size_t len, const as_scenario *base,
                     char *err, size_t errlen)
{
	img_head h;
	as_sim *s;
	const unsigned char *p = (const unsigned char *)img + sizeof h;
	char why[240];

	if (image_check(img, len, IMG_SIM, sizeof *s, sizeof *s,
	                sizeof s->events[0], &h, err, errlen) != 0 ||
	    base_check(&h, base, "simulation", err, errlen) != 0)
		return NULL;
	s = malloc(sizeof *s);
	if (s == NULL) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	memcpy(s, p, sizeof *s);
	s->events = NULL;
	s->model = NULL;
	/* the front end's pointers are never in an image (as written they
	 * are zeros): whatever bytes stand there are not followed */
	memset(&s->att, 0, sizeof s->att);
	if ((uint64_t)s->n_events != h.n_items || s->n_events < 0) {
		free(s);
		snprintf(err, errlen, "the simulation image's event count does "
		         "not match its log");
		return NULL;
	}
	s->cap_events = s->n_events;
	s->model = model_rebuild(p + sizeof *s, (size_t)h.extra_size,
	                         (h.flags & IMG_CAT_BASED) ? &base->cat : NULL,
	                         err, errlen);
	if (s->model == NULL) {
		free(s);
		return NULL;
	}
	if (s->n_events > 0) {
		s->events = malloc((size_t)s->n_events * sizeof s->events[0]);
		if (s->events == NULL) {
			as_sim_free(s);
			snprintf(err, errlen, "out of memory");
			return NULL;
		}
		memcpy(s->events, p + sizeof *s + h.extra_size,
		       (size_t)s->n_events * sizeof s->events[0]);
	}
	/* the checksum finds damage, not a change made on purpose: every
	 * member is checked before anything steps or shows it */
	if (img_check_sim(s, why, sizeof why) != 0) {
		snprintf(err, errlen, "the simulation image: %s", why);
		as_sim_free(s);
		return NULL;
	}
	return s;
}

as_sim *
as_sim_from_image(const void *img, size_t len, char *err, size_t errlen)
{
	return as_sim_from_image_on(img, len, NULL, err, errlen);
}

/* A scenario's bytes are written around its catalogue, which follows
 * packed (or not at all when it is the base's). */
#define SC_CAT_AT offsetof(as_scenario, cat)
#define SC_CAT_END (offsetof(as_scenario, cat) + sizeof(as_catalogue))
#define SC_BODY_LEN (sizeof(as_scenario) - sizeof(as_catalogue))

void *
as_scenario_image_on(const as_scenario *sc, const as_scenario *base,
                     size_t *len)
{
	int based = base != NULL && base->cat.prepared == sc->cat.prepared &&
	            cat_same_data(&sc->cat, &base->cat);
	size_t n = based ? 0 : cat_pack_size(&sc->cat);
	unsigned char *cat = malloc(n ? n : 1);
	const unsigned char *b = (const unsigned char *)sc;
	void *img = NULL;

	if (cat != NULL) {
		img_head h;
		img_seg seg[3];

		if (!based)
			cat_pack(&sc->cat, cat);
		memset(&h, 0, sizeof h);
		h.kind = IMG_SCENARIO;
		h.flags = based ? IMG_CAT_BASED : 0;
		h.body_size = sizeof *sc;
		seg[0] = (img_seg){ b, SC_CAT_AT };
		seg[1] = (img_seg){ b + SC_CAT_END, sizeof *sc - SC_CAT_END };
		seg[2] = (img_seg){ cat, n };
		img = image_make(&h, seg, 3, 2, len);
	}
	free(cat);
	return img;
}

void *
as_scenario_image(const as_scenario *sc, size_t *len)
{
	return as_scenario_image_on(sc, NULL, len);
}

/* sc, restored whole, checked member by member (image_check.c); freed
 * and NULL with the reason when anything is out of bounds. */
static as_scenario *
scenario_checked(as_scenario *sc, char *err, size_t errlen)
{
	char why[240];

	if (img_check_scenario(sc, why, sizeof why) == 0)
		return sc;
	snprintf(err, errlen, "the scenario image: %s", why);
	free(sc);
	return NULL;
}

as_scenario *
as_scenario_from_image_on(const void *img, size_t len,
                          const as_scenario *base, char *err, size_t errlen)
{
	img_head h;
	as_scenario *sc;
	unsigned char *b;
	const unsigned char *p = (const unsigned char *)img + sizeof h;
	char why[160];

	if (image_check(img, len, IMG_SCENARIO, sizeof *sc, SC_BODY_LEN, 0, &h,
	                err, errlen) != 0 ||
	    base_check(&h, base, "scenario", err, errlen) != 0)
		return NULL;
	if ((sc = malloc(sizeof *sc)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	b = (unsigned char *)sc;
	memcpy(b, p, SC_CAT_AT);
	memcpy(b + SC_CAT_END, p + SC_CAT_AT, sizeof *sc - SC_CAT_END);
	if (h.flags & IMG_CAT_BASED) {
		if (h.extra_size == 0) {
			sc->cat = base->cat;
			return scenario_checked(sc, err, errlen);
		}
		snprintf(why, sizeof why, "catalogue: bytes over");
	} else if (cat_unpack(p + SC_BODY_LEN, (size_t)h.extra_size, &sc->cat,
	                      why, sizeof why) == 0)
		return scenario_checked(sc, err, errlen);
	snprintf(err, errlen, "the scenario image's %s", why);
	free(sc);
	return NULL;
}

as_scenario *
as_scenario_from_image(const void *img, size_t len, char *err,
                       size_t errlen)
{
	return as_scenario_from_image_on(img, len, NULL, err, errlen);
}
