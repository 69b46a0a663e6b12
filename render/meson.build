# The off-screen renderer: OSMesa (Mesa's llvmpipe, no display), FreeType
# with DejaVu, libpng and zlib (found in the top-level meson.build, the
# `render` feature). Built on the core's public headers alone.
#
# What the program gets is railwave-render.so, a module it loads when a
# command renders (module.h), so that commands which only compute do not
# load OSMesa and LLVM.
#
# The GL-free parts are compiled once and linked into two variants that
# differ only in the backend: render_dep (backend/osmesa.c), what the
# program links, and render_null_dep (backend/null.c), the headless one the
# tests link without OSMesa. render_scene_dep is the scene alone (no GL,
# FreeType or libpng), for the tests of the geometry and the cameras.
gl_dep = dependency('gl', required : false)

# api/: what the program sees (render.h, module.h, and snapshot.c, which the
# program compiles itself); the module's parts include it as the rest.
render_inc = include_directories('.', 'api')

# scene/: libc, libm and the core's public header only.
render_scene_src = files(
  'scene/mat.c',
  'scene/camera.c',
  'scene/look.c',
  'scene/colormap.c',
  'scene/mesh.c',
  'scene/track.c',
  'scene/vehicle.c',
  'scene/geometry.c',
)
render_scene_lib = static_library('railwave-render-scene', render_scene_src,
  include_directories : render_inc,
  dependencies : [core_dep, m_dep])
render_scene_dep = declare_dependency(link_with : render_scene_lib,
  include_directories : render_inc,
  dependencies : [core_dep, m_dep])

# image/, frame/ and the box filter both backends share: everything but GL.
render_common_src = files(
  'image/canvas.c',
  'image/text.c',
  'image/chart.c',
  'image/png.c',
  'image/plot.c',
  'frame/overlay.c',
  'frame/renderer.c',
  'frame/encoder.c',
  'frame/recorder.c',
  'backend/resolve.c',
)
# The optional writers (meson features gif and video, top-level meson.build):
# their sources and libraries only when found, and a macro the encoder
# (frame/encoder.c) and the tests read to know what this build can write.
render_format_args = []
render_format_deps = []
if have_gif
  render_common_src += files('image/gif.c')
  render_format_deps += [gif_dep, imagequant_dep]
  render_format_args += '-DRENDER_HAVE_GIF=1'
endif
if have_video
  # the video writer is a module of its own (render.h), loaded with dlopen
  render_format_deps += dependency('dl')
  render_format_args += '-DRENDER_HAVE_VIDEO=1'
endif

# the snapshot is taken in the program (and in the tests), never in the module
render_snapshot_src = files('api/snapshot.c')

render_common_deps = [core_dep, common_dep, png_dep, freetype_dep, zlib_dep, threads_dep, m_dep]
render_common_deps += render_format_deps
render_common_lib = static_library('railwave-render-common', render_common_src,
  include_directories : render_inc,
  c_args : render_format_args,
  dependencies : render_common_deps)
render_common_objs = [render_scene_lib.extract_all_objects(recursive : false),
  render_common_lib.extract_all_objects(recursive : false)]

render_lib = static_library('railwave-render', 'backend/osmesa.c',
  objects : render_common_objs,
  include_directories : render_inc,
  dependencies : render_common_deps + [osmesa_dep, gl_dep])
render_dep = declare_dependency(link_with : render_lib,
  include_directories : render_inc,
  dependencies : render_common_deps + [osmesa_dep, gl_dep])

render_null_lib = static_library('railwave-render-null', 'backend/null.c',
  objects : render_common_objs,
  include_directories : render_inc,
  dependencies : render_common_deps)
render_null_dep = declare_dependency(link_with : render_null_lib,
  include_directories : render_inc,
  dependencies : render_common_deps)

# The module: the OSMesa variant behind its table, with only that symbol
# exported; found beside the program or in module_dir (app/cli/renderer.c).
render_module = shared_module('railwave-render', 'module.c',
  name_prefix : '',
  link_whole : render_lib,
  link_args : ['-Wl,--version-script=' + meson.current_source_dir() / 'module.map'],
  link_depends : 'module.map',
  include_directories : render_inc,
  dependencies : render_common_deps + [osmesa_dep, gl_dep],
  install : true,
  install_dir : module_dir)

# The video writer, a module beside the renderer's that the encoder loads
# for --mp4 only: libavcodec and libavformat load some 120 libraries.
if have_video
  render_video_module = shared_module('railwave-video', 'image/video.c',
    name_prefix : '',
    link_args : ['-Wl,--version-script=' + meson.current_source_dir() / 'video.map'],
    link_depends : 'video.map',
    include_directories : render_inc,
    dependencies : [core_dep.partial_dependency(includes : true, compile_args : true),
      common_dep, m_dep] + video_deps,
    install : true,
    install_dir : module_dir)
endif
