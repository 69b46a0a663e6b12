/* railwave explorer: the braille charts' shared pieces (braille_chart.c),
 * for the views that draw charts (field_view.c, history_view.c,
 * resonance.c): values to dots, the scales, the canvas into cells, axes,
 * titles, labels, and the live Fig. 4. Every chart is drawn over the
 * layout's plot_x, plot_w. */
#ifndef RAILWAVE_APP_TUI_BRAILLE_CHART_H
#define RAILWAVE_APP_TUI_BRAILLE_CHART_H

#include "tui/view.h"

/* Value to dot row (lo at the top when top_is_lo: w positive downward, else
 * at the bottom) and to dot column. */
int tui_map_y(double val, double lo, double hi, int px_h, bool top_is_lo);
int tui_map_x(double val, double lo, double hi, int px_w);
/* A tick step of 1, 2 or 5 x 10^n giving at most n ticks over span. */
double tui_tick_step(double span, int n);
/* Grows s at once to cover [lo, hi]; shrinks it to them once it has been
 * more than twice too wide for 1.5 s of wall time. */
void tui_scale_fit(tui_scale *s, double lo, double hi, double wall);
/* The canvas into its cells at row y0; `track` colours them as the track. */
void tui_blit(const tui_view *v, int y0, bool track);
/* Tick labels in the margin left of the plot: lo..hi (user units) over rows
 * cells from y0. */
void tui_y_axis(const tui_view *v, int y0, int rows, double lo, double hi, bool top_is_lo);
/* Tick labels along row y: lo..hi (times scale, in unit) over the plot. */
void tui_x_axis(const tui_view *v, int y, double lo, double hi, double scale, const char *unit);
/* The title row of a chart. */
void tui_chart_title(const tui_view *v, int y, const char *text);
/* Text over the plot, clipped to it, from plot column col or ending there. */
void tui_plot_label(const tui_view *v, int y, int col, int attr, const char *text);
/* Fig. 4 live in rows y0..y0+rows-1: max deflection against speed, or
 * (force) the coupled runs' largest contact force per speed bin; over 0 to
 * vtop m/s (0: the explorer's speed range). */
void tui_plot_speed(tui_view *v, const tui_model *m, double wall, int y0, int rows, bool force,
                    tui_scale *scale, double vtop);

#endif
