/*
 * image.h - the layout of the engine's images (image.c), for the tests
 * that damage one on purpose: the header, and the record a simulation's
 * model is rebuilt from.
 */
#ifndef AS_SIM_IMAGE_H
#define AS_SIM_IMAGE_H

#include <stdint.h>

#include "model/params.h"

#define IMG_MAGIC "ASIMAGE"   /* 8 bytes with its NUL */
#define IMG_VERSION 2u        /* 2: shared model rebuilt, packed tables */

enum img_kind { IMG_SIM = 1, IMG_SCENARIO = 2 };

typedef struct img_head {
	char magic[8];
	uint32_t kind, version;
	uint32_t flags;        /* IMG_CAT_BASED */
	uint32_t pad;
	uint64_t layout;       /* img_layout(): this build's structs */
	uint64_t body_size;    /* sizeof the struct */
	uint64_t body_len;     /* its bytes written: all but its catalogue */
	uint64_t extra_size;   /* what follows it: model, catalogue */
	uint64_t n_items;      /* events that follow (a simulation) */
	uint64_t item_size;
	uint64_t sum;          /* FNV-1a of everything after the header */
} img_head;

/* The image's catalogue is its base's (the scenario handed to the
 * reader), not in the image: a snapshot's scenario as set and as loaded
 * and its simulation share one starter table more often than not. */
enum { IMG_CAT_BASED = 1u };

/* A simulation's model as the image carries it, before the packed
 * catalogue. */
typedef struct img_model {
	as_params p;
	uint64_t sum;          /* sim_model_sum of the model saved */
} img_model;

#endif
