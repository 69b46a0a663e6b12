/* The status messages, from the one list in railwave/status.h, and the
 * library's version. */
#include "railwave/railwave.h"

#include "model/check.h"

#include <stdarg.h>
#include <stdio.h>

static const char *const messages[RW_STATUS_COUNT] = {
#define RW_STATUS_MESSAGE_(code, kind, message) [code] = message,
    RW_STATUS_LIST(RW_STATUS_MESSAGE_)
#undef RW_STATUS_MESSAGE_
};

const char *rw_status_message(rw_status status)
{
	if ((int)status < 0 || status >= RW_STATUS_COUNT)
		return "unknown status";
	return messages[status];
}

static const bool is_input[RW_STATUS_COUNT] = {
#define RW_STATUS_KIND_(code, kind, message) [code] = kind == RW_INPUT,
    RW_STATUS_LIST(RW_STATUS_KIND_)
#undef RW_STATUS_KIND_
};

bool rw_status_is_input(rw_status status)
{
	return (int)status >= 0 && status < RW_STATUS_COUNT && is_input[status];
}

/* The last refusal of this thread: which status, and why. */
static _Thread_local rw_status why_status = RW_OK;
static _Thread_local char why_text[256];
static _Thread_local char why_line[RW_STATUS_WHY_CAP];

rw_status rw_range(const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(why_text, sizeof why_text, fmt, ap);
	va_end(ap);
	why_status = RW_ERR_RANGE;
	return RW_ERR_RANGE;
}

rw_status rw_need_positive(double v, const char *name)
{
	return rw_positive(v) ? RW_OK : rw_range("%s %g: must be positive and finite", name, v);
}

rw_status rw_need_nonnegative(double v, const char *name)
{
	return rw_nonnegative(v) ? RW_OK
	                         : rw_range("%s %g: must be zero or positive and finite", name, v);
}

rw_status rw_need_finite(double v, const char *name)
{
	return isfinite(v) ? RW_OK : rw_range("%s %g: must be finite", name, v);
}

const char *rw_status_why(rw_status status)
{
	if (status != why_status || status == RW_OK)
		return rw_status_message(status);
	snprintf(why_line, sizeof why_line, "%s: %s", rw_status_message(status), why_text);
	return why_line;
}

const char *rw_version(void) { return RW_VERSION_STRING; }
