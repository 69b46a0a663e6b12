/* railwave app: a directory of frames, the one policy of render --out and
 * the explorer's recordings.
 *
 * A directory that receives frames (frame_00000.png, ...) holds one
 * animation: it is created when missing, and one that holds anything is
 * refused, unless the user forces it (render --force), when the frames of
 * an earlier run and their partial files are removed first. A directory
 * made for frames and left without any is removed again. The callers word
 * the refusals for their options; what the directory is, and what failed
 * with which errno, comes from here.
 */
#ifndef RAILWAVE_APP_FRAMES_DIR_H
#define RAILWAVE_APP_FRAMES_DIR_H

#include <stdbool.h>
#include <stddef.h>

typedef enum frames_dir_state {
	FRAMES_DIR_MISSING,    /* no such file: made when needed */
	FRAMES_DIR_EMPTY,      /* a directory that holds nothing */
	FRAMES_DIR_FULL,       /* a directory that holds something */
	FRAMES_DIR_NOT_DIR,    /* exists and is not a directory */
	FRAMES_DIR_UNREADABLE, /* a directory that cannot be listed (errno) */
	FRAMES_DIR_UNKNOWN,    /* stat failed otherwise than ENOENT (errno) */
} frames_dir_state;

/* What dir is now; errno tells why for UNREADABLE and UNKNOWN. */
frames_dir_state frames_dir_look(const char *dir);
/* Creates dir (mode 0777 less the umask): 0 or the errno. */
int frames_dir_make(const char *dir);
/* Removes the frames of an earlier run from dir and their partial files
 * (".frame_*.png.part-*"): 0, or the errno of the first that could not be
 * removed, its name in failed (cap bytes); -1 with errno when dir cannot
 * be listed. */
int frames_dir_clear(const char *dir, char *failed, size_t cap);
/* Makes the first of prefix-001 .. prefix-MAX that does not exist (mkdir
 * decides, so two processes never share one), its name into out: 0, the
 * errno of a failure other than EEXIST, or EEXIST when all exist. */
int frames_dir_make_numbered(const char *prefix, int max, char *out, size_t cap);
/* The whole frames in dir (frame_[0-9]*.png). */
int frames_dir_count(const char *dir);
/* Removes dir when it holds nothing (made for frames that never came). */
void frames_dir_drop_if_empty(const char *dir);

#endif
