/*
 * style.c - one table of series styles.  The first is solid and blue;
 * after it the dash patterns differ as well as the colours, so that a
 * picture printed in black and white, or braille piped to a file, still
 * tells the series apart.  Two entries past the ordinary ones belong to a
 * start's outcome, so that every plot draws a success and a failure
 * alike (green circles, red crosses): no ordinary series is red or green,
 * so neither reads as an outcome by accident.
 */
#include "plot/style.h"

static const struct {
	char ch;
	unsigned dash;
	const char *svg_dash;
	int ansi;
	const char *svg;
} plot_styles[PLOT_NPAL] = {
	{ '*', 0xffu, "", 34, "#1f77b4" },
	{ '+', 0x3fu, "8 3", 33, "#ff7f0e" },
	{ 'o', 0x33u, "3 3", 35, "#9467bd" },
	{ 'x', 0x55u, "1 3", 36, "#17becf" },
	{ '#', 0x0fu, "10 6", 94, "#8c564b" },
	{ '@', 0x5fu, "8 3 2 3", 93, "#bcbd22" },
	{ '%', 0x37u, "4 2 1 2", 90, "#7f7f7f" },
	{ '=', 0x1bu, "2 2 6 2", 95, "#e377c2" },
	/* PLOT_PAL_SUCCESS, PLOT_PAL_FAILURE */
	{ 'o', 0xffu, "", 32, "#2ca02c" },
	{ 'X', 0xffu, "", 31, "#d62728" },
};

static int
pal_of(int pal)
{
	return pal >= 0 && pal < PLOT_NPAL ? pal : pal < 0 ? 0 :
	       pal % PLOT_NCOLOURS;
}

char
plot_style_char(const plot_series *s, int k)
{
	if (s != NULL && s->mark != '\0')
		return s->mark;
	return plot_styles[pal_of(s != NULL ? s->pal : k)].ch;
}

unsigned
plot_style_dash(int pal)
{
	return plot_styles[pal_of(pal)].dash;
}

const char *
plot_style_svg_dash(int pal)
{
	return plot_styles[pal_of(pal)].svg_dash;
}

int
plot_style_ansi(int pal)
{
	return plot_styles[pal_of(pal)].ansi;
}

const char *
plot_style_svg_colour(int pal)
{
	return plot_styles[pal_of(pal)].svg;
}

int
plot_style_shape(const plot_series *s, int k)
{
	/* the cross is the failure's; only a mark that asks for it (its
	 * character X or x) has one, so no other series reads as failed */
	if (s != NULL && (s->mark == 'X' || s->mark == 'x'))
		return PLOT_SHAPE_CROSS;
	return (s != NULL ? s->pal : k) % 2 == 1 ? PLOT_SHAPE_SQUARE :
	       PLOT_SHAPE_CIRCLE;
}

const char *
plot_outcome_word(int outcome)
{
	return outcome == PLOT_OUT_SUCCESS ? "success" :
	       outcome == PLOT_OUT_FAILURE ? "failure" : "";
}
