/* railwave renderer: the MP4 writer (H.264 through libavcodec's libx264,
 * muxed by libavformat, RGB to yuv420p by libswscale), built as a module of
 * its own, railwave-video.so, that the encoder loads for a video only.
 *
 * H.264 in yuv420p is what every browser (Debian's Chromium too), player
 * and presentation program decodes; the colour is converted with the
 * BT.709 matrix into limited range and the stream is tagged so, so a
 * player does not shift the colour scale. libavformat writes through our
 * own I/O callbacks into the one writer of whole-or-absent files
 * (common/afile.h): the MP4 muxer seeks back to finish its boxes, which a
 * temporary file allows; a target that cannot seek (a pipe) gets a
 * fragmented MP4, which needs no seeking.
 */
#include "render.h"

#include "afile.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define VIDEO_IO_BUFFER 65536

struct render_video {
	afile file;    /* open from create to finish */
	int write_err; /* the first failed write's errno value */
	char path[4096];
	int width, height, frames, added;
	off_t base; /* where the file starts in the descriptor (a shell's stdout) */
	AVFormatContext *fmt;
	AVCodecContext *codec;
	AVStream *stream;
	AVFrame *frame; /* yuv420p, allocated once */
	AVPacket *pkt;
	struct SwsContext *sws;
	bool header_written, failed;
};

/* libavformat's output: into the temporary file, keeping the first error. */
#if LIBAVFORMAT_VERSION_MAJOR >= 61
static int video_out(void *opaque, const uint8_t *data, int n)
#else
static int video_out(void *opaque, uint8_t *data, int n)
#endif
{
	render_video *v = opaque;
	if (v->write_err)
		return AVERROR(v->write_err);
	int e = n > 0 ? afile_write(&v->file, data, (size_t)n) : 0;
	if (e) {
		v->write_err = e;
		return AVERROR(e);
	}
	return n;
}

/* libavformat counts from the start of what it wrote: a descriptor that
 * was already past some bytes (a shell's stdout) is offset by base. */
static int64_t video_seek(void *opaque, int64_t offset, int whence)
{
	render_video *v = opaque;
	if (whence & AVSEEK_SIZE) {
		struct stat st;
		return fstat(v->file.fd, &st) == 0 ? (int64_t)(st.st_size - v->base)
		                                   : AVERROR(errno);
	}
	whence &= ~AVSEEK_FORCE;
	off_t at = lseek(v->file.fd, (off_t)offset + (whence == SEEK_SET ? v->base : 0), whence);
	return at < 0 ? AVERROR(errno) : (int64_t)(at - v->base);
}

/* Whether the muxer may seek back: the temporary file, or a descriptor of
 * ours on a regular file not opened for appending (where a seek would not
 * move the writes). Else the MP4 is fragmented, which needs no seeking. */
static bool video_seekable(render_video *v)
{
	if (!v->file.through)
		return true;
	int flags = fcntl(v->file.fd, F_GETFL);
	v->base = lseek(v->file.fd, 0, SEEK_CUR);
	return flags >= 0 && !(flags & O_APPEND) && v->base >= 0;
}

static render_status video_fail(render_video *v, char *err, size_t cap, const char *what, int av)
{
	v->failed = true;
	if (v->write_err) {
		snprintf(err, cap, "cannot write '%s': %s", v->path, strerror(v->write_err));
		return RENDER_ERR_IO;
	}
	char why[AV_ERROR_MAX_STRING_SIZE] = "failed";
	if (av < 0)
		av_strerror(av, why, sizeof why);
	snprintf(err, cap, "'%s': %s: %s", v->path, what, why);
	return RENDER_ERR_ENCODE;
}

/* Sends frame (NULL: the end) and writes every packet the encoder gives. */
static int video_encode(render_video *v, AVFrame *frame)
{
	int rc = avcodec_send_frame(v->codec, frame);
	while (rc >= 0) {
		rc = avcodec_receive_packet(v->codec, v->pkt);
		if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF)
			return 0;
		if (rc < 0)
			break;
		/* every frame lasts 1/fps, the last one too (the muxer would
		 * otherwise end the stream where the last frame starts) */
		if (v->pkt->duration == 0)
			v->pkt->duration = 1;
		av_packet_rescale_ts(v->pkt, v->codec->time_base, v->stream->time_base);
		v->pkt->stream_index = v->stream->index;
		rc = av_interleaved_write_frame(v->fmt, v->pkt); /* takes the packet */
	}
	return rc;
}

static render_status video_open(render_video *v, double fps, char *err, size_t cap)
{
	int rc = avformat_alloc_output_context2(&v->fmt, NULL, "mp4", NULL);
	if (rc < 0 || !v->fmt)
		return video_fail(v, err, cap, "the MP4 muxer", rc);
	const AVCodec *h264 = avcodec_find_encoder_by_name("libx264");
	if (!h264)
		return video_fail(v, err, cap, "this libavcodec has no libx264 (H.264) encoder", 0);
	v->stream = avformat_new_stream(v->fmt, NULL);
	v->codec = avcodec_alloc_context3(h264);
	v->frame = av_frame_alloc();
	v->pkt = av_packet_alloc();
	if (!v->stream || !v->codec || !v->frame || !v->pkt)
		return video_fail(v, err, cap, "libavcodec", AVERROR(ENOMEM));
	AVCodecContext *c = v->codec;
	AVRational rate = av_d2q(fps, 100000);
	c->width = v->width;
	c->height = v->height;
	c->pix_fmt = AV_PIX_FMT_YUV420P;
	c->framerate = rate;
	c->time_base = av_inv_q(rate);
	c->sample_aspect_ratio = (AVRational){1, 1};
	c->color_range = AVCOL_RANGE_MPEG;
	c->colorspace = AVCOL_SPC_BT709;
	c->color_primaries = AVCOL_PRI_BT709;
	c->color_trc = AVCOL_TRC_BT709;
	/* a key frame every 2 s: a presenter can jump into the video */
	c->gop_size = (int)fmax(1.0, round(2.0 * fps));
	if (v->fmt->oformat->flags & AVFMT_GLOBALHEADER)
		c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
	AVDictionary *opts = NULL;
	/* crf 18: visually lossless on rendered frames (the colour scale, thin
	 * text); the high profile in 8-bit yuv420p is what every H.264 decoder
	 * of the last fifteen years takes */
	av_dict_set(&opts, "preset", "medium", 0);
	av_dict_set(&opts, "crf", "18", 0);
	av_dict_set(&opts, "profile", "high", 0);
	rc = avcodec_open2(c, h264, &opts);
	av_dict_free(&opts);
	if (rc < 0)
		return video_fail(v, err, cap, "the H.264 encoder", rc);
	rc = avcodec_parameters_from_context(v->stream->codecpar, c);
	if (rc < 0)
		return video_fail(v, err, cap, "the H.264 encoder", rc);
	v->stream->time_base = c->time_base;
	v->stream->avg_frame_rate = rate;

	uint8_t *buf = av_malloc(VIDEO_IO_BUFFER);
	if (!buf)
		return video_fail(v, err, cap, "libavformat", AVERROR(ENOMEM));
	bool seekable = video_seekable(v);
	v->fmt->pb = avio_alloc_context(buf, VIDEO_IO_BUFFER, 1, v, NULL, video_out,
	                                seekable ? video_seek : NULL);
	if (!v->fmt->pb) {
		av_free(buf);
		return video_fail(v, err, cap, "libavformat", AVERROR(ENOMEM));
	}
	v->fmt->pb->seekable = seekable ? AVIO_SEEKABLE_NORMAL : 0;
	v->fmt->flags |= AVFMT_FLAG_CUSTOM_IO;
	AVDictionary *mux = NULL;
	if (!seekable)
		av_dict_set(&mux, "movflags", "frag_keyframe+empty_moov", 0);
	rc = avformat_write_header(v->fmt, &mux);
	av_dict_free(&mux);
	if (rc < 0)
		return video_fail(v, err, cap, "the MP4 header", rc);
	v->header_written = true;

	v->frame->format = AV_PIX_FMT_YUV420P;
	v->frame->width = v->width;
	v->frame->height = v->height;
	v->frame->color_range = AVCOL_RANGE_MPEG;
	v->frame->colorspace = AVCOL_SPC_BT709;
	rc = av_frame_get_buffer(v->frame, 0);
	if (rc < 0)
		return video_fail(v, err, cap, "libavcodec", rc);
	v->sws =
	    sws_getContext(v->width, v->height, AV_PIX_FMT_RGB24, v->width, v->height,
	                   AV_PIX_FMT_YUV420P, SWS_BICUBIC | SWS_ACCURATE_RND, NULL, NULL, NULL);
	if (!v->sws)
		return video_fail(v, err, cap, "libswscale", 0);
	/* full-range RGB in, BT.709 limited range out, as tagged */
	const int *bt709 = sws_getCoefficients(SWS_CS_ITU709);
	sws_setColorspaceDetails(v->sws, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
	return RENDER_OK;
}

render_status render_video_create(render_video **out, const char *path, int width, int height,
                                  int frames, double fps, char *err, size_t cap)
{
	*out = NULL;
	if (frames < 1 || !(fps > 0.0) || width < 2 || height < 2 ||
	    !render_video_size_ok(width, height)) {
		snprintf(err, cap, "internal error: video of %dx%d, %d frames at %g fps", width,
		         height, frames, fps);
		return RENDER_ERR_RANGE;
	}
	render_video *v = calloc(1, sizeof *v);
	if (!v)
		return RENDER_ERR_NOMEM;
	v->file.fd = -1; /* not open yet: destroy must not close descriptor 0 */
	snprintf(v->path, sizeof v->path, "%s", path);
	v->width = width;
	v->height = height;
	v->frames = frames;
	/* libavcodec and x264 would print their notes on our standard error */
	av_log_set_level(AV_LOG_QUIET);
	int e = afile_open(&v->file, path);
	if (e) {
		snprintf(err, cap, "cannot write '%s': %s", path, strerror(e));
		render_video_destroy(v);
		return RENDER_ERR_IO;
	}
	render_status st = video_open(v, fps, err, cap);
	if (st != RENDER_OK) {
		render_video_destroy(v);
		return st;
	}
	*out = v;
	return RENDER_OK;
}

render_status render_video_add(render_video *v, const render_image *img, char *err, size_t cap)
{
	if (v->failed || v->added >= v->frames || img->width != v->width ||
	    img->height != v->height) {
		snprintf(err, cap,
		         "internal error: '%s': a video frame of another size, or too many",
		         v->path);
		return RENDER_ERR_RANGE;
	}
	/* the encoder may still hold the previous picture */
	int rc = av_frame_make_writable(v->frame);
	if (rc < 0)
		return video_fail(v, err, cap, "libavcodec", rc);
	const uint8_t *src[1] = {img->px};
	const int stride[1] = {(int)img->stride};
	sws_scale(v->sws, src, stride, 0, v->height, v->frame->data, v->frame->linesize);
	v->frame->pts = v->added;
	rc = video_encode(v, v->frame);
	if (rc < 0)
		return video_fail(v, err, cap, "encoding a frame", rc);
	v->added++;
	return RENDER_OK;
}

render_status render_video_finish(render_video *v, char *err, size_t cap)
{
	if (v->failed || v->added != v->frames) {
		snprintf(err, cap, "'%s': %d of %d frames were added", v->path, v->added,
		         v->frames);
		return RENDER_ERR_IO;
	}
	int rc = video_encode(v, NULL);
	if (rc < 0)
		return video_fail(v, err, cap, "the last frames", rc);
	rc = av_write_trailer(v->fmt);
	v->header_written = false;
	if (rc >= 0) {
		avio_flush(v->fmt->pb);
		rc = v->fmt->pb->error;
	}
	if (rc < 0 || v->write_err)
		return video_fail(v, err, cap, "the MP4 index", rc);
	int e = afile_commit(&v->file);
	if (e) {
		v->failed = true;
		snprintf(err, cap, "cannot write '%s': %s", v->path, strerror(e));
		return RENDER_ERR_IO;
	}
	return RENDER_OK;
}

const render_video_api *railwave_video_module(void)
{
	static const render_video_api api = {
	    .abi = RENDER_VIDEO_ABI,
	    .size = sizeof(render_video_api),
	    .create = render_video_create,
	    .add = render_video_add,
	    .finish = render_video_finish,
	    .destroy = render_video_destroy,
	};
	return &api;
}

void render_video_destroy(render_video *v)
{
	if (!v)
		return;
	if (v->fmt) {
		if (v->fmt->pb) {
			av_freep(&v->fmt->pb->buffer);
			avio_context_free(&v->fmt->pb);
		}
		avformat_free_context(v->fmt);
	}
	avcodec_free_context(&v->codec);
	av_frame_free(&v->frame);
	av_packet_free(&v->pkt);
	sws_freeContext(v->sws);
	afile_abort(&v->file); /* nothing after a finish */
	free(v);
}
