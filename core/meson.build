# librailwave: the physics, on libc and libm only. Public headers in
# include/railwave/ (installed), private code in src/<layer>/ (see README.md).
core_src = files(
  'src/model/status.c',
  'src/model/alloc.c',
  'src/model/rail.c',
  'src/model/track.c',
  'src/model/loads.c',
  'src/model/random.c',
  'src/model/layers.c',
  'src/vehicle/def.c',
  'src/vehicle/multibody.c',
  'src/vehicle/statics.c',
  'src/excite/irregular.c',
  'src/numeric/band.c',
  'src/numeric/twisted.c',
  'src/numeric/dense.c',
  'src/numeric/newton.c',
  'src/numeric/anderson.c',
  'src/numeric/element.c',
  'src/numeric/poly.c',
  'src/numeric/cdense.c',
  'src/numeric/golden.c',
  'src/freq/local.c',
  'src/freq/dispersion.c',
  'src/freq/receptance.c',
  'src/freq/resonance.c',
  'src/beam/structure.c',
  'src/beam/euler_bernoulli.c',
  'src/beam/timoshenko.c',
  'src/beam/pasternak.c',
  'src/beam/seats.c',
  'src/beam/winkler.c',
  'src/beam/window.c',
  'src/beam/support_law.c',
  'src/solve/metrics.c',
  'src/solve/steady.c',
  'src/solve/steady_track.c',
  'src/solve/rail_state.c',
  'src/solve/rail_support.c',
  'src/solve/constant_loads.c',
  'src/solve/coupled_vehicle.c',
  'src/solve/coupled_vehicle_step.c',
  'src/solve/coupled_vehicle_statics.c',
  'src/solve/fe.c',
  'src/solve/settle.c',
  'src/solve/fe_access.c',
)

subdir('include/railwave') # version.h
core_public_inc = include_directories('include')
core_private_inc = include_directories('src')

core_headers = files(
  'include/railwave/railwave.h',
  'include/railwave/status.h',
  'include/railwave/alloc.h',
  'include/railwave/track.h',
  'include/railwave/loads.h',
  'include/railwave/vehicle.h',
  'include/railwave/irregular.h',
  'include/railwave/field.h',
  'include/railwave/steady.h',
  'include/railwave/receptance.h',
  'include/railwave/fe.h',
  'include/railwave/units.h',
  'include/railwave/limits.h',
  'include/railwave/random.h',
)
install_headers(core_headers, version_h, subdir : 'railwave')

# Shared and static from the same objects. Only the RW_API functions are
# exported from the shared library; the static one also serves the core's
# own tests and benchmarks, which reach the private layers. The core is
# the numerical hot path: optimise it even in debug builds.
core_lib = both_libraries('railwave', core_src,
  c_args : ['-O3', '-DRW_BUILDING_LIBRARY'],
  gnu_symbol_visibility : 'hidden',
  include_directories : [core_public_inc, core_private_inc],
  dependencies : m_dep,
  version : meson.project_version(),
  soversion : version_parts[0],
  install : true)

# What the program, the renderer module and the Python module link: the
# static library. A command then starts without loading librailwave.so (each
# shared library costs some 0.3 ms of start-up here); the renderer module
# carries its own copy, hidden, checked against the program's by its ABI
# version and structure sizes (render/module.h).
core_dep = declare_dependency(link_with : core_lib.get_static_lib(),
  include_directories : core_public_inc,
  dependencies : m_dep)
# The core's own tests and benchmarks: static, with the private headers.
core_private_dep = declare_dependency(link_with : core_lib.get_static_lib(),
  include_directories : [core_public_inc, core_private_inc],
  dependencies : m_dep)

pkg = import('pkgconfig')
pkg.generate(core_lib,
  name : 'railwave',
  description : 'rail deflection under moving multi-axle vehicles: exact steady state and time-domain finite elements',
  url : 'https://example.invalid/railwave',
  libraries_private : m_dep)
subdir('common')
