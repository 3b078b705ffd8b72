# Throughput reference case (issue 3): 2D dam break, a water column 1 m wide and 2 m high in
# a tank 4 m long, dx = 0.01 m, to t = 1.5 s; run with 2 threads. The same case is the
# yardstick for a peer code's CPU build (about 2.4 M particle-steps/s on this machine kind).
name: dam_break_reference
description: Throughput reference, 1 m x 2 m column in a 4 m tank, dx = 0.01 m.
dimension: 2
domain:
  box: {min: {x: 0, y: 0}, max: {x: 4.0, y: 2.5}}
resolution:
  dx: 0.01
terrain:
  walls:
    - name: tank
      polyline:
        points: [{x: 0, y: 2.5}, {x: 0, y: 0}, {x: 4.0, y: 0}, {x: 4.0, y: 2.5}]
water:
  regions:
    - box: {min: {x: 0, y: 0}, max: {x: 1.0, y: 2.0}}
probes:
  - name: front
    kind: PROBE_KIND_SURGE_FRONT
    window: {min: {x: 0, y: 0}, max: {x: 4.0, y: 0.05}}
run:
  end_time: 1.5
  sample_interval: 0.01
