/*
 * cmd-plant-engine.h - `ack', `stop' and `step' with a plant loaded, on
 * the engine `engine NAME' chose (cmd-plant-engine.c): the single
 * engine's commands hand over to these, so the dashboard's keys on a
 * plant's engine go through the command table as on one engine.
 */
#ifndef AS_CLI_CMD_PLANT_ENGINE_H
#define AS_CLI_CMD_PLANT_ENGINE_H

#include "cli/cmd.h"

/* id -1: every alarm of the engine. */
int plant_engine_ack(cmd_ctx *ctx, long id);
int plant_engine_stop(cmd_ctx *ctx);
/* revs: revolutions of the chosen engine (1 by default). */
int plant_engine_step(cmd_ctx *ctx, double revs);

#endif
