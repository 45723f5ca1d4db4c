/*
 * image.c - a simulation's and a scenario's value as bytes, for snapshot
 * files.  Both are plain structs with no pointers into themselves (the
 * event log is the one heap block), so the image is the struct itself with
 * its attachments cleared, then the log: reading it back gives a value
 * that continues bit for bit.  The price is that an image is only good for
 * the build that wrote it; the header says which layout it is, and a
 * checksum catches a damaged file.
 */
#include "sim/engine_impl.h"
#include "sim/scenario_impl.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define IMG_MAGIC "ASIMAGE"   /* 8 bytes with its NUL */
#define IMG_VERSION 1u

enum img_kind { IMG_SIM = 1, IMG_SCENARIO = 2 };

typedef struct img_head {
	char magic[8];
	uint32_t kind, version;
	uint64_t struct_size;  /* sizeof the struct: the layout, roughly */
	uint64_t n_items;      /* events that follow (a simulation) */
	uint64_t item_size;
	uint64_t sum;          /* FNV-1a of everything after the header */
} img_head;

static uint64_t
fnv1a(const unsigned char *p, size_t n)
{
	uint64_t h = 1469598103934665603ull;

	while (n-- > 0)
		h = (h ^ *p++) * 1099511628211ull;
	return h;
}

static void *
image_make(unsigned kind, const void *body, size_t size, const void *items,
           size_t n_items, size_t item_size, size_t *len)
{
	size_t total = sizeof(img_head) + size + n_items * item_size;
	unsigned char *img = calloc(1, total);
	img_head h;

	if (img == NULL)
		return NULL;
	memset(&h, 0, sizeof h);
	memcpy(h.magic, IMG_MAGIC, sizeof h.magic);
	h.kind = kind;
	h.version = IMG_VERSION;
	h.struct_size = size;
	h.n_items = n_items;
	h.item_size = item_size;
	memcpy(img + sizeof h, body, size);
	if (n_items > 0)
		memcpy(img + sizeof h + size, items, n_items * item_size);
	h.sum = fnv1a(img + sizeof h, total - sizeof h);
	memcpy(img, &h, sizeof h);
	*len = total;
	return img;
}

/* The header of img checked against what this build would write; 0, or
 * -1 with the reason. */
static int
image_check(const void *img, size_t len, unsigned kind, size_t size,
            size_t item_size, img_head *h, char *err, size_t errlen)
{
	const char *what = kind == IMG_SIM ? "simulation" : "scenario";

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
	if (h->version != IMG_VERSION || h->struct_size != size ||
	    (h->n_items > 0 && h->item_size != item_size)) {
		snprintf(err, errlen, "the %s image was written by another "
		         "build of airstart (layout %llu bytes, this build's %zu): "
		         "snapshots load only into the build that saved them",
		         what, (unsigned long long)h->struct_size, size);
		return -1;
	}
	if (h->n_items > (len - sizeof *h) / (item_size ? item_size : 1) ||
	    len != sizeof *h + size + h->n_items * item_size) {
		snprintf(err, errlen, "the %s image is truncated or has bytes "
		         "over (%zu bytes)", what, len);
		return -1;
	}
	if (fnv1a((const unsigned char *)img + sizeof *h, len - sizeof *h) !=
	    h->sum) {
		snprintf(err, errlen, "the %s image is damaged (checksum)", what);
		return -1;
	}
	return 0;
}

void *
as_sim_image(const as_sim *s, size_t *len)
{
	as_sim *body = malloc(sizeof *body);
	void *img;

	if (body == NULL)
		return NULL;
	*body = *s;
	memset(&body->att, 0, sizeof body->att);
	body->events = NULL;
	img = image_make(IMG_SIM, body, sizeof *body, s->events,
	                 (size_t)s->n_events, sizeof s->events[0], len);
	free(body);
	return img;
}

as_sim *
as_sim_from_image(const void *img, size_t len, char *err, size_t errlen)
{
	img_head h;
	as_sim *s;
	const unsigned char *p = img;

	if (image_check(img, len, IMG_SIM, sizeof *s, sizeof s->events[0], &h,
	                err, errlen) != 0)
		return NULL;
	s = malloc(sizeof *s);
	if (s == NULL) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	memcpy(s, p + sizeof h, sizeof *s);
	if ((uint64_t)s->n_events != h.n_items || s->n_events < 0) {
		free(s);
		snprintf(err, errlen, "the simulation image's event count does "
		         "not match its log");
		return NULL;
	}
	s->cap_events = s->n_events;
	s->events = NULL;
	if (s->n_events > 0) {
		s->events = malloc((size_t)s->n_events * sizeof s->events[0]);
		if (s->events == NULL) {
			free(s);
			snprintf(err, errlen, "out of memory");
			return NULL;
		}
		memcpy(s->events, p + sizeof h + sizeof *s,
		       (size_t)s->n_events * sizeof s->events[0]);
	}
	return s;
}

void *
as_scenario_image(const as_scenario *sc, size_t *len)
{
	return image_make(IMG_SCENARIO, sc, sizeof *sc, NULL, 0, 0, len);
}

as_scenario *
as_scenario_from_image(const void *img, size_t len, char *err,
                       size_t errlen)
{
	img_head h;
	as_scenario *sc;

	if (image_check(img, len, IMG_SCENARIO, sizeof *sc, 0, &h, err,
	                errlen) != 0)
		return NULL;
	sc = malloc(sizeof *sc);
	if (sc == NULL) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	memcpy(sc, (const unsigned char *)img + sizeof h, sizeof *sc);
	return sc;
}
