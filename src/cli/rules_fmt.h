/*
 * rules_fmt.h - the class rules' table (as_rules_check) as the text the
 * `rules' command prints: a line per requirement in columns that fit 80
 * characters, every number with its unit, the sources as numbered notes.
 */
#ifndef AS_CLI_RULES_FMT_H
#define AS_CLI_RULES_FMT_H

#include "airstart/rules.h"

/* The printable width the table keeps within (a terminal's last column
 * is left free, so no line wraps on an 80-column terminal). */
#define RULES_FMT_WIDTH 79

/* The table as text, '\n' after each line; a string the caller frees
 * (NULL when out of memory).  Pure: it reads t only. */
char *rules_fmt_table(const as_rules_table *t);

/* One number of a line in its unit: "12 starts", "29.6 min", "4.8 %";
 * with sign != 0 the margin's form ("+4 starts"); a NAN is "-", an
 * infinity "never" (a charge with no compressor). */
void rules_fmt_number(const as_rule_line *l, double v, int sign, char *buf,
                      size_t len);

#endif
