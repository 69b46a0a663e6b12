/* railwave core: status codes, their messages, and the export marker.
 *
 * The codes and their one-line messages are one list, RW_STATUS_LIST, so
 * the enum and rw_status_message can never drift apart. Recoverable
 * failures return an rw_status; programmer errors assert.
 */
#ifndef RAILWAVE_STATUS_H
#define RAILWAVE_STATUS_H

#include <stdbool.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Marks the functions librailwave exports; everything else is hidden. */
#if defined(RW_BUILDING_LIBRARY) && defined(__GNUC__)
#define RW_API __attribute__((visibility("default")))
#else
#define RW_API
#endif

/* What a failure says about its cause. */
typedef enum rw_status_kind {
	RW_RUNTIME, /* the run failed (or succeeded: RW_OK) */
	RW_INPUT,   /* the inputs were wrong: no run of them can succeed */
} rw_status_kind;

/* X(code, kind, message): every status, whether it means the input was
 * wrong (RW_INPUT: no computation of these inputs can succeed) or the run
 * failed (RW_RUNTIME), and its message. */
#define RW_STATUS_LIST(X)                                                                          \
	X(RW_OK, RW_RUNTIME, "success")                                                            \
	X(RW_ERR_NOMEM, RW_RUNTIME, "out of memory")                                               \
	X(RW_ERR_RANGE, RW_INPUT, "a parameter is outside its physical range")                     \
	X(RW_ERR_UNDAMPED_CRITICAL, RW_INPUT,                                                      \
	  "no steady state without damping at or above the critical speed")                        \
	X(RW_ERR_NONFINITE, RW_RUNTIME, "the solution became non-finite")                          \
	X(RW_ERR_NOT_UNIFORM, RW_INPUT, "the exact solver needs a uniform track")                  \
	X(RW_ERR_TOO_MANY, RW_INPUT, "too many wheels or segments")                                \
	X(RW_ERR_NO_WHEELS, RW_INPUT, "the vehicle has no wheels")                                 \
	X(RW_ERR_TOO_LARGE, RW_INPUT,                                                              \
	  "the finite-element window would be too large for this speed and damping")               \
	X(RW_ERR_NOT_SETTLED, RW_RUNTIME,                                                          \
	  "the time-domain solution did not settle within its step budget")                        \
	X(RW_ERR_COARSE, RW_INPUT,                                                                 \
	  "the element or the time step is too coarse for this track and speed")                   \
	X(RW_ERR_ROOTS, RW_INPUT,                                                                  \
	  "the characteristic roots could not be separated (extreme parameters)")                  \
	X(RW_ERR_NOT_CONVERGED, RW_RUNTIME,                                                        \
	  "a time step's contact forces or nonlinear support did not converge")                    \
	X(RW_ERR_NONLINEAR, RW_INPUT, "the exact solver needs a linear support")                    \
	X(RW_ERR_COUPLED, RW_INPUT,                                                                \
	  "the coupled vehicle's wheel loads follow from its motion and cannot be set")                \
	X(RW_ERR_SETTLE_BUDGET, RW_INPUT,                                                          \
	  "settling would take more time steps than the solver's budget")

typedef enum rw_status {
#define RW_STATUS_ENUM_(code, kind, message) code,
	RW_STATUS_LIST(RW_STATUS_ENUM_)
#undef RW_STATUS_ENUM_
	    RW_STATUS_COUNT
} rw_status;

/* The status's message, one line in English, never NULL ("unknown status"
 * for a value outside the list). */
RW_API const char *rw_status_message(rw_status status);
/* True when the status means the inputs were wrong (RW_INPUT in the list),
 * false for success and for failures of the run. */
RW_API bool rw_status_is_input(rw_status status);
/* The status's message with, for RW_ERR_RANGE, which parameter and what
 * is allowed ("a parameter is outside its physical range: EI -1 N*m^2:
 * must be positive and finite"), when the calling thread's last refusal
 * was this status; else rw_status_message. Thread-local, valid until the
 * thread's next call into the library. */
#define RW_STATUS_WHY_CAP 384
RW_API const char *rw_status_why(rw_status status);

#ifdef __cplusplus
}
#endif
#endif
