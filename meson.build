project('railwave', 'c',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>=1.0.0',
  default_options : [
    'c_std=gnu17',
    'warning_level=3',
    'buildtype=debugoptimized',
    'b_ndebug=if-release',
  ])

cc = meson.get_compiler('c')
add_project_arguments(cc.get_supported_arguments([
    '-Wshadow', '-Wstrict-prototypes', '-Wmissing-prototypes', '-Wconversion',
    '-Wdouble-promotion', '-Wvla', '-Wformat=2', '-Wno-unused-parameter',
    '-fno-math-errno',
  ]), language : 'c')

# Sanitizer build: meson setup -Db_sanitize=address,undefined; a finding stops the test.
if get_option('b_sanitize') != 'none'
  add_project_arguments('-fno-sanitize-recover=all', '-fno-omit-frame-pointer', language : 'c')
  # -fsanitize=undefined leaves out float-cast-overflow (a double out of range
  # cast to an integer, undefined behaviour): every size the program computes
  # in floating point must be checked before it is converted, and this shows
  # one that is not.
  if get_option('b_sanitize').contains('undefined')
    add_project_arguments('-fsanitize=float-cast-overflow', language : 'c')
    add_project_link_arguments('-fsanitize=float-cast-overflow', language : 'c')
  endif
endif

# -Dfuzz=enabled: libFuzzer targets (tests/fuzz/), clang only. Every target
# is then instrumented for the fuzzer's coverage; with the sanitizers on
# (b_sanitize) a finding stops the fuzzer. clang's sanitizers leave their
# symbols to the program, so shared libraries link without --no-undefined
# (b_lundef=false). tests/fuzz/run sets the build up so.
have_fuzz = false
if get_option('fuzz').enabled()
  if cc.get_id() != 'clang' or not cc.has_argument('-fsanitize=fuzzer-no-link')
    error('-Dfuzz=enabled needs clang with libFuzzer: CC=clang meson setup build-fuzz -Dfuzz=enabled -Db_sanitize=address,undefined -Db_lundef=false')
  endif
  if not get_option('b_sanitize').contains('address') or get_option('b_lundef')
    error('-Dfuzz=enabled wants the sanitizers: add -Db_sanitize=address,undefined -Db_lundef=false')
  endif
  have_fuzz = true
  add_project_arguments('-fsanitize=fuzzer-no-link', language : 'c')
endif

fs = import('fs')
m_dep = cc.find_library('m', required : true)
threads_dep = dependency('threads')

# Where the renderer module is installed (also searched next to the program).
module_dir = get_option('libdir') / 'railwave'

subdir('core')   # librailwave, and the support helpers

# The renderer is a module the program loads when it renders (see
# render/meson.build), so a build without it is a build without OSMesa.
render_opt = get_option('render')
osmesa_dep = dependency('osmesa', required : render_opt)
png_dep = dependency('libpng', required : render_opt)
freetype_dep = dependency('freetype2', required : render_opt)
zlib_dep = dependency('zlib', required : render_opt)
have_render = osmesa_dep.found() and png_dep.found() and freetype_dep.found() and zlib_dep.found()
# The renderer's GIF and video writers, each optional on its own (a build
# without one says so when asked for it). giflib has no pkg-config file.
gif_opt = get_option('gif').require(have_render, error_message : 'GIF output needs the renderer')
gif_dep = cc.find_library('gif', has_headers : ['gif_lib.h'], required : gif_opt)
imagequant_dep = dependency('imagequant', required : gif_opt)
have_gif = gif_dep.found() and imagequant_dep.found()
video_opt = get_option('video').require(have_render,
  error_message : 'video output needs the renderer')
video_deps = []
foreach name : ['libavcodec', 'libavformat', 'libavutil', 'libswscale']
  video_deps += dependency(name, required : video_opt)
endforeach
have_video = true
foreach dep : video_deps
  have_video = have_video and dep.found()
endforeach
if have_render
  subdir('render')
endif

ncursesw_dep = dependency('ncursesw', required : get_option('tui'))
have_tui = ncursesw_dep.found()

subdir('app')
subdir('tests')

summary({
  'renderer module' : have_render,
  'GIF (render --gif)' : have_gif,
  'video (render --mp4)' : have_video,
  'terminal explorer' : have_tui,
  'Python module' : have_python,
}, section : 'Features', bool_yn : true)
