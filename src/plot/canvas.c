/*
 * canvas.c - a grid of character cells that dots are drawn on: 2 x 4
 * dots a cell in Unicode braille (U+2800 + the dot bits), one dot a cell
 * in ASCII, where the dot is the series' character.
 */
#include "plot/plot.h"

#include <stdlib.h>
#include <string.h>

/* The braille dot bits by position in the cell: column 0 is dots 1, 2,
 * 3 and 7 from the top, column 1 dots 4, 5, 6 and 8 (Unicode's order). */
static const unsigned char plot_dot_bit[4][2] = {
	{ 0x01, 0x08 }, { 0x02, 0x10 }, { 0x04, 0x20 }, { 0x40, 0x80 },
};

int
plot_canvas_init(plot_canvas *c, int w, int h, int braille)
{
	size_t n = (size_t)w * (size_t)h;

	memset(c, 0, sizeof *c);
	if (w <= 0 || h <= 0)
		return -1;
	c->bits = calloc(n, 1);
	c->owner = malloc(n);
	c->ascii = malloc(n);
	if (c->bits == NULL || c->owner == NULL || c->ascii == NULL) {
		plot_canvas_free(c);
		return -1;
	}
	memset(c->owner, -1, n);
	memset(c->ascii, ' ', n);
	c->w = w;
	c->h = h;
	c->braille = braille != 0;
	c->dw = braille ? w * 2 : w;
	c->dh = braille ? h * 4 : h;
	return 0;
}

void
plot_canvas_free(plot_canvas *c)
{
	free(c->bits);
	free(c->owner);
	free(c->ascii);
	memset(c, 0, sizeof *c);
}

void
plot_canvas_dot(plot_canvas *c, int x, int y, int series, char mark)
{
	int cell;

	if (x < 0 || y < 0 || x >= c->dw || y >= c->dh)
		return;
	if (c->braille) {
		cell = (y / 4) * c->w + x / 2;
		c->bits[cell] |= plot_dot_bit[y % 4][x % 2];
	} else {
		cell = y * c->w + x;
		c->bits[cell] = 1;
		c->ascii[cell] = mark;
	}
	c->owner[cell] = (signed char)series;
}

void
plot_canvas_mark(plot_canvas *c, int x, int y, int series, char ch)
{
	int cell;

	if (x < 0 || y < 0 || x >= c->dw || y >= c->dh)
		return;
	cell = c->braille ? (y / 4) * c->w + x / 2 : y * c->w + x;
	c->bits[cell] |= c->braille ? 0 : 1;
	c->ascii[cell] = ch;
	c->owner[cell] = (signed char)series;
}

int
plot_canvas_get(const plot_canvas *c, int x, int y)
{
	if (x < 0 || y < 0 || x >= c->dw || y >= c->dh)
		return 0;
	if (c->braille)
		return (c->bits[(y / 4) * c->w + x / 2] &
		        plot_dot_bit[y % 4][x % 2]) != 0;
	return c->bits[y * c->w + x] != 0;
}

/* Bresenham's line: every dot the ideal line passes nearest, in integer
 * steps so that the same ends always give the same dots. */
void
plot_canvas_line(plot_canvas *c, int x0, int y0, int x1, int y1,
                 int series, char mark, unsigned dash, int *phase)
{
	int dx = abs(x1 - x0), dy = -abs(y1 - y0);
	int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
	int e = dx + dy, ph = phase != NULL ? *phase : 0;

	for (;;) {
		if (dash & (1u << (ph & 7)))
			plot_canvas_dot(c, x0, y0, series, mark);
		ph++;
		if (x0 == x1 && y0 == y1)
			break;
		int e2 = 2 * e;
		if (e2 >= dy) {
			e += dy;
			x0 += sx;
		}
		if (e2 <= dx) {
			e += dx;
			y0 += sy;
		}
	}
	/* the next segment begins on this one's last dot: step back over it
	 * so the pattern does not skip */
	if (phase != NULL)
		*phase = ph - 1;
}

void
plot_braille_char(unsigned bits, char out[4])
{
	unsigned cp = 0x2800u + (bits & 0xffu);

	out[0] = (char)(0xe0 | (cp >> 12));
	out[1] = (char)(0x80 | ((cp >> 6) & 0x3f));
	out[2] = (char)(0x80 | (cp & 0x3f));
	out[3] = '\0';
}
