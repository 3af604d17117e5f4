// The extension photogonio._core: the library's SampleTable, models, fitting, geometry, colour
// and jobs (docs/python.md). The package photogonio (python/photogonio/__init__.py) re-exports it.
#include "bindings.h"
#include "photogonio/core/version.h"

PYBIND11_MODULE(_core, m) {
  using namespace photogonio::python;
  m.doc() =
      "photogonio: image-based BRDF measurement of flexible samples on a cylinder (the C++ library's "
      "Python interface; docs/python.md).";
  m.attr("__version__") = photogonio::kVersion;
  bind_errors(m);
  bind_table(m);
  bind_models(m);
  bind_geometry(m);
  bind_colour(m);
  bind_fit(m);
  bind_jobs(m);
}
