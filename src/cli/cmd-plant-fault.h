/*
 * cmd-plant-fault.h - the plant's forms of `inject', `faults' and `clear'
 * (cmd-plant-fault.c), which cmd-fault.c hands over to while a plant is
 * loaded, and the words `air' and `status' show its faults by.
 */
#ifndef AS_CLI_CMD_PLANT_FAULT_H
#define AS_CLI_CMD_PLANT_FAULT_H

#include <stddef.h>
#include "cli/cmd.h"

struct as_plant;

/* cmd-fault.c's way of wording a parser's message, and its note on a
 * fault moot in the scenario's control mode. */
typedef int (*flt_error_fn)(cmd_ctx *ctx, const char *kind, const char *err);
typedef void (*flt_note_fn)(cmd_ctx *ctx, const as_scenario *sc,
                            const as_fault *f);

/* cmd-fault.c: the one wording of when a fault applies, prepared (its
 * trigger; now: the words for none) and in a start (its state). */
void cmd_fault_trigger(const as_fault *f, const char *now, char *buf,
                       size_t len);
void cmd_fault_when(const as_fault_info *fi, const char *now, char *buf,
                    size_t len);

int plant_fault_inject(cmd_ctx *ctx, int argc, char **argv, flt_error_fn perr,
                       flt_note_fn note);
int plant_fault_list(cmd_ctx *ctx);
/* id -1: all. */
int plant_fault_clear(cmd_ctx *ctx, long id);
/* `save FILE' with a plant loaded: the plant file, its [faults] the
 * plant's fault table now. */
int plant_fault_save(cmd_ctx *ctx, const char *path);
/* A line per fault of the plant's own that took effect after t0 (s). */
void plant_fault_news(cmd_ctx *ctx, double t0);
/* `events' with a plant: every engine's events and the plant's own
 * faults', on the plant's clock, each with its part's name. */
int plant_fault_events(cmd_ctx *ctx);
/* What acts on the plant's air now, "" for nothing. */
void plant_fault_acting(const struct as_plant *p, char *buf, size_t len);
/* Completion of inject's words with a plant; 1: nothing else to offer. */
int plant_fault_complete(cpl *c, const cmd_ctx *ctx, int nw, char **w);

#endif
