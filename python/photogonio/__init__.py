"""photogonio: image-based BRDF measurement of flexible samples on a cylinder.

The C++ library's Python interface (docs/python.md):

- SampleTable.read(path) / .write(path): the measured samples, columns as NumPy arrays;
- Model.from_json(dict | path), Model.eval(l, v), models(): the reflectance models;
- fit(table, model, cost=..., optimizer=..., seed=...): a fitted model with its uncertainties
  and metrics (FitResult);
- Setup.read(path), Setup.row_angles(row): the cylinder geometry;
- xyz_to_lab, delta_e_2000, camera_to_xyz: colour;
- extract(manifest), simulate(material, out): the jobs of `photogonio extract` and `simulate`.

Bad input raises InputError (a ValueError) with the library's file/line/field message.
"""

from ._core import (  # noqa: F401
    ColourMatrix,
    ComputeError,
    FitResult,
    InputError,
    Model,
    SampleTable,
    Setup,
    __version__,
    camera_to_xyz,
    delta_e_2000,
    delta_e_76,
    extract,
    fit,
    lab_to_xyz,
    models,
    simulate,
    synthetic_samples,
    white_point,
    xyz_to_lab,
)

__all__ = [
    "ColourMatrix",
    "ComputeError",
    "FitResult",
    "InputError",
    "Model",
    "SampleTable",
    "Setup",
    "camera_to_xyz",
    "delta_e_2000",
    "delta_e_76",
    "extract",
    "fit",
    "lab_to_xyz",
    "models",
    "simulate",
    "synthetic_samples",
    "white_point",
    "xyz_to_lab",
]
