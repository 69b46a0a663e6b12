/* railwave app: finding and loading the renderer module. */
#define _GNU_SOURCE /* dladdr */
#include "cli/render_loader.h"

#include "app_config.h"
#include "railwave/railwave.h"

#include <dlfcn.h>
#include <limits.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define CANDIDATES 5

#if RAILWAVE_HAVE_RENDER
/* The directory of the file this loader is in: the program, or the Python
 * module that links the commands; "" when unknown. */
static void loader_dir(char *dir, size_t cap)
{
	Dl_info info;
	char real[PATH_MAX];
	dir[0] = '\0';
	if (!dladdr((void *)(uintptr_t)render_loader_open, &info) || !info.dli_fname)
		return;
	/* The program itself is named as it was started: a bare name when
	 * found through PATH, which realpath would look for here. The kernel
	 * knows where it is. */
	if (!strchr(info.dli_fname, '/')) {
		ssize_t n = readlink("/proc/self/exe", real, sizeof real - 1);
		if (n <= 0)
			return;
		real[n] = '\0';
	} else if (!realpath(info.dli_fname, real)) {
		return;
	}
	char *slash = strrchr(real, '/');
	if (slash)
		snprintf(dir, cap, "%.*s", (int)(slash - real), real);
}

/* Loads path and checks its table; NULL with d filled when it is there but
 * unusable. *absent is set when there is no such file. */
static const render_api *load(const char *what, const char *path, bool *absent, diag *d)
{
	*absent = access(path, F_OK) != 0;
	if (*absent)
		return NULL;
	/* a bare name would make dlopen search the library path, not here */
	char local[PATH_MAX + 2];
	if (!strchr(path, '/') && snprintf(local, sizeof local, "./%s", path) < (int)sizeof local)
		path = local;
	void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
	if (!h) {
		const char *why = dlerror();
		diag_fail(d, "%s: cannot load the renderer module: %s", what,
		          why ? why : "unknown reason");
		return NULL;
	}
	render_module_fn fn;
	*(void **)&fn = dlsym(h, RENDER_MODULE_SYMBOL);
	const render_api *api = fn ? fn() : NULL;
	static const size_t sizes[8] = RENDER_API_SIZES;
	if (!api || api->abi != RENDER_MODULE_ABI || memcmp(api->sizes, sizes, sizeof sizes) != 0 ||
	    !api->version || strcmp(api->version, rw_version()) != 0) {
		diag_fail(d,
		          "%s: '%s' is not a renderer module of this railwave %s (built from other "
		          "sources; rebuild and reinstall both)",
		          what, path, rw_version());
		dlclose(h);
		return NULL;
	}
	return api;
}

#endif

const render_api *render_loader_open(const char *what, diag *d)
{
#if !RAILWAVE_HAVE_RENDER
	diag_fail(d,
	          "%s: this railwave was built without the renderer (it needs OSMesa, libpng "
	          "and FreeType: meson setup -Drender=enabled)",
	          what);
	return NULL;
#else
	bool absent;
	const char *env = getenv("RAILWAVE_RENDER_MODULE");
	if (env && env[0]) {
		const render_api *api = load(what, env, &absent, d);
		if (absent)
			diag_fail(d, "%s: RAILWAVE_RENDER_MODULE '%s': no such file", what, env);
		return api;
	}
	char dir[PATH_MAX], paths[CANDIDATES][PATH_MAX + 64];
	loader_dir(dir, sizeof dir);
	int n = 0;
	if (dir[0]) {
		snprintf(paths[n++], sizeof paths[0], "%s/%s", dir, RENDER_MODULE_FILE);
		/* the build tree: build/app/railwave, build/app/python/railwave/ */
		snprintf(paths[n++], sizeof paths[0], "%s/../render/%s", dir, RENDER_MODULE_FILE);
		snprintf(paths[n++], sizeof paths[0], "%s/../../../render/%s", dir,
		         RENDER_MODULE_FILE);
		/* an installed program, also under another prefix than configured */
		snprintf(paths[n++], sizeof paths[0], "%s/%s/%s", dir, RAILWAVE_MODULE_FROM_BIN,
		         RENDER_MODULE_FILE);
	}
	snprintf(paths[n++], sizeof paths[0], "%s/%s", RAILWAVE_MODULE_DIR, RENDER_MODULE_FILE);
	for (int i = 0; i < n; i++) {
		const render_api *api = load(what, paths[i], &absent, d);
		if (api || !absent)
			return api;
	}
	char looked[DIAG_CAP / 2] = "";
	size_t len = 0;
	for (int i = 0; i < n; i++) {
		int w =
		    snprintf(looked + len, sizeof looked - len, "%s%s", i ? ", " : "", paths[i]);
		if (w < 0 || (size_t)w >= sizeof looked - len)
			break; /* the message says enough without the rest */
		len += (size_t)w;
	}
	diag_fail(d,
	          "%s: the renderer module %s is missing (looked for %s; reinstall railwave "
	          "or set RAILWAVE_RENDER_MODULE)",
	          what, RENDER_MODULE_FILE, looked);
	return NULL;
#endif
}
