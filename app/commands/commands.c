/* railwave commands: a command's steps, in order. */
#include "commands/commands.h"

#include "railwave/alloc.h"

int command_run(const command_steps *c, const command_env *env, int argc, char **argv, diag *d)
{
	if (c->run)
		return c->run(env, argc, argv, d);
	void *opts = rw_alloc_zero(1, c->opts_size);
	void *result = rw_alloc_zero(1, c->result_size);
	int rc = opts && result ? EXIT_OK : diag_fail(d, "out of memory");
	bool help = false;
	if (!rc)
		rc = c->parse(argc, argv, opts, &help, d);
	if (!rc && help) {
		c->help(stdout);
	} else if (!rc) {
		rc = c->compute(env, opts, result, d);
		if (!rc && c->write)
			rc = c->write(opts, result, d);
		c->free(result);
	}
	rw_free(result);
	rw_free(opts);
	return rc;
}
