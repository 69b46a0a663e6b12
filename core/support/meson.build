# railwave support: helpers the program and the renderer module share
# (libc and libm only), linked statically into each; not installed and not
# part of librailwave's API.
support_lib = static_library('railwave-support',
  files('afile.c', 'monotonic.c', 'ticks.c'),
  pic : true,
  dependencies : m_dep)
support_dep = declare_dependency(link_with : support_lib,
  include_directories : include_directories('.'),
  dependencies : m_dep)
