/* Small dense matrices: a real matrix's exponential, complex systems. */
#include "numeric/cdense.h"

#include <assert.h>
#include <math.h>
#include <string.h>

static void mul(int n, const double *a, const double *b, double *out)
{
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++) {
			double s = 0.0;
			for (int k = 0; k < n; k++)
				s += a[i * n + k] * b[k * n + j];
			out[i * n + j] = s;
		}
}

static double norm1(int n, const double *a)
{
	double best = 0.0;
	for (int j = 0; j < n; j++) {
		double s = 0.0;
		for (int i = 0; i < n; i++)
			s += fabs(a[i * n + j]);
		best = fmax(best, s);
	}
	return best;
}

void rw_expm(int n, const double *a, double *out)
{
	assert(n >= 1 && n <= RW_CDENSE_MAX);
	double b[RW_CDENSE_MAX * RW_CDENSE_MAX], term[RW_CDENSE_MAX * RW_CDENSE_MAX];
	double next[RW_CDENSE_MAX * RW_CDENSE_MAX];
	const int nn = n * n;
	const double norm = norm1(n, a);
	int s = 0;
	if (norm > 0.25)
		s = (int)ceil(log2(norm / 0.25));
	const double scale = ldexp(1.0, -s);
	for (int k = 0; k < nn; k++)
		b[k] = a[k] * scale;
	/* out = sum_k b^k / k!, k = 0..18 */
	memset(out, 0, (size_t)nn * sizeof *out);
	memset(term, 0, (size_t)nn * sizeof *term);
	for (int i = 0; i < n; i++)
		out[i * n + i] = term[i * n + i] = 1.0;
	for (int k = 1; k <= 18; k++) {
		mul(n, term, b, next);
		for (int i = 0; i < nn; i++) {
			term[i] = next[i] / k;
			out[i] += term[i];
		}
	}
	for (int k = 0; k < s; k++) {
		mul(n, out, out, next);
		memcpy(out, next, (size_t)nn * sizeof *out);
	}
}

bool rw_csolve(int n, double complex *a, double complex *b)
{
	assert(n >= 1 && n <= RW_CDENSE_MAX);
	for (int c = 0; c < n; c++) {
		int p = c;
		for (int r = c + 1; r < n; r++)
			if (cabs(a[r * n + c]) > cabs(a[p * n + c]))
				p = r;
		if (a[p * n + c] == 0.0)
			return false;
		if (p != c) {
			for (int k = c; k < n; k++) {
				double complex t = a[c * n + k];
				a[c * n + k] = a[p * n + k];
				a[p * n + k] = t;
			}
			double complex t = b[c];
			b[c] = b[p];
			b[p] = t;
		}
		for (int r = c + 1; r < n; r++) {
			double complex f = a[r * n + c] / a[c * n + c];
			for (int k = c + 1; k < n; k++)
				a[r * n + k] -= f * a[c * n + k];
			b[r] -= f * b[c];
		}
	}
	for (int r = n - 1; r >= 0; r--) {
		double complex s = b[r];
		for (int k = r + 1; k < n; k++)
			s -= a[r * n + k] * b[k];
		b[r] = s / a[r * n + r];
	}
	return true;
}
