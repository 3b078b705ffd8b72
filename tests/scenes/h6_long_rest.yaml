# Hard case H6 (coarse, for CI): still water 0.1 m deep in a 0.4 m tank left alone for
# 100·sqrt(H/g) = 10.1 s; pressure, speed and position must stay within V1's bounds.
name: h6_long_rest
dimension: 2
domain:
  box: {min: {x: 0, y: 0}, max: {x: 0.4, y: 0.3}}
resolution: {dx: 0.01}
terrain:
  walls:
    - polyline: {points: [{x: 0, y: 0.3}, {x: 0, y: 0}, {x: 0.4, y: 0}, {x: 0.4, y: 0.3}]}
water:
  regions: [{box: {min: {x: 0, y: 0}, max: {x: 0.4, y: 0.1}}}]
probes:
  - {name: p_bottom, kind: PROBE_KIND_PRESSURE, position: {x: 0.2, y: 0.01}}
  - {name: energy, kind: PROBE_KIND_ENERGY}
run: {end_time: 10.1, sample_interval: 0.05}
