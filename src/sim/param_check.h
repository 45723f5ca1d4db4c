/*
 * param_check.h - the checks between parameters that no single range can
 * express.  `set', scenario loading and as_sim_new all run them, so a
 * value `set' accepts is one a start accepts.
 */
#ifndef AS_SIM_PARAM_CHECK_H
#define AS_SIM_PARAM_CHECK_H

#include <stddef.h>
#include "airstart/params.h"
#include "model/params.h"

#define PARAM_CHECK_NAMES 3

/* 0 when the parameters fit together.  Else -1 with the message (what is
 * wrong and what is allowed) and, in names, the table entries the message
 * is about (NULL-terminated), so a loader can point at the line that set
 * one of them. */
int params_check(const as_params *p,
                 const as_param_info *names[PARAM_CHECK_NAMES + 1],
                 char *err, size_t errlen);

#endif
