/* run --png thins a long time series to a few points a pixel column
 * (run_plot_thin): the thinned line keeps every bucket's extremes, so a
 * one-sample impact in a million rows is still drawn at its height and its
 * time, and the points stay in time order with the first and last rows. */
#include "commands/run.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define ROWS    1000003L /* not a multiple of the buckets */
#define BUCKETS 2000

/* Rows t, x, w, force of a run at 1 ms: a force of 100 kN with a small
 * ripple, one sample of 250 kN (an impact) and one of 0 (a wheel off the
 * rail) somewhere inside buckets. */
static run_result make(long spike, long dip)
{
	run_result r;
	memset(&r, 0, sizeof r);
	r.cols = 4;
	r.col[0] = (run_column){RUN_COL_TIME, 0, -1};
	r.col[1] = (run_column){RUN_COL_X, 0, -1};
	r.col[2] = (run_column){RUN_COL_W, 0, -1};
	r.col[3] = (run_column){RUN_COL_FORCE, 0, -1};
	r.count = r.cap = ROWS;
	r.rows = malloc(sizeof *r.rows * 4 * (size_t)ROWS);
	assert_non_null(r.rows);
	for (long i = 0; i < ROWS; i++) {
		double *row = &r.rows[4 * i];
		row[0] = 1e-3 * (double)i;
		row[1] = 27.8 * row[0];
		row[2] = 2e-3;
		row[3] = 100e3 + 1e3 * sin(0.01 * (double)i);
	}
	r.rows[4 * spike + 3] = 250e3;
	r.rows[4 * dip + 3] = 0.0;
	return r;
}

static void thinned_line_keeps_the_impact_and_the_ends(void **state)
{
	(void)state;
	const long spike = 123457, dip = 987651;
	run_result r = make(spike, dip);
	double *t = malloc(sizeof *t * 4 * BUCKETS), *y = malloc(sizeof *y * 4 * BUCKETS);
	assert_non_null(t);
	assert_non_null(y);
	int n = run_plot_thin(&r, 3, BUCKETS, t, y);
	assert_true(n >= 2 * BUCKETS && n <= 4 * BUCKETS);
	/* in kN, in time order, from the first row to the last */
	double top = -HUGE_VAL, bottom = HUGE_VAL, t_top = NAN, t_bottom = NAN;
	for (int i = 0; i < n; i++) {
		if (i > 0)
			assert_true(t[i] > t[i - 1]);
		if (y[i] > top) {
			top = y[i];
			t_top = t[i];
		}
		if (y[i] < bottom) {
			bottom = y[i];
			t_bottom = t[i];
		}
	}
	assert_true(t[0] == 0.0 && t[n - 1] == 1e-3 * (double)(ROWS - 1));
	assert_true(fabs(top - 250.0) < 1e-9 && t_top == 1e-3 * (double)spike);
	assert_true(bottom == 0.0 && t_bottom == 1e-3 * (double)dip);
	/* every bucket's own extremes are there too: the ripple's 99 and 101 */
	int near_101 = 0, near_99 = 0;
	for (int i = 0; i < n; i++) {
		near_101 += fabs(y[i] - 101.0) < 1e-3;
		near_99 += fabs(y[i] - 99.0) < 1e-3;
	}
	assert_true(near_101 > 10 && near_99 > 10);
	free(t);
	free(y);
	free(r.rows);
}

/* Fewer rows than buckets: every row, once, unchanged. */
static void a_short_run_is_drawn_row_by_row(void **state)
{
	(void)state;
	run_result r = make(5, 7);
	r.count = 17;
	double t[4 * BUCKETS], y[4 * BUCKETS];
	int n = run_plot_thin(&r, 3, BUCKETS, t, y);
	assert_int_equal(n, 17);
	for (int i = 0; i < n; i++)
		assert_true(fabs(y[i] - r.rows[4 * i + 3] / 1e3) < 1e-9 && t[i] == r.rows[4 * i]);
	free(r.rows);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
	    cmocka_unit_test(thinned_line_keeps_the_impact_and_the_ends),
	    cmocka_unit_test(a_short_run_is_drawn_row_by_row),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
