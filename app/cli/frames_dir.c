/* railwave app: a directory of frames. */
#include "cli/frames_dir.h"

#include <dirent.h>
#include <errno.h>
#include <fnmatch.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static bool frames_dir_is_entry(const char *name)
{
	return strcmp(name, ".") != 0 && strcmp(name, "..") != 0;
}

frames_dir_state frames_dir_look(const char *dir)
{
	struct stat st;
	if (stat(dir, &st) != 0)
		return errno == ENOENT ? FRAMES_DIR_MISSING : FRAMES_DIR_UNKNOWN;
	if (!S_ISDIR(st.st_mode))
		return FRAMES_DIR_NOT_DIR;
	DIR *dh = opendir(dir);
	if (!dh)
		return FRAMES_DIR_UNREADABLE;
	bool full = false;
	for (struct dirent *e; !full && (e = readdir(dh)) != NULL;)
		full = frames_dir_is_entry(e->d_name);
	closedir(dh);
	return full ? FRAMES_DIR_FULL : FRAMES_DIR_EMPTY;
}

int frames_dir_make(const char *dir) { return mkdir(dir, 0777) == 0 ? 0 : errno; }

int frames_dir_clear(const char *dir, char *failed, size_t cap)
{
	DIR *dh = opendir(dir);
	if (!dh)
		return -1;
	int rc = 0;
	for (struct dirent *e; rc == 0 && (e = readdir(dh)) != NULL;) {
		if (fnmatch("frame_[0-9]*.png", e->d_name, 0) != 0 &&
		    fnmatch(".frame_[0-9]*.png.part-*", e->d_name, 0) != 0)
			continue;
		char path[4400];
		snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
		if (unlink(path) != 0 && errno != ENOENT) {
			rc = errno;
			snprintf(failed, cap, "%s", e->d_name);
		}
	}
	closedir(dh);
	return rc;
}

int frames_dir_make_numbered(const char *prefix, int max, char *out, size_t cap)
{
	for (int i = 1; i <= max; i++) {
		snprintf(out, cap, "%s-%03d", prefix, i);
		int e = frames_dir_make(out);
		if (e != EEXIST)
			return e;
	}
	return EEXIST;
}

int frames_dir_count(const char *dir)
{
	DIR *dh = opendir(dir);
	if (!dh)
		return 0;
	int n = 0;
	for (struct dirent *e; (e = readdir(dh)) != NULL;)
		n += fnmatch("frame_[0-9]*.png", e->d_name, 0) == 0;
	closedir(dh);
	return n;
}

void frames_dir_drop_if_empty(const char *dir)
{
	rmdir(dir); /* fails, harmlessly, if anything is in it */
}
