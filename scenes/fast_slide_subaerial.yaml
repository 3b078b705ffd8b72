# The paper's "fast" slide: a subaerial granular slide into a 2D channel of the Fritz (2002) /
# Fritz, Hager & Minor (2004) VAW type (cases V9; H1 at the top of the speed range; V7 sweeps it).
# Reproduces: a 45° ramp meeting a flat channel bottom, h = 0.3 m of still water, and a
# granular slide 0.8 m long and s = 0.15 m thick (bulk density 1620 kg/m³, φ = 43°, c = 0,
# bed friction δ = 24°) launched down the ramp at 4 m/s, as the pneumatic generator did; its
# centroid reaches the still-water level at about 4.8 m/s (F ≈ 2.8, S = 0.5, M ≈ 2.2, inside
# Heller & Hager's validity box). Gauges downstream record η(t); Heller & Hager (2010) predict
# a_M/h = (4/9)·P^(4/5) = 0.244 m. As bundled the slide is impermeable (interface coupling); the
# V7 sweep meets the formula at this Δx with the granulate permeable, as the main job runs it:
# --set numerics.coupling=COUPLING_SEEPAGE, slides[0].drucker_prager.porosity=0.39,
# slides[0].drucker_prager.grain_diameter=0.004 (docs/validation/README.md).
name: fast_slide_subaerial
description: Granular slide down a 45° ramp into 0.3 m of water at about 5 m/s (V9).
dimension: 2
domain:
  box: {min: {x: 0, y: 0}, max: {x: 7.8, y: 2.0}}
resolution:
  dx: 0.01
terrain:
  walls:
    - name: ramp_and_channel
      polyline:
        points: [{x: 0, y: 1.8}, {x: 1.8, y: 0}, {x: 7.8, y: 0}, {x: 7.8, y: 1.0}]
      contact: WALL_CONTACT_COULOMB
      friction_deg: 24
water:
  regions:
    - polygon:
        vertices: [{x: 1.5, y: 0.3}, {x: 1.8, y: 0}, {x: 7.8, y: 0}, {x: 7.8, y: 0.3}]
  level: 0.3
  damping_zones:
    - {x_start: 6.8, x_end: 7.8}
slides:
  - name: granulate
    region:
      polygon:
        vertices: [{x: 0.6, y: 1.2}, {x: 1.16569, y: 0.63431}, {x: 1.27175, y: 0.74038}, {x: 0.70607, y: 1.30607}]
    drucker_prager:
      density: 1620
      youngs_modulus: 5.0e6
      poisson_ratio: 0.3
      friction_deg: 43
      cohesion: 0
      dilatancy_deg: 0
    initial_velocity: {x: 2.82843, y: -2.82843}
gauges:
  - {name: g1, x: 2.5}
  - {name: g2, x: 3.5}
  - {name: g3, x: 4.5}
  - {name: g4, x: 5.5}
probes:
  - {name: front, kind: PROBE_KIND_SLIDE_FRONT}
  - {name: deposit, kind: PROBE_KIND_DEPOSIT_HEIGHT}
  - {name: soil_energy, kind: PROBE_KIND_SOIL_KINETIC_ENERGY}
  - {name: energy, kind: PROBE_KIND_ENERGY}
  - {name: water_in_slide, kind: PROBE_KIND_WATER_IN_SLIDE, sampling_interval: 0.05}  # the target is 0
run:
  end_time: 3.0
  sample_interval: 0.005
  output_interval: 0.25
