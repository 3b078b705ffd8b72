# The same scene as quick.yaml run for 3 s simulated (601 gauge samples, a checkpoint every
# 0.1 s): long enough to cancel, kill or drain while it runs.
name: long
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
run: {end_time: 3.0, sample_interval: 0.005, checkpoint_interval: 0.1}
