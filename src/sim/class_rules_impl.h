/*
 * class_rules_impl.h - what the rule set's files share inside the
 * library: the kind of each number, key lookup and "did you mean", the
 * cross-number check, and an appending snprintf.
 */
#ifndef AS_SIM_CLASS_RULES_IMPL_H
#define AS_SIM_CLASS_RULES_IMPL_H

#include <stddef.h>

#include "airstart/rules.h"

typedef enum rk_kind { RK_COUNT, RK_FRACTION, RK_TIME } rk_kind;

rk_kind rules_kind(as_rule_id id);
/* The id of an exact key, or of KEY.source (*is_source = 1); -1. */
int rules_find(const char *key, int *is_source);
/* The known key ("name" and the sources too) nearest key; buf. */
const char *rules_suggest(const char *key, char *buf, size_t len);
/* The checks between numbers (multi_min <= multi_max): 0 or -1. */
int rules_validate(const as_rules *r, char *err, size_t errlen);

/* snprintf at buf + at, as much as fits; returns what it needed. */
size_t rules_put(char *buf, size_t len, size_t at, const char *fmt, ...)
	__attribute__((format(printf, 4, 5)));

#endif
