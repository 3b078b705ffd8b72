# A rigid square block, 0.2 m across, released from rest in the middle of a still tank 1 m
# deep, clear of the walls: the water's pressure on it is all that holds it against gravity.
# At the water's own density it stays where it is; heavier, it sinks with the acceleration
# (ρ_b − ρ_w) g / (ρ_b + C_a ρ_w) at the start, C_a ≈ 1.19 being the added-mass coefficient
# of a square prism (Newman, Marine Hydrodynamics, 1977, Table 4.2). Checks the water's reaction
# on a freely moving rigid slide (physics/rigid_body_contact.hpp, soil_water_coupling.hpp).
# Used by tests/validation/rigid_slide_validation_test.cpp.
name: rigid_block_buoyancy
dimension: 2
domain:
  box: {min: {x: 0, y: 0}, max: {x: 1.2, y: 1.3}}
resolution:
  dx: 0.01
terrain:
  walls:
    - name: tank
      polyline:
        points: [{x: 0, y: 1.3}, {x: 0, y: 0}, {x: 1.2, y: 0}, {x: 1.2, y: 1.3}]
water:
  regions:
    - box: {min: {x: 0, y: 0}, max: {x: 1.2, y: 1.0}}
  level: 1.0
slides:
  - name: block
    region:
      box: {min: {x: 0.5, y: 0.5}, max: {x: 0.7, y: 0.7}}
    rigid:
      density: 1000
      free_sliding: {}
probes:
  - {name: front, kind: PROBE_KIND_SLIDE_FRONT}
  - {name: deposit, kind: PROBE_KIND_DEPOSIT_HEIGHT}
run:
  end_time: 0.5
  sample_interval: 0.005
  output_interval: 0
