/*
 * image_check.h - what an image read back (image.c) holds, checked member
 * by member before anything runs on it.  An image's checksum finds a
 * damaged file, not a crafted one (whoever changes a byte can recompute
 * the sum), so every count, index, enum, string and number that a step,
 * a command or a view uses to address an array or to bound a loop is
 * checked against what this build could have written.
 *
 * Each returns 0, or -1 with "what is wrong (value, allowed range)" in
 * err; the reader puts the image's name before it and the file's reader
 * the record's and the file's.
 */
#ifndef AS_SIM_IMAGE_CHECK_H
#define AS_SIM_IMAGE_CHECK_H

#include <stddef.h>

#include "airstart/sim.h"
#include "airstart/scenario.h"
#include "model/params.h"
#include "model/catalogue.h"

/* The simulation restored, its model rebuilt and its event log in place
 * (s->model must be the rebuilt one: the checks compare with it). */
int img_check_sim(const as_sim *s, char *err, size_t errlen);
/* The scenario restored, its catalogue unpacked. */
int img_check_scenario(const as_scenario *sc, char *err, size_t errlen);

/* A starter catalogue unpacked: its table as cat_validate wants it and,
 * prepared, what cat_prepare derives from it. */
int img_check_catalogue(const as_catalogue *c, char *err, size_t errlen);
/* One prepared or instructor's fault on an engine of `cylinders'. */
int img_check_fault(const as_fault *f, int cylinders, char *err,
                    size_t errlen);
/* A parameter set: every table entry in its range (strict) or, for a
 * simulation's, whose faults, air plant and start move a few doubles past
 * the table's ranges, those few not NaN and the rest in range. */
int img_check_params(const as_params *p, int strict, char *err,
                     size_t errlen);

/* The members of struct as_sim the checks cover, as offset and size pairs
 * in order (the test that a member added gets a check reads it). */
typedef struct img_member {
	const char *name;
	size_t offset, size;
} img_member;
const img_member *img_sim_members(int *n);

#endif
