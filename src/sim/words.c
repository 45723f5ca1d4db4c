/*
 * words.c - the edit distance behind every "did you mean".  Three rows
 * on the stack are enough (a swap looks two rows back), so the library
 * allocates nothing for a suggestion.
 */
#include "airstart/words.h"

#include <string.h>

int
as_edit_distance(const char *a, const char *b)
{
	int rows[3][AS_WORD_MAX + 1];
	size_t la = strlen(a), lb = strlen(b), i, j;

	if (la > AS_WORD_MAX || lb > AS_WORD_MAX)
		return (int)(la > lb ? la : lb);
	for (j = 0; j <= lb; j++)
		rows[0][j] = (int)j;
	for (i = 1; i <= la; i++) {
		int *cur = rows[i % 3], *up = rows[(i - 1) % 3],
		    *up2 = rows[(i + 1) % 3];   /* (i - 2) % 3 */

		cur[0] = (int)i;
		for (j = 1; j <= lb; j++) {
			int v = up[j] + 1;

			if (cur[j - 1] + 1 < v)
				v = cur[j - 1] + 1;
			if (up[j - 1] + (a[i - 1] != b[j - 1]) < v)
				v = up[j - 1] + (a[i - 1] != b[j - 1]);
			if (i > 1 && j > 1 && a[i - 1] == b[j - 2] &&
			    a[i - 2] == b[j - 1] && up2[j - 2] + 1 < v)
				v = up2[j - 2] + 1;
			cur[j] = v;
		}
	}
	return rows[la % 3][lb];
}
