/* railwave renderer: the module's table, its one exported symbol. */
#include "module.h"

#include "railwave/version.h"

const render_api *railwave_render_module(void)
{
	static const render_api api = {
	    .abi = RENDER_MODULE_ABI,
	    .sizes = RENDER_API_SIZES,
	    .version = RW_VERSION_STRING,
	    .status_message = render_status_message,
	    .renderer_create = render_renderer_create,
	    .renderer_destroy = render_renderer_destroy,
	    .renderer_gl_info = render_renderer_gl_info,
	    .renderer_draw = render_renderer_draw,
	    .encoder_create = render_encoder_create,
	    .encoder_acquire = render_encoder_acquire,
	    .encoder_submit = render_encoder_submit,
	    .encoder_release = render_encoder_release,
	    .encoder_done = render_encoder_done,
	    .encoder_finish = render_encoder_finish,
	    .encoder_destroy = render_encoder_destroy,
	    .recorder_create = render_recorder_create,
	    .recorder_wants = render_recorder_wants,
	    .recorder_next_time = render_recorder_next_time,
	    .recorder_push = render_recorder_push,
	    .recorder_progress_get = render_recorder_progress_get,
	    .recorder_finish = render_recorder_finish,
	    .plot_write = render_plot_write,
	};
	return &api;
}
