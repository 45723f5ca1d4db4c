/*
 * csv_put.h - the fields of the CSV tables the commands write to a FILE
 * (rules, blackout, debrief), one way for all: a text quoted with its
 * quotes doubled, a number in %.6g, a figure not reached an empty cell.
 */
#ifndef AS_CLI_CSV_PUT_H
#define AS_CLI_CSV_PUT_H

#include <stdio.h>

/* s in quotes, its quotes doubled (a reason or a list holds commas). */
void csv_put_quoted(FILE *fp, const char *s);
/* s as it is when it needs no quotes, else as csv_put_quoted. */
void csv_put_field(FILE *fp, const char *s);
/* v in %.6g; NaN (not reached, not simulated) an empty cell; an infinity
 * "inf" or "-inf", as Python's float() reads it. */
void csv_put_number(FILE *fp, double v);

#endif
