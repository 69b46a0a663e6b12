# The railwave program (main.c, the batch commands, the explorer) and the
# static library of everything the batch commands stand on, which the
# Python module links too. The asset INI files are compiled in (see
# config/embed.c), so the presets work from any working directory.
# libinih statically too: one shared library fewer to load at start-up
inih_dep = dependency('inih', static : true)
dl_dep = dependency('dl')

embed_exe = executable('embed-assets', 'config/embed.c', native : true)

asset_files = files(
  '../assets/vehicles/A.ini',
  '../assets/vehicles/C.ini',
  '../assets/vehicles/D.ini',
  '../assets/vehicles/single.ini',
  '../assets/vehicles/quarter.ini',
  '../assets/tracks/default.ini',
  '../assets/tracks/soft.ini',
  '../assets/tracks/transition.ini',
  '../assets/tracks/jointed.ini',
  '../assets/tracks/concrete.ini',
  '../assets/tracks/concrete-timoshenko.ini',
  '../assets/tracks/zhai.ini',
)

assets_c = custom_target('assets_data.c',
  input : asset_files,
  output : 'assets_data.c',
  command : [embed_exe, '@OUTPUT@', '@INPUT@'])

# What the build chose, for the code: which features there are and where
# the renderer module is installed (see cli/render_loader.c).
bindir_up = []
foreach part : get_option('bindir').split('/')
  bindir_up += '..'
endforeach
app_conf = configuration_data()
app_conf.set10('RAILWAVE_HAVE_RENDER', have_render)
app_conf.set10('RAILWAVE_HAVE_TUI', have_tui)
app_conf.set10('RAILWAVE_HAVE_GIF', have_gif)
app_conf.set10('RAILWAVE_HAVE_VIDEO', have_video)
app_conf.set_quoted('RAILWAVE_MODULE_DIR', get_option('prefix') / module_dir)
app_conf.set_quoted('RAILWAVE_MODULE_FROM_BIN', '/'.join(bindir_up) / module_dir)
configure_file(output : 'app_config.h', configuration : app_conf)

# app/ by path ("cli/diag.h"), and the renderer's api/ ("render.h",
# "module.h": plain types, compiled against even without the renderer).
app_inc = include_directories('.', '../render/api')

# The preset and file readers on their own (no command line, no printing):
# for tools that want the vehicles and tracks of assets/, such as the
# benchmarks.
app_presets_src = files(
  'cli/diag.c',
  'cli/numbers.c',
  'config/ini_read.c',
  'config/assets.c',
  'config/vehicle_ini.c',
  'config/track_ini.c',
  'config/track_structure.c',
)

# The batch commands: options, diagnostics, output, scenarios, commands.
app_cmd_src = app_presets_src + files(
  'cli/options.c',
  'cli/output.c',
  'cli/frames_dir.c',
  'cli/signals.c',
  'cli/render_loader.c',
  'config/scenario.c',
  'config/scenario_structure.c',
  'config/scenario_options.c',
  'config/scenario_run.c',
  'config/scenario_file.c',
  'config/irregularity.c',
  'config/rail_profile.c',
  'config/model_options.c',
  'commands/commands.c',
  'commands/report.c',
  'commands/extremes.c',
  'commands/profile.c',
  'commands/run.c',
  'commands/sweep.c',
  'commands/sweep_options.c',
  'commands/sweep_grid.c',
  'commands/sweep_units.c',
  'commands/sweep_csv.c',
  'commands/sweep_plot.c',
  'commands/journal.c',
  'commands/merge.c',
  'commands/presets.c',
  'commands/modes.c',
  'commands/modes_format.c',
  'analysis/resonance.c',
  'commands/render_options.c',
  'commands/render_frames.c',
  # the snapshot of the solver a frame is drawn from, taken in the program
  # so that only plain data crosses into the renderer module
  '../render/api/snapshot.c',
)
app_cmd_deps = [core_dep, common_dep, inih_dep, threads_dep, dl_dep]
app_cmd_lib = static_library('railwave-app', app_cmd_src, assets_c,
  pic : true,
  include_directories : app_inc,
  dependencies : app_cmd_deps)
app_cmd_dep = declare_dependency(link_with : app_cmd_lib,
  include_directories : app_inc,
  dependencies : app_cmd_deps)

# The terminal explorer (tui/) draws with ncursesw; without it `railwave
# tui` says so.
tui_src = []
if have_tui
  tui_src = files(
    'tui/main.c',
    'tui/model.c',
    'tui/model_vehicle.c',
    'tui/model_history.c',
    'tui/keys.c',
    'tui/view.c',
    'tui/panels.c',
    'tui/braille_chart.c',
    'tui/field_view.c',
    'tui/history_view.c',
    'tui/resonance.c',
    'tui/braille_canvas.c',
    'tui/term.c',
    'tui/record.c',
    'tui/ui.c',
  )
endif

# -Dmpi=enabled: sweeps over MPI ranks (commands/sweep_mpi.c), in the
# program only (the Python module and the library never link MPI).
mpi_dep = dependency('mpi', language : 'c', required : get_option('mpi'))
have_mpi = mpi_dep.found()
mpi_src = have_mpi ? files('commands/sweep_mpi.c') : []

railwave_exe = executable('railwave', 'main.c', tui_src, mpi_src,
  include_directories : app_inc,
  c_args : have_mpi ? ['-DRAILWAVE_MPI=1'] : [],
  dependencies : [app_cmd_dep, ncursesw_dep, mpi_dep],
  install : true)

subdir('python')

# After railwave_exe: the man page is written by running the program.
subdir('dist')
