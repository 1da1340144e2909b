"""FlumeSPH `gencase`: DualSPHysics case XML to particle lattice (GenCase-compatible).

``gencase CASE.xml [OUTDIR] [--name NAME] [--dp DP] [--vtk]`` reads a DualSPHysics GenCase
XML file unchanged and writes ``OUTDIR/NAME.h5`` (``sphsolver.io.write_case``), the
resolved ``OUTDIR/NAME.xml`` and the summary ``OUTDIR/NAME.json`` (plus ``NAME.vtk`` with
``--vtk`` and ``NAME_<file>_Actual.vtk`` for every ``<shapeout>``).

Modules (numpy only; the XML reader is a lenient one of its own; no Warp):

- :mod:`gencase.xmlread`  lenient XML reader (GenCase's dialect), line numbers kept
- :mod:`gencase.expr`     variables and ``#expressions``
- :mod:`gencase.grid`     the lattice anchored at pointmin, the node canvas, flood fill
- :mod:`gencase.shapes`   which nodes each shape gives (rules found with the probes)
- :mod:`gencase.commands` the ``<commands>`` interpreter: dispatch, mk, draw modes,
  variables, transforms, save/load of the state; the drawing commands by family in
  :mod:`gencase.draw_solids` (boxes, spheres, cylinders, free draw),
  :mod:`gencase.draw_surfaces` (points, lines, polygons, polyhedra, beach, extrude),
  :mod:`gencase.draw_files` (meshes and bathymetry from files), :mod:`gencase.fills`
  (fills and redraws), :mod:`gencase.extrude`, :mod:`gencase.dpctes`; the attribute rules in
  :mod:`gencase.attributes`
- :mod:`gencase.normals`  mDBC's boundary normals (``<initialize><boundnormal_*>``,
  ``<normals>``)
- :mod:`gencase.meshes`   STL (binary/ASCII), through meshio PLY/VTK/VTU surfaces, through
  VTK (imported only then) PolyData .vtp and multiblock .vtm
- :mod:`gencase.build`    the case: constants, hydrostatic density, floating bodies, the
  blocks stored for the solver (``periodic`` from the periodic parameter keys: present =
  on, as DualSPHysics); the particles in GenCase's idp order in :mod:`gencase.gather`;
  initial velocities (``<initials>`` and ``<special><initialize><fluidvelocity>``, which
  DualSPHysics applies at solver start) in :mod:`gencase.initial_state`
- :mod:`gencase.output`   the files, written under temporary names and renamed at the end
- :mod:`gencase.cli`      the command line

Conformance with DualSPHysics GenCase v5.0 is checked by ``tests/gencase`` against the
probes in ``tests/data/conformance`` (see its README for what GenCase does).
"""
