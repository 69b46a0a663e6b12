# Fuzz targets (README.md "Fuzzing"; tests/fuzz/run runs them). Each
# target is linked twice: with replay.c, a plain main() that feeds it every
# file of its corpus, as a test in every build (gcc too, no libFuzzer), and
# with libFuzzer when -Dfuzz=enabled.
fuzz_targets = ['vehicle', 'track', 'scenario', 'options', 'irregularity', 'merge']
fuzz_common = files('fuzz_file.c')
foreach t : fuzz_targets
  replay_exe = executable('replay_' + t, 'fuzz_' + t + '.c', 'replay.c', fuzz_common,
    dependencies : app_cmd_dep)
  test('fuzz corpus ' + t, replay_exe,
    args : [meson.current_source_dir() / 'corpus' / t],
    suite : 'fuzz',
    timeout : 120)
  if have_fuzz
    executable('fuzz_' + t, 'fuzz_' + t + '.c', fuzz_common,
      dependencies : app_cmd_dep,
      link_args : ['-fsanitize=fuzzer'])
  endif
endforeach
