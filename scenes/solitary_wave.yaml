# Solitary wave in a constant-depth channel (case V6).
# Reproduces: a Boussinesq solitary wave η = A sech²(k(x − ct)), k = sqrt(3A/(4h³)),
# c = sqrt(g(h + A)), with A/h = 0.2 on h = 0.5 m still water (h/dx = 25), laid on the water at
# t = 0 with its crest at x = 5 m and travelling 20h = 10 m to the gauges downstream. Targets:
# crest amplitude loss < 5 % and celerity within 3 % of c = 2.43 m/s. A sponge layer absorbs
# the wave at the far end so nothing reflects back into the gauges.
name: solitary_wave
description: Solitary wave A/h = 0.2 on 0.5 m of water travelling 20h (V6).
dimension: 2
domain:
  box: {min: {x: 0, y: 0}, max: {x: 20.0, y: 1.0}}
resolution:
  dx: 0.02
terrain:
  walls:
    - name: channel
      polyline:
        points: [{x: 0, y: 1.0}, {x: 0, y: 0}, {x: 20.0, y: 0}, {x: 20.0, y: 1.0}]
water:
  regions:
    - box: {min: {x: 0, y: 0}, max: {x: 20.0, y: 0.5}}
  level: 0.5
  solitary_wave: {amplitude: 0.1, crest_x: 5.0}
  viscosity: {model: VISCOSITY_MODEL_ARTIFICIAL, alpha: 0.01}
  damping_zones:
    - {x_start: 17.5, x_end: 20.0}
gauges:
  - {name: g1, x: 5.0}
  - {name: g2, x: 7.5}
  - {name: g3, x: 10.0}
  - {name: g4, x: 12.5}
  - {name: g5, x: 15.0}
# Wendland C2 (h = 2 dx): under the cubic spline at h = 1.21 dx the particles pair under the
# crest and the pairing takes the crest's energy (docs/notes/v6_solitary_wave_loss.md).
numerics:
  kernel: KERNEL_WENDLAND_C2
run:
  end_time: 4.5
  sample_interval: 0.005
  output_interval: 0.5
