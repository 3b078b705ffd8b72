# Invalid scene: a Bingham slide with zero viscosity.
# expect: slides[0].bingham.plastic_viscosity
name: invalid_case
dimension: 2
domain:
  box:
    min: {x: 0, y: 0}
    max: {x: 2.0, y: 1.0}
resolution: {dx: 0.02}
terrain:
  walls:
  - name: tank
    polyline:
      points:
      - {x: 0, y: 1.0}
      - {x: 0, y: 0}
      - {x: 2.0, y: 0}
      - {x: 2.0, y: 1.0}
water:
  regions:
  - box:
      min: {x: 0.8, y: 0}
      max: {x: 2.0, y: 0.4}
slides:
- name: slide
  region:
    polygon:
      vertices:
      - {x: 0.1, y: 0.0}
      - {x: 0.6, y: 0.0}
      - {x: 0.1, y: 0.5}
  bingham: {density: 1800, yield_stress: 50, plastic_viscosity: 0}
gauges:
- {name: g1, x: 1.5}
probes:
- {name: front, kind: PROBE_KIND_SLIDE_FRONT}
run: {end_time: 1.0}
