# Invalid scene: keyframe times going backwards.
# expect: slides[0].rigid.prescribed.keyframes[1].t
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
  rigid:
    density: 2500
    prescribed:
      keyframes:
      - t: 0.5
        velocity: {x: 1}
      - t: 0.2
        velocity: {x: 0}
gauges:
- {name: g1, x: 1.5}
probes:
- {name: front, kind: PROBE_KIND_SLIDE_FRONT}
run: {end_time: 1.0}
