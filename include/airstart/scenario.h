/*
 * scenario.h - engine configurations: INI files with `base =' inheritance,
 * the starter catalogue CSV beside them, and the compiled-in nominal
 * C26:33L9 scenario.
 *
 * Every function that can fail returns NULL or -1 and writes one message to
 * err ("FILE:LINE: what is wrong; what is allowed"), and changes nothing.
 */
#ifndef AIRSTART_SCENARIO_H
#define AIRSTART_SCENARIO_H

#include <stddef.h>
#include <stdint.h>

typedef struct as_scenario as_scenario;
typedef struct as_fault as_fault;   /* airstart/sim.h */

/* The compiled-in nominal scenario (scenarios/c26-33l9.ini and its
 * catalogue, embedded at build time). */
as_scenario *as_scenario_new_default(char *err, size_t errlen);
as_scenario *as_scenario_load(const char *path, char *err, size_t errlen);
as_scenario *as_scenario_dup(const as_scenario *sc);
/* The scenario as bytes for a snapshot file, and back (the same build
 * only, as as_sim_image); NULL with a reason. */
void *as_scenario_image(const as_scenario *sc, size_t *len);
as_scenario *as_scenario_from_image(const void *img, size_t len, char *err,
                                    size_t errlen);
/* The same, the starter catalogue left out when it equals base's (the
 * scenario as loaded beside the scenario as set); reading needs base. */
void *as_scenario_image_on(const as_scenario *sc, const as_scenario *base,
                           size_t *len);
as_scenario *as_scenario_from_image_on(const void *img, size_t len,
                                       const as_scenario *base, char *err,
                                       size_t errlen);
void as_scenario_free(as_scenario *sc);

/* Set one parameter from text with an optional unit ("30 bar").  Setting
 * starter.catalogue loads that CSV (relative to the scenario's folder). */
int as_scenario_set(as_scenario *sc, const char *name, const char *value,
                    char *err, size_t errlen);
/* Value in the display unit with the unit ("24.9 bar"), every digit that
 * reads back as the same value.  -1: unknown name. */
int as_scenario_format(const as_scenario *sc, const char *name,
                       char *buf, size_t len);
/* The same for people: six significant digits, whole numbers in full
 * ("80.0231 rpm" for 8.38 rad/s).  -1: unknown name. */
int as_scenario_show(const as_scenario *sc, const char *name,
                     char *buf, size_t len);
/* Nonzero when the value differs from the table default. */
int as_scenario_changed(const as_scenario *sc, const char *name);
/* Nonzero when the parameter at index i of the table (as_param_at) holds
 * the same value in both scenarios: a comparison without formatting, what
 * a list of the changed settings asks of every parameter.  0 for an index
 * out of the table. */
int as_scenario_same_at(const as_scenario *a, const as_scenario *b, int i);
/* Write a complete, re-loadable INI (every parameter), atomically: a
 * temporary file beside the target, then rename. */
int as_scenario_save(const as_scenario *sc, const char *path,
                     char *err, size_t errlen);
/* Short name: file name without .ini, or "c26-33l9" for the default. */
const char *as_scenario_name(const as_scenario *sc);

/*
 * Prepared faults: the lesson's faults, part of the scenario (saved in its
 * [faults] section, copied with it).  Every simulation made from the
 * scenario (as_sim_new: the live start, campaigns, compare, sweeps,
 * sizing) arms each one at its trigger relative to its own start button:
 * "now" from the button on, "at T" at T s after it, "on EVENT" at that
 * event of that start.  Ids are 1, 2, ... in order of adding, never reused
 * within the scenario.
 */
/* Add a fault (values checked against this engine).  Returns its id, or
 * -1 with a message and nothing changed (bad value, table full). */
int as_scenario_fault_add(as_scenario *sc, const as_fault *f, char *err,
                          size_t errlen);
/* Remove fault id (-1: all).  Returns the number removed, or -1 with a
 * message when there is no such id. */
int as_scenario_fault_clear(as_scenario *sc, int id, char *err,
                            size_t errlen);
int as_scenario_fault_count(const as_scenario *sc);
/* The i-th prepared fault (0-based, in id order) into *f; returns its id,
 * or -1 when i is out of range. */
int as_scenario_fault_at(const as_scenario *sc, int i, as_fault *f);
/* "#1 misfire 2, #2 friction all x1.8", or "none": the faults a command
 * runs with, for its output.  Returns the length, like snprintf. */
int as_scenario_faults_line(const as_scenario *sc, char *buf, size_t len);

/* The scenario's fingerprint: FNV-1a (64 bits) over every parameter's
 * saved text and the prepared faults, the one a sweep's shard file
 * carries ("# scenario %016llx") to tell two scenarios apart; the HTML
 * report prints it.  Not a secret, only a label of the values. */
uint64_t as_scenario_fingerprint(const as_scenario *sc);

#endif
