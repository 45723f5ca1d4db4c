/*
 * style.h - how series k looks, the same in every picture: its ASCII
 * character, its dash pattern, its mark's shape and its colour (an ANSI
 * code for a terminal, a hex colour for SVG), so that a report's SVG and
 * the terminal agree on which line is which.
 */
#ifndef AS_PLOT_STYLE_H
#define AS_PLOT_STYLE_H

#include "plot/plot.h"

/* The styles are looked up by a series' palette entry (its pal: its
 * index, or PLOT_PAL_SUCCESS / PLOT_PAL_FAILURE for an outcome).
 * ASCII character of series s (k when s is NULL): its own mark, else its
 * palette entry's. */
char plot_style_char(const plot_series *s, int k);
/* 8-bit dash pattern along a braille line (0xff: solid). */
unsigned plot_style_dash(int pal);
/* SVG stroke-dasharray ("" solid, "6 3", ...). */
const char *plot_style_svg_dash(int pal);
/* ANSI colour number (31..37, 90..97) and SVG colour ("#1f77b4"). */
int plot_style_ansi(int pal);
const char *plot_style_svg_colour(int pal);
/* The shape of series s's SVG marks: a cross when its character is X or
 * x (a failure's), else a circle, or a square for an odd palette entry
 * (so that neighbours differ in black and white too). */
enum { PLOT_SHAPE_CIRCLE, PLOT_SHAPE_SQUARE, PLOT_SHAPE_CROSS };
int plot_style_shape(const plot_series *s, int k);
/* "success", "failure" or "" (PLOT_OUT_NONE): the SVG class of a series. */
const char *plot_outcome_word(int outcome);

#endif
