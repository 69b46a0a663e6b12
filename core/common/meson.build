# railwave common: helpers the program and the renderer module share
# (libc and libm only), linked statically into each; not installed and not
# part of librailwave's API.
common_lib = static_library('railwave-common',
  files('afile.c', 'monotonic.c', 'ticks.c'),
  pic : true,
  dependencies : m_dep)
common_dep = declare_dependency(link_with : common_lib,
  include_directories : include_directories('.'),
  dependencies : m_dep)
