# The test suite: physics checks against independent solutions (cmocka) and
# the real program driven from outside (Python, standard library only).
# Grouped as the code is: core/, common/, app/, tui/, render/, python/.
# Test tools are optional, so a headless server builds with libinih alone;
# .ci/install-deps installs them all.
cmocka_dep = dependency('cmocka', required : false)
python = find_program('python3', required : false)
# The Python meson runs with, for the tests that need the standard library
# only: it starts in some 50 ms (a pyenv shim found on PATH takes 500).
meson_python = import('python').find_installation()
# LeakSanitizer: Mesa's OSMesa leaks a little per context (render/lsan-osmesa.supp)
lsan_env = 'LSAN_OPTIONS=print_suppressions=0:suppressions=' + meson.project_source_root() / 'render' / 'lsan-osmesa.supp'
# The program finds the renderer module beside it in the build tree.
if cmocka_dep.found()
  core_tests = {
    'exact steady state' : 'core/test_exact.c',
    'finite elements' : 'core/test_fe.c',
    'track and vehicle inputs' : 'core/test_track.c',
    'irregularities' : 'core/test_irregular.c',
    'coupled vehicle' : 'core/test_coupled.c',
    'banded solvers' : 'core/test_band.c',
    'nonlinear support' : 'core/test_nonlinear_support.c',
    'out of memory at every allocation' : 'core/test_oom.c',
    'iteration statistics' : 'core/test_stats.c',
    'moving window' : 'core/test_window.c',
    'Hermite beam element' : 'core/test_element.c',
    'dense matrices' : 'core/test_dense.c',
    'Newton iteration' : 'core/test_newton.c',
    'polynomial roots and matrix exponential' : 'core/test_poly.c',
    'receptance, resonances and P2' : 'core/test_receptance.c',
    'exact steady state of the track structure' : 'core/test_steady_track.c',
    'Timoshenko rail and Pasternak layer' : 'core/test_timoshenko.c',
  }
  foreach name, src : core_tests
    exe = executable(src.replace('core/', '').replace('.c', ''), src,
      dependencies : [core_private_dep, cmocka_dep])
    test(name, exe, timeout : 300)
  endforeach

  # the track structure against tests/track/reference.py's values (stored
  # in tests/data/track_reference.txt; 'track reference values' checks them)
  test('track structure in the time domain',
    executable('test_structure_fe', 'core/test_structure_fe.c',
      dependencies : [core_private_dep, cmocka_dep]),
    args : [files('data/track_reference.txt')], timeout : 600)

  # the stored hashes of two standard runs: see the test's head
  test('stored determinism hashes',
    executable('test_determinism', 'core/test_determinism.c',
      dependencies : [core_private_dep, cmocka_dep]),
    args : [files('data/determinism.txt')], timeout : 120)

  common_test_exe = executable('test_common', 'common/test_common.c',
    dependencies : [common_dep, cmocka_dep])
  test('files and axis numbers', common_test_exe, timeout : 60)
  test('irregularity options', executable('test_irregularity', 'app/test_irregularity.c', dependencies : [app_cmd_dep, cmocka_dep]), timeout : 60)
  test('run plot thinning', executable('test_run_plot', 'app/test_run_plot.c', dependencies : [app_cmd_dep, cmocka_dep]), timeout : 60)
  test('readers out of memory at every allocation', executable('test_oom_readers', 'app/test_oom_readers.c', dependencies : [app_cmd_dep, cmocka_dep]), timeout : 120)
  # the explorer's model without its screen, where it is built
  scenario_test_src = have_tui ? files('../app/tui/model.c', '../app/tui/model_vehicle.c', '../app/tui/model_history.c') : []
  test('scenario layer', executable('test_scenario', 'app/test_scenario.c', scenario_test_src,
      c_args : ['-DRAILWAVE_TEST_TUI=' + (have_tui ? '1' : '0')],
      dependencies : [app_cmd_dep, cmocka_dep]), timeout : 120)
endif

if python.found()
  # the values test_structure_fe reads are reference.py's (numpy and scipy:
  # skipped without them)
  test('track reference values', have_python ? py : python,
    args : [files('track/reference_values.py'), 'check', files('data/track_reference.txt')],
    timeout : 120)
  test('presets against the paper', python,
    args : [files('app/presets_test.py'), railwave_exe],
    timeout : 300)
  # The command line from outside, one file per subject (the helpers they
  # share: app/cli_common.py); `meson test --suite cli` runs them all.
  cli_tests = {
    'help, options and numbers on the command line' : 'app/cli_general_test.py',
    'profile on the command line' : 'app/cli_profile_test.py',
    'run on the command line' : 'app/cli_run_test.py',
    'sweep on the command line' : 'app/cli_sweep_test.py',
    'presets on the command line' : 'app/cli_presets_test.py',
    'files the commands write' : 'app/cli_output_files_test.py',
    'files the commands read' : 'app/cli_input_files_test.py',
    'vehicle files with masses' : 'app/cli_vehicle_test.py',
    'track structure on the command line' : 'app/cli_track_structure_test.py',
  }
  foreach name, src : cli_tests
    test(name, meson_python,
      args : [files(src), railwave_exe],
      env : [lsan_env],
      suite : 'cli',
      timeout : 300)
  endforeach
  # numpy for the frequency-domain checks (skipped without it)
  test('coupled model on the command line', have_python ? py : python,
    args : [files('app/coupled_test.py'), railwave_exe],
    timeout : 600)
  test('sweep shards, merge and resume', python,
    args : [files('app/shard_test.py'), railwave_exe],
    timeout : 300)
  if have_mpi
    # mpirun from Debian's openmpi-bin; the test skips itself without it
    test('MPI sweeps', python,
      args : [files('app/mpi_test.py'), railwave_exe],
      suite : 'mpi',
      timeout : 600)
  endif
  test('Monte Carlo sweeps', python,
    args : [files('app/montecarlo_test.py'), railwave_exe],
    timeout : 600)
  # the interpreter with numpy when there is one: without it the eigenvalue
  # checks are skipped
  test('modes against independent eigenvalues', have_python ? py : python,
    args : [files('app/modes_test.py'), railwave_exe],
    timeout : 120)
endif

# The man pages and the bash completion (app/dist/) against the help texts.
if python.found()
  if have_man
    # every page of the custom target: railwave.1 and railwave-SUB.1
    test('man page', python,
      args : [files('dist/man_test.py'), railwave_exe, railwave_man],
      depends : railwave_man,
      timeout : 60)
  endif
  if find_program('bash', required : false).found()
    test('bash completion', python,
      args : [files('dist/completion_test.py'), railwave_exe, railwave_completion],
      timeout : 60)
  endif
endif

# Documentation that runs (tests/TESTING.md): every example of the README,
# of the documents beside the code and of the man pages, run as a reader
# would, and the output each shows checked. Not in a sanitizer build: the
# tests of each command run there, and these examples are many commands.
if python.found() and get_option('b_sanitize') == 'none'
  docs_args = [files('dist/docs_test.py'), railwave_exe, meson.project_source_root()]
  docs_depends = [railwave_exe, core_lib.get_shared_lib()]
  if have_python
    docs_args += ['--python', py.full_path()]
    docs_depends += [python_ext, python_init]
  else
    docs_args += ['--without', 'python']
  endif
  foreach feature : [['render', have_render], ['tui', have_tui], ['gif', have_gif],
                     ['video', have_video]]
    if not feature[1]
      docs_args += ['--without', feature[0]]
    endif
  endforeach
  if have_render
    docs_depends += render_module
  endif
  if have_video
    docs_depends += render_video_module
  endif
  docs_args += files('../README.md', '../core/MODEL.md', '../core/NUMERICS.md',
    'PERFORMANCE.md', 'TESTING.md', '../app/dist/BUILDING.md', '../app/python/README.md')
  if have_man
    docs_args += railwave_man
    docs_depends += railwave_man
  endif
  test('documentation examples', python,
    args : docs_args,
    depends : docs_depends,
    timeout : 600)
endif

if python.found()
  test('build features', python,
    args : [files('app/features_test.py'), railwave_exe, have_render ? '1' : '0',
      have_tui ? '1' : '0', have_gif ? '1' : '0', have_video ? '1' : '0'],
    timeout : 120)
endif

# The core's frequency domain and exact steady state of the track structure
# against tests/track/reference.py's independent solutions (numpy, scipy:
# /usr/bin/python3 from Debian's python3-numpy and python3-scipy; the test
# skips without them), through a small program over the core (probe.c).
track_probe_exe = executable('track_probe', 'track/probe.c', dependencies : [core_dep])
if python.found()
  test('track structure against independent solutions', have_python ? py : python,
    args : [files('track/track_test.py'), track_probe_exe],
    timeout : 300)
endif

# Benchmarks print their figures; they assert nothing about speed.
bench_exe = executable('bench', 'core/bench.c', app_presets_src, assets_c,
  include_directories : app_inc,
  dependencies : [core_private_dep, inih_dep])
benchmark('solvers', bench_exe, timeout : 600)
benchmark('frequency domain', executable('bench_receptance', 'core/bench_receptance.c',
  dependencies : [core_dep]), timeout : 120)
bench_startup_exe = executable('bench_startup', 'app/bench_startup.c')
benchmark('start-up', bench_startup_exe, args : [railwave_exe], timeout : 120)
if python.found()
  benchmark('sweep fe', python,
    args : [files('app/bench_sweep.py'), railwave_exe],
    timeout : 600)
  benchmark('Monte Carlo sweeps', python,
    args : [files('app/bench_montecarlo.py'), railwave_exe],
    timeout : 1800)
endif

# The terminal explorer, driven in tmux (skips when tmux is missing).
if have_tui and python.found()
  test('terminal explorer', python,
    args : [files('tui/tui_test.py'), railwave_exe],
    timeout : 120)
  benchmark('explorer frames', python,
    args : [files('tui/bench_tui.py'), railwave_exe],
    timeout : 120)
endif

if have_render
  # The off-screen renderer: frames, APNG and failures checked from the files.
  if python.found()
    test('renderer', python,
      args : [files('render/render_test.py'), railwave_exe],
      depends : render_module,
      timeout : 300)
    test('plots', python,
      args : [files('render/plot_test.py'), railwave_exe],
      depends : render_module,
      timeout : 300)
    test('renderer GIF and MP4', python,
      args : [files('render/formats_test.py'), railwave_exe, have_gif ? '1' : '0',
        have_video ? '1' : '0'],
      depends : have_video ? [render_module, render_video_module] : render_module,
      timeout : 300)
    benchmark('render frames', python,
      args : [files('render/bench_render.py'), railwave_exe],
      depends : render_module,
      timeout : 600)
  endif
  if cmocka_dep.found()
    render_test_exe = executable('test_render', 'render/test_render.c', render_snapshot_src,
      dependencies : [render_dep, cmocka_dep])
    test('renderer library', render_test_exe, timeout : 120, env : [lsan_env])
    # The scene without GL (scene/ and the core only), and the whole
    # renderer with the null backend: both run without OSMesa.
    scene_test_exe = executable('test_scene', 'render/test_scene.c',
      dependencies : [render_scene_dep, cmocka_dep])
    test('renderer scene', scene_test_exe, timeout : 120)
    frame_test_exe = executable('test_frame', 'render/test_frame.c', render_snapshot_src,
      dependencies : [render_null_dep, cmocka_dep])
    test('renderer null backend', frame_test_exe, timeout : 120)
    plot_test_exe = executable('test_plot', 'render/test_plot.c',
      dependencies : [render_null_dep, cmocka_dep])
    test('renderer plots', plot_test_exe, timeout : 60)
  endif
endif

# The Python module against the command line (numpy from Debian's
# python3-numpy; the example's figure with python3-matplotlib).
if have_python
  python_env = ['PYTHONPATH=' + meson.project_build_root() / 'app' / 'python']
  if get_option('b_sanitize') != 'none'
    # the extension needs the sanitizers' runtimes loaded first; the
    # interpreter itself is not checked for leaks
    asan_rt = run_command(cc.cmd_array(), '-print-file-name=libasan.so', check : true).stdout().strip()
    ubsan_rt = run_command(cc.cmd_array(), '-print-file-name=libubsan.so', check : true).stdout().strip()
    python_env += ['LD_PRELOAD=' + asan_rt + ' ' + ubsan_rt, 'ASAN_OPTIONS=detect_leaks=0']
  endif
  test('python module', py,
    args : [files('python/python_test.py'), railwave_exe],
    env : python_env,
    depends : [python_ext, python_init],
    timeout : 300)
endif

# The real program with each allocation refused in turn, through a
# preloaded malloc (test-only, never installed); not in a sanitizer build,
# whose runtime owns malloc.
if python.found() and get_option('b_sanitize') == 'none'
  failmalloc = shared_module('failmalloc', 'app/failmalloc.c', name_prefix : '')
  test('the program out of memory at every allocation', python,
    args : [files('app/oom_program_test.py'), railwave_exe, failmalloc],
    timeout : 600)
endif

# meson install into a DESTDIR, used as a user would (pkg-config, the
# renderer module, Python); not in a sanitizer build, whose library the
# test's C compiler could not link without the sanitizers' flags.
if python.found() and get_option('b_sanitize') == 'none'
  install_deps = [railwave_exe, core_lib.get_shared_lib(), core_lib.get_static_lib()]
  if have_render
    install_deps += render_module
  endif
  if have_video
    install_deps += render_video_module
  endif
  if have_python
    install_deps += [python_ext, python_init]
  endif
  test('install', python,
    args : [files('install/install_test.py'), meson.project_build_root(),
      meson.project_source_root()],
    depends : install_deps,
    is_parallel : false,
    timeout : 300)
endif

# The source tree's layout, from the sources alone: the folder-level include
# graph of core/, app/ and render/ has no cycle (include_graph.py --print
# shows it), and every #include is one its folder's README allows on its
# "May depend on:" line (may_depend.py). See layout/includes.py.
test('folder include graph without a cycle', meson_python,
  args : [files('layout/include_graph.py'), '--root', meson.project_source_root()],
  suite : 'layout',
  timeout : 60)
test('includes that the folder READMEs allow', meson_python,
  args : [files('layout/may_depend.py'), '--root', meson.project_source_root()],
  suite : 'layout',
  timeout : 60)

# The fuzz targets' corpora, replayed (and the targets, with -Dfuzz=enabled).
subdir('fuzz')
