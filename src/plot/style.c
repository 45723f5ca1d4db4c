/*
 * style.c - one table of series styles.  The first is solid and blue;
 * after it the dash patterns differ as well as the colours, so that a
 * picture printed in black and white, or braille piped to a file, still
 * tells the series apart.
 */
#include "plot/style.h"

static const struct {
	char ch;
	unsigned dash;
	const char *svg_dash;
	int ansi;
	const char *svg;
} plot_styles[PLOT_MAX_SERIES] = {
	{ '*', 0xffu, "", 34, "#1f77b4" },
	{ '+', 0x3fu, "8 3", 31, "#d62728" },
	{ 'o', 0x33u, "3 3", 32, "#2ca02c" },
	{ 'x', 0x55u, "1 3", 35, "#9467bd" },
	{ '#', 0x0fu, "10 6", 36, "#17becf" },
	{ '@', 0x5fu, "8 3 2 3", 33, "#bcbd22" },
	{ '%', 0x37u, "4 2 1 2", 90, "#7f7f7f" },
	{ '=', 0x1bu, "2 2 6 2", 91, "#ff7f0e" },
};

char
plot_style_char(const plot_series *s, int k)
{
	if (s != NULL && s->mark != '\0')
		return s->mark;
	return plot_styles[k % PLOT_MAX_SERIES].ch;
}

unsigned
plot_style_dash(int k)
{
	return plot_styles[k % PLOT_MAX_SERIES].dash;
}

const char *
plot_style_svg_dash(int k)
{
	return plot_styles[k % PLOT_MAX_SERIES].svg_dash;
}

int
plot_style_ansi(int k)
{
	return plot_styles[k % PLOT_MAX_SERIES].ansi;
}

const char *
plot_style_svg_colour(int k)
{
	return plot_styles[k % PLOT_MAX_SERIES].svg;
}

int
plot_style_cross(const plot_series *s, int k)
{
	if (s != NULL && s->mark != '\0')
		return s->mark == 'X' || s->mark == 'x';
	return k % 2 == 1;
}
