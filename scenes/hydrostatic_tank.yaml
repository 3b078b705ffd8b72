# Hydrostatic tank at rest (validation case V1; hard case H6 with run.end_time=22.6).
# Reproduces: p(y) = ρ0 g (H − y) in still water H = 0.5 m deep in a closed 1 m tank with
# Adami (2012) dummy-particle walls; after 10·sqrt(H/g) = 2.26 s the pressure error must stay
# below 0.5 % of ρ0 g H and the speed below 1e-3·sqrt(g H). Probe p_bottom sits 2 cm above the
# floor at mid-tank: expected p = 1000 · 9.81 · 0.48 = 4709 Pa.
name: hydrostatic_tank
description: Still water in a closed tank; the pressure must stay hydrostatic (V1, H6).
dimension: 2
domain:
  box: {min: {x: 0, y: 0}, max: {x: 1.0, y: 0.7}}
resolution:
  dx: 0.01            # H/dx = 50
terrain:
  walls:
    - name: tank
      polyline:
        points: [{x: 0, y: 0.7}, {x: 0, y: 0}, {x: 1.0, y: 0}, {x: 1.0, y: 0.7}]
water:
  regions:
    - box: {min: {x: 0, y: 0}, max: {x: 1.0, y: 0.5}}
  density: 1000
probes:
  - {name: p_bottom, kind: PROBE_KIND_PRESSURE, position: {x: 0.5, y: 0.02}}
  - {name: energy, kind: PROBE_KIND_ENERGY}
run:
  end_time: 2.26      # 10·sqrt(H/g)
  sample_interval: 0.01
  output_interval: 0.5
