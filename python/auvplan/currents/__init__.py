"""Current data from the files users bring, as a field the planners use, on the data's own grid.

``from_dataset(ds_or_path, ...)`` reads an xarray Dataset or any file xarray opens (NetCDF), lazily:
only the window asked for (``bbox``, ``time_range``, ``depth_range``) is read.

- **Variables**: CF ``standard_name`` first (``eastward_sea_water_velocity``, ``sea_water_x_velocity``,
  the ``surface_`` and ``sea_water_surface_x_velocity`` variants, ...), then the usual names
  (Copernicus ``uo``/``vo``, HYCOM ``water_u``/``water_v``, ROMS/CROCO ``u``/``v``, ``u_sur``/``v_sur``,
  ``ubar``/``vbar``, NEMO ``vozocrtx``/``vomecrty``, ``U``/``V``, ...); ``u=``/``v=`` name them.
- **Grids**: 1-D longitude/latitude axes (``degrees_east``, ``degrees_E``, MOM's ``xu_ocean``/``yu_ocean``;
  0..360 longitudes handled), 2-D longitude/latitude coordinates (curvilinear, NEMO ``nav_lon``),
  projected x/y with a CF ``grid_mapping`` (pyproj builds the CRS from its attributes), ROMS and
  CROCO C-grids (averaged to ρ-points under their masks, turned by ``angle``), and plain x/y in metres
  or km. The field keeps the data's own nodes, placed in a :class:`~auvplan.frame.LocalFrame` about
  ``origin`` (lat, lon; default the data's centre): a :class:`CurvilinearCurrentField`, or a
  :class:`GridCurrentField` for regular grids in metres; ``resolution=`` resamples onto a regular grid.
- **Components**: east/north components are turned into the frame's axes at every node;
  grid-relative ones (CF ``*_x_velocity``, ROMS) first turned to east/north by the grid's angle.
- **Land**: NaN, fill and missing values, packed values, ROMS/CROCO ``mask_rho``/``mask_u``/``mask_v``
  and ``wetdry_mask_rho``, CF flag masks (``flag_values``/``flag_meanings``), land/sea binary masks
  and NEMO ``tmask``-style masks. A point is land exactly when its nearest native node is; the
  current near a coast comes from wet nodes only; planners treat land as forbidden.
- **Depth**: depth levels (positive down; heights flipped), ROMS/CROCO s-levels to depths.
- **Time**: seconds since ``time_origin`` (default the first time), in any CF calendar (cftime).
  Past the data's times a leg or mission is an error unless ``out_of_domain="clamp"``.

``from_points(table, ...)`` interpolates a CSV (or array) of scattered points onto a grid.

- **Ensembles**: data with a members dimension (``member``, ``realization``, ECMWF's ``number``, ...;
  ``MEMBER_DIMS``) are read one member at a time (``from_dataset(..., member=k)``; without it such
  data are an error) or all at once, ``ensemble_members(data, ...)``: the robust policy's forecast
  members.
- **Forecast error**: ``perturbed(field, amplitude, correlation_length, displacement=0, seed=0)``, a
  seeded, spatially correlated, divergence-free error added to a ``GridCurrentField`` (and its
  features moved), for studies of a wrong forecast on real data and for ensembles made from one
  forecast.

Needs the ``data`` extra: ``pip install 'auvplan[data]'`` (xarray, dask, pyproj, scipy, netCDF4).
"""

from ._dataset import MEMBER_DIMS, ensemble_members, from_dataset
from ._perturb import perturbed
from ._points import from_points
from ._roms import STANDARD_DEPTHS

__all__ = ["from_dataset", "ensemble_members", "perturbed", "from_points", "MEMBER_DIMS", "STANDARD_DEPTHS"]
