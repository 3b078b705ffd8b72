# V6 at CI resolution: a solitary wave A/h = 0.2 on h = 0.2 m (h/dx = 10) travelling 10h past
# gauges at x = 2, 3, 4, 4.5, 5 m; a sponge absorbs it at the end of the 7 m channel.
name: solitary_coarse
dimension: 2
domain:
  box: {min: {x: 0, y: 0}, max: {x: 7.0, y: 0.5}}
resolution: {dx: 0.02}
terrain:
  walls:
    - polyline: {points: [{x: 0, y: 0.5}, {x: 0, y: 0}, {x: 7.0, y: 0}, {x: 7.0, y: 0.5}]}
water:
  regions: [{box: {min: {x: 0, y: 0}, max: {x: 7.0, y: 0.2}}}]
  level: 0.2
  solitary_wave: {amplitude: 0.04, crest_x: 2.0}
  viscosity: {model: VISCOSITY_MODEL_ARTIFICIAL, alpha: 0.01}
  damping_zones: [{x_start: 6.0, x_end: 7.0}]
gauges:
  - {name: g1, x: 2.0}
  - {name: g2, x: 3.0}
  - {name: g3, x: 4.0}
  - {name: g4, x: 4.5}
  - {name: g5, x: 5.0}
# Wendland C2 as in scenes/solitary_wave.yaml (the cubic spline pairs under the crest).
numerics: {kernel: KERNEL_WENDLAND_C2}
run: {end_time: 2.2, sample_interval: 0.005}
