# Granular column collapse, the Bui et al. (2008) aluminium-bar test as set up in SPHinXsys
# (tests/2d_examples/test_2d_column_collapse) (cases V4; V5 sweeps the aspect ratio a).
# Reproduces: a column 0.2 m wide and 0.1 m high (a = H0/L0 = 0.5) of cohesionless
# Drucker–Prager soil (ρ = 2040 kg/m³, E = 5.84 MPa, ν = 0.3, φ = 21.9°, c = 0, ψ = 0)
# collapsing in a 0.5 m × 0.15 m tank. Targets (Lube et al. 2005): run-out
# (L∞ − L0)/L0 = 1.2a, so L∞ = 0.32 m within 15 %; the top plateau stays at H0 = 0.1 m within 5 %.
name: column_collapse_bui2008
description: Dry granular column collapse, a = 0.5, Bui et al. (2008) set-up (V4).
dimension: 2
domain:
  box: {min: {x: 0, y: 0}, max: {x: 0.5, y: 0.15}}
resolution:
  dx: 0.002
terrain:
  walls:
    - name: tank
      polyline:
        points: [{x: 0, y: 0.15}, {x: 0, y: 0}, {x: 0.5, y: 0}, {x: 0.5, y: 0.15}]
      contact: WALL_CONTACT_NO_SLIP
slides:
  - name: column
    region:
      box: {min: {x: 0, y: 0}, max: {x: 0.2, y: 0.1}}
    drucker_prager:
      density: 2040
      youngs_modulus: 5.84e6
      poisson_ratio: 0.3
      friction_deg: 21.9
      cohesion: 0
      dilatancy_deg: 0
      initial_stress: INITIAL_STRESS_GEOSTATIC_K0
probes:
  - name: runout
    kind: PROBE_KIND_SLIDE_FRONT
  # The deposit's edge at 5 % of H0: the outermost particles run out as a chain one particle
  # thick that grows longer as dx shrinks, where this edge converges (docs/notes/v4_column_runout.md).
  - name: deposit_edge
    kind: PROBE_KIND_SLIDE_FRONT
    min_thickness: 0.005
  - name: height
    kind: PROBE_KIND_DEPOSIT_HEIGHT
  - {name: soil_energy, kind: PROBE_KIND_SOIL_KINETIC_ENERGY}
  - {name: energy, kind: PROBE_KIND_ENERGY}
run:
  end_time: 1.0
  sample_interval: 0.005
  output_interval: 0.1
