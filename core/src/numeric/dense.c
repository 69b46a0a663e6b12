/* Small dense linear algebra: LU with partial pivoting, and the symmetric
 * eigenproblem by cyclic Jacobi rotations (slow for large n, but exact to
 * rounding and simple; the vehicle has at most a few hundred unknowns and
 * its modes are computed once). */
#include "numeric/dense.h"

#include <math.h>
#include <string.h>

bool rw_dense_lu(int n, double *a, int *piv)
{
	for (int k = 0; k < n; k++) {
		int p = k;
		for (int i = k + 1; i < n; i++)
			if (fabs(a[i * n + k]) > fabs(a[p * n + k]))
				p = i;
		piv[k] = p;
		if (a[p * n + k] == 0.0)
			return false;
		/* the rows' remaining columns only: the multipliers already
		 * stored stay with the elimination step that made them, as the
		 * solve, which interchanges as it eliminates, reads them
		 * (LINPACK's dgefa and dgesl) */
		if (p != k)
			for (int j = k; j < n; j++) {
				double t = a[k * n + j];
				a[k * n + j] = a[p * n + j];
				a[p * n + j] = t;
			}
		const double inv = 1.0 / a[k * n + k];
		for (int i = k + 1; i < n; i++) {
			double f = a[i * n + k] * inv;
			a[i * n + k] = f;
			if (f != 0.0)
				for (int j = k + 1; j < n; j++)
					a[i * n + j] -= f * a[k * n + j];
		}
	}
	return true;
}

void rw_dense_lu_solve(int n, const double *lu, const int *piv, double *b)
{
	for (int k = 0; k < n; k++) {
		if (piv[k] != k) {
			double t = b[k];
			b[k] = b[piv[k]];
			b[piv[k]] = t;
		}
		for (int i = k + 1; i < n; i++)
			b[i] -= lu[i * n + k] * b[k];
	}
	for (int i = n - 1; i >= 0; i--) {
		double s = b[i];
		for (int j = i + 1; j < n; j++)
			s -= lu[i * n + j] * b[j];
		b[i] = s / lu[i * n + i];
	}
}

void rw_dense_eigen_sym(int n, double *a, double *w, double *v)
{
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++)
			v[i * n + j] = i == j ? 1.0 : 0.0;
	for (int sweep = 0; sweep < 100; sweep++) {
		double off = 0.0, diag = 0.0;
		for (int i = 0; i < n; i++) {
			diag += a[i * n + i] * a[i * n + i];
			for (int j = i + 1; j < n; j++)
				off += a[i * n + j] * a[i * n + j];
		}
		if (off <= 1e-30 * diag)
			break;
		for (int p = 0; p < n; p++)
			for (int q = p + 1; q < n; q++) {
				double apq = a[p * n + q];
				if (fabs(apq) < 1e-300)
					continue;
				double theta = (a[q * n + q] - a[p * n + p]) / (2.0 * apq);
				double t = (theta >= 0.0 ? 1.0 : -1.0) /
				           (fabs(theta) + sqrt(theta * theta + 1.0));
				double c = 1.0 / sqrt(t * t + 1.0), s = t * c;
				for (int k = 0; k < n; k++) {
					double akp = a[k * n + p], akq = a[k * n + q];
					a[k * n + p] = c * akp - s * akq;
					a[k * n + q] = s * akp + c * akq;
				}
				for (int k = 0; k < n; k++) {
					double apk = a[p * n + k], aqk = a[q * n + k];
					a[p * n + k] = c * apk - s * aqk;
					a[q * n + k] = s * apk + c * aqk;
				}
				for (int k = 0; k < n; k++) {
					double vkp = v[k * n + p], vkq = v[k * n + q];
					v[k * n + p] = c * vkp - s * vkq;
					v[k * n + q] = s * vkp + c * vkq;
				}
			}
	}
	for (int i = 0; i < n; i++)
		w[i] = a[i * n + i];
	/* ascending, with their vectors */
	for (int i = 0; i < n; i++) {
		int m = i;
		for (int j = i + 1; j < n; j++)
			if (w[j] < w[m])
				m = j;
		if (m == i)
			continue;
		double t = w[i];
		w[i] = w[m];
		w[m] = t;
		for (int k = 0; k < n; k++) {
			double x = v[k * n + i];
			v[k * n + i] = v[k * n + m];
			v[k * n + m] = x;
		}
	}
}
