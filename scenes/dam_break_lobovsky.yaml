# Dam break against a wall, Lobovský et al. (2014, J. Fluids Struct. 48:407), H = 300 mm (case V11).
# Reproduces: a column H = 0.3 m high and 0.6 m long at the left of a tank 1.61 m long and
# 0.6 m high (the 2D set-up of AQUAgpusph's examples/2D/lobovsky_etal_2014); pressure sensors
# on the right wall 3, 15, 30 and 80 mm above the floor (point sensors: the sources give no
# sensor size). Targets (shared/validation/CASES.md): the surge front's mean speed for
# t·sqrt(g/H) > 1 within 5 % of 1.56·sqrt(gH); at 15 mm, where the 2.5–97.5 % band of the
# repeats exists, the plateau (t·sqrt(g/H) = 3.5–5.5) inside the band and the first peak
# inside the band's spread (bench/v11_lobovsky.py; data and provenance in tests/data/LOBOVSKY_2014.md).
# t·sqrt(g/H) = 7.15 is t = 1.25 s.
name: dam_break_lobovsky
description: Dam break H = 0.3 m hitting the far wall; pressure at four wall sensors (V11).
dimension: 2
domain:
  box: {min: {x: 0, y: 0}, max: {x: 1.61, y: 0.6}}
resolution:
  dx: 0.005           # H/dx = 60
terrain:
  walls:
    - name: tank
      polyline:
        points: [{x: 0, y: 0.6}, {x: 0, y: 0}, {x: 1.61, y: 0}, {x: 1.61, y: 0.6}]
water:
  regions:
    - box: {min: {x: 0, y: 0}, max: {x: 0.6, y: 0.3}}
probes:
  - {name: s3mm, kind: PROBE_KIND_PRESSURE, position: {x: 1.61, y: 0.003}}
  - {name: s15mm, kind: PROBE_KIND_PRESSURE, position: {x: 1.61, y: 0.015}}
  - {name: s30mm, kind: PROBE_KIND_PRESSURE, position: {x: 1.61, y: 0.030}}
  - {name: s80mm, kind: PROBE_KIND_PRESSURE, position: {x: 1.61, y: 0.080}}
  - name: front
    kind: PROBE_KIND_SURGE_FRONT
    window: {min: {x: 0, y: 0}, max: {x: 1.61, y: 0.015}}
run:
  end_time: 1.25
  sample_interval: 0.0005
  output_interval: 0.25
