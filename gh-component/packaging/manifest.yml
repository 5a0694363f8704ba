# Yak package manifest (https://developer.rhino3d.com/guides/yak/the-package-manifest/).
# package.sh / package.ps1 copy it into the dist folder and run `yak build` there.
# tests/run.sh checks it: version = the workspace version in Cargo.toml, authors = the
# workspace authors, url = the workspace repository, name = GH_AssemblyInfo.Name up to case.
name: springgrid
version: 0.1.0
authors:
  - springgrid developers
description: >
  Regular, fluent triangular and quadrilateral grids on free-form surfaces for
  single-layer grid shells, by the spring net-like method: LSCM parameterization,
  initial grid, spring-mass relaxation, node connection (patterns M1-M4), grid size
  control and the quality indexes q and delta. Components Spring Grid, Relax Grid,
  Flatten, Trim Grid and Grid Quality.
url: "https://github.com/springgrid/springgrid"
keywords:
  - gridshell
  - grid
  - remeshing
  - lscm
  - spring
  - structure
icon: icon.png
