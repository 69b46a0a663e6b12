# What `meson install` adds for users of the program: the man pages and the
# bash completion. The man pages are written from the built program's --help
# texts and the hand-written sources in man/ (mkman.py), so they cannot
# drift from the options; the completion reads them from the program while
# completing.
dist_py = import('python').find_installation()

# One page per subcommand, as git has git-commit(1), and railwave(1) over
# them; mkman.py stops the build when the program's subcommands and these
# differ.
man_pages = ['railwave', 'railwave-profile', 'railwave-run', 'railwave-sweep',
  'railwave-merge', 'railwave-presets', 'railwave-modes', 'railwave-tui',
  'railwave-render']
man_sources = []
man_outputs = []
foreach p : man_pages
  man_sources += files('man' / p + '.md')
  man_outputs += p + '.1'
endforeach

# Generating the man pages runs the program, which a cross build without an
# exe wrapper cannot do: there they are left out rather than faked.
have_man = meson.can_run_host_binaries()
if have_man
  railwave_man = custom_target('man pages',
    input : ['mkman.py'] + man_sources,
    output : man_outputs,
    command : [dist_py, '@INPUT0@',
      '--program', railwave_exe,
      '--module-dir', get_option('prefix') / module_dir,
      '--output-dir', '@OUTDIR@',
      man_sources],
    install : true,
    install_dir : get_option('mandir') / 'man1')
else
  warning('cannot run the built program: the man pages are not generated')
endif

railwave_completion = files('railwave.bash')
install_data(railwave_completion,
  rename : 'railwave',
  install_dir : get_option('datadir') / 'bash-completion' / 'completions')
