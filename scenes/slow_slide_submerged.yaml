# The paper's "slow" slide: a submerged sand slide of the Rzadkiewicz et al. (1997) type, as
# re-implemented by GeoTaichi (He et al. 2024, §5.5) (case V8; V10 varies ψ).
# Reproduces: a 45° slope rising from x = 2.4 m to the tank end at x = 4.0 m, 1.6 m of still
# water at the toe, and a right-triangular sand slide with 0.9 m legs (x = 3.0–3.9 m) whose
# horizontal top lies 0.1 m below the surface. Sand: mixture density 1950 kg/m³, φ = 10°,
# c = 0, ψ = 0, E = 5 MPa, ν = 0.3, porosity 0.38, d = 6 mm, k = 1e-3 m/s. Expected: a trough
# forms above the sliding mass and a crest runs offshore; snapshots at 0.4 s and 0.8 s.
name: slow_slide_submerged
description: Submerged sand slide on a 45° slope under 1.6 m of water (V8).
dimension: 2
domain:
  box: {min: {x: 0, y: 0}, max: {x: 4.0, y: 2.0}}
resolution:
  dx: 0.01
terrain:
  wall_friction_deg: 20
  walls:
    - name: basin
      polyline:
        points: [{x: 0, y: 2.0}, {x: 0, y: 0}, {x: 2.4, y: 0}, {x: 4.0, y: 1.6}, {x: 4.0, y: 2.0}]
water:
  regions:
    - polygon:
        vertices: [{x: 0, y: 0}, {x: 2.4, y: 0}, {x: 4.0, y: 1.6}, {x: 0, y: 1.6}]
  level: 1.6
slides:
  - name: sand
    region:
      polygon:
        vertices: [{x: 3.0, y: 0.6}, {x: 3.9, y: 1.5}, {x: 3.0, y: 1.5}]
    drucker_prager:
      density: 1950
      youngs_modulus: 5.0e6
      poisson_ratio: 0.3
      friction_deg: 10
      cohesion: 0
      dilatancy_deg: 0
      plastic_potential: PLASTIC_POTENTIAL_ALPHA_PSI
      porosity: 0.38
      permeability: 1.0e-3
      grain_diameter: 0.006
gauges:
  - {name: g_above_slide, x: 3.5}
  - {name: g_3_0, x: 3.0}
  - {name: g_2_5, x: 2.5}
  - {name: g_2_0, x: 2.0}
  - {name: g_1_5, x: 1.5}
  - {name: g_1_0, x: 1.0}
probes:
  - {name: front, kind: PROBE_KIND_SLIDE_FRONT, front_direction: FRONT_DIRECTION_NEGATIVE_X}  # runs down to the left
  - {name: deposit, kind: PROBE_KIND_DEPOSIT_HEIGHT}
  - {name: soil_energy, kind: PROBE_KIND_SOIL_KINETIC_ENERGY}
  - {name: water_in_slide, kind: PROBE_KIND_WATER_IN_SLIDE, sampling_interval: 0.05}  # the target is 0
run:
  end_time: 2.0
  sample_interval: 0.01
  output_interval: 0.4
