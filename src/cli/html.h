/*
 * html.h - the few pieces of HTML that report --html writes: text made
 * safe to put in an element or a quoted attribute, and table rows.
 */
#ifndef AS_CLI_HTML_H
#define AS_CLI_HTML_H

#include <stdio.h>

#include "cli/ctx.h"

/* s with &, <, >, " and ' written as entities, so that any text (an event
 * detail, a file name, a design's label) reads as text and never as
 * markup, in element content and in a quoted attribute alike. */
void html_text(FILE *fp, const char *s);
/* The same for a formatted text (at most 4095 bytes of it). */
void html_textf(FILE *fp, const char *fmt, ...) CTX_PRINTFLIKE(2, 3);
/* A name (a metric, a parameter, an answer: "bottle_start_bar",
 * "size.onoff.volume_m3") escaped, with a <wbr> after each '_' and '.'
 * that a letter follows, so a narrow column breaks it there and not in
 * the middle of a word or a number. */
void html_name(FILE *fp, const char *s);
/* <th>name</th>, the name written by html_name. */
void html_th(FILE *fp, const char *name);
/* <tag>text</tag> with the text escaped. */
void html_elem(FILE *fp, const char *tag, const char *text);
/* One table row of n cells, <th> when head (written as names, html_name),
 * each escaped; a NULL cell is an empty one. */
void html_row(FILE *fp, int head, int n, const char *const cells[]);

#endif
