/* Anderson mixing (numeric/anderson.h): the history of an iteration's
 * changes and the least-squares coefficients that combine them. */
#include "numeric/anderson.h"

#include <assert.h>
#include <math.h>
#include <stdbool.h>
#include <string.h>

size_t rw_anderson_size(int n, int depth) { return (size_t)n * (size_t)(2 + 3 * depth); }

void rw_anderson_init(rw_anderson *a, int n, int depth, double *mem)
{
	assert(depth >= 0 && depth <= RW_ANDERSON_MAX_DEPTH);
	memset(a, 0, sizeof *a);
	a->n = n;
	a->depth = depth;
	a->f = mem;
	a->g = mem + n;
	for (int k = 0; k < depth; k++) {
		double *base = mem + (size_t)n * (size_t)(2 + 3 * k);
		a->df[k] = base;
		a->dq[k] = base + n;
		a->p[k] = base + 2 * n;
	}
}

void rw_anderson_record(rw_anderson *a, int it, const double *f, const double *g)
{
	const int n = a->n;
	if (it > 0) {
		const int s = (it - 1) % a->depth;
		for (int i = 0; i < n; i++) {
			a->df[s][i] = f[i] - a->f[i];
			a->dq[s][i] = g[i] - a->g[i];
		}
	}
	memcpy(a->f, f, (size_t)n * sizeof *f);
	memcpy(a->g, g, (size_t)n * sizeof *g);
}

static double dot(const double *a, const double *b, int n)
{
	double s = 0.0;
	for (int i = 0; i < n; i++)
		s += a[i] * b[i];
	return s;
}

int rw_anderson_coefficients(const rw_anderson *a, int it, const double *f, double *gamma,
                             int *slot)
{
	const int n = a->n, depth = a->depth;
	int m = it < depth ? it : depth;
	for (; m > 0; m--) {
		double g[RW_ANDERSON_MAX_DEPTH * RW_ANDERSON_MAX_DEPTH], b[RW_ANDERSON_MAX_DEPTH];
		for (int r = 0; r < m; r++)
			slot[r] = (it - 1 - r) % depth; /* newest first */
		for (int r = 0; r < m; r++) {
			b[r] = dot(a->df[slot[r]], f, n);
			for (int c = 0; c <= r; c++)
				g[r * m + c] = g[c * m + r] =
				    dot(a->df[slot[r]], a->df[slot[c]], n);
		}
		bool ok = true;
		for (int r = 0; r < m && ok; r++) {
			for (int c = 0; c <= r; c++) {
				double v = g[r * m + c];
				for (int k = 0; k < c; k++)
					v -= g[r * m + k] * g[c * m + k];
				if (c < r) {
					g[r * m + c] = v / g[c * m + c];
				} else if (v > 1e-10 * g[r * m + r]) {
					g[r * m + r] = sqrt(v);
				} else {
					ok = false;
					break;
				}
			}
		}
		if (!ok)
			continue;
		for (int r = 0; r < m; r++) {
			double v = b[r];
			for (int k = 0; k < r; k++)
				v -= g[r * m + k] * gamma[k];
			gamma[r] = v / g[r * m + r];
		}
		for (int r = m - 1; r >= 0; r--) {
			double v = gamma[r];
			for (int k = r + 1; k < m; k++)
				v -= g[k * m + r] * gamma[k];
			gamma[r] = v / g[r * m + r];
		}
		return m;
	}
	return 0;
}

void rw_anderson_applied(rw_anderson *a, int it, const double *d)
{
	memcpy(a->p[it % a->depth], d, (size_t)a->n * sizeof *d);
}
