# A low heap of dense sand (φ = 40°, faces at 21.8°) on the floor of a tank under 0.6 m of still
# water: it must stay put and make no wave. It starts from the effective geostatic stress (the
# buoyant unit weight) and is held up by the pore pressure, the interface coupling's submerged
# soil (docs/physics.md §1.3, §1.4). Used by tests/validation/coupling_validation_test.cpp.
name: submerged_heap
dimension: 2
domain:
  box: {min: {x: 0, y: 0}, max: {x: 2.0, y: 1.0}}
resolution:
  dx: 0.02
terrain:
  walls:
    - name: tank
      polyline:
        points: [{x: 0, y: 1.0}, {x: 0, y: 0}, {x: 2.0, y: 0}, {x: 2.0, y: 1.0}]
      contact: WALL_CONTACT_COULOMB
      friction_deg: 30
water:
  regions:
    - box: {min: {x: 0, y: 0}, max: {x: 2.0, y: 0.6}}
  level: 0.6
slides:
  - name: heap
    region:
      polygon:
        vertices: [{x: 0.5, y: 0}, {x: 1.5, y: 0}, {x: 1.0, y: 0.2}]
    drucker_prager:
      density: 1950
      youngs_modulus: 5.0e6
      poisson_ratio: 0.3
      friction_deg: 40
      cohesion: 0
      dilatancy_deg: 0
gauges:
  - {name: above_heap, x: 1.0}
  - {name: beside_heap, x: 0.3}
probes:
  - {name: height, kind: PROBE_KIND_DEPOSIT_HEIGHT}
  - {name: front, kind: PROBE_KIND_SLIDE_FRONT}
  - {name: soil_energy, kind: PROBE_KIND_SOIL_KINETIC_ENERGY}
  - {name: energy, kind: PROBE_KIND_ENERGY}
  - {name: water_in_heap, kind: PROBE_KIND_WATER_IN_SLIDE}
run:
  end_time: 1.0
  sample_interval: 0.01
  output_interval: 0
