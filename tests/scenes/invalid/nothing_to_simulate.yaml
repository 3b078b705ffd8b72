# Invalid scene: no water and no slide.
# expect: water.regions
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
run: {end_time: 1.0}
