# Invalid scene: a water-in-slide probe in a scene with no slide.
# expect: probes[0].kind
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
gauges:
- {name: g1, x: 1.5}
probes:
- {name: inside, kind: PROBE_KIND_WATER_IN_SLIDE}
run: {end_time: 1.0}
