# Dam break on a dry floor, Martin & Moyce (1952), Phil. Trans. R. Soc. A 244:312 (case V2).
# Reproduces: the surge front Z = x/a against T = t·sqrt(2g/a) for a water column a = 2¼ in
# = 0.05715 m wide and 2a high (n² = 2) released at t = 0. The tank is 8a long so the front
# does not reach the far wall before T = 3.5 (t = 0.189 s). 2a/dx = 57 (target needs ≥ 50).
# Probe `front`: the largest x of water within 1 cm of the floor.
name: dam_break_martin_moyce
description: Collapse of a water column 2a high, a = 0.05715 m, on a dry floor (V2).
dimension: 2
domain:
  box: {min: {x: 0, y: 0}, max: {x: 0.4572, y: 0.2}}
resolution:
  dx: 0.002
terrain:
  walls:
    - name: tank
      polyline:
        points: [{x: 0, y: 0.2}, {x: 0, y: 0}, {x: 0.4572, y: 0}, {x: 0.4572, y: 0.2}]
water:
  regions:
    - box: {min: {x: 0, y: 0}, max: {x: 0.05715, y: 0.1143}}
probes:
  - name: front
    kind: PROBE_KIND_SURGE_FRONT
    window: {min: {x: 0, y: 0}, max: {x: 0.4572, y: 0.01}}
  - {name: energy, kind: PROBE_KIND_ENERGY}
run:
  end_time: 0.2       # T = 3.7
  sample_interval: 0.002
  output_interval: 0.05
