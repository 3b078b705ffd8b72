# Dam break against a wall, Buchner (2002) as re-plotted by Marrone et al. (2011) (case V3).
# Reproduces: the wall pressure p/(ρgH) at sensor P1 against t·sqrt(g/H) for a column
# H = 0.6 m high and 2H = 1.2 m wide at the left of a tank 5.366H = 3.2196 m long; P1 sits on
# the right wall 0.16 m above the floor. Targets: impact at ≈ 2.45, first peak ≈ 0.69 at ≈ 2.77,
# plateau 0.51–0.56 for 3.2–5.3, second peak ≈ 0.88 at ≈ 5.83 (t·sqrt(g/H) = 7 is t = 1.73 s).
# P1 is read over a sensor face 0.09 m long whose top is at the experimental sensor's centre,
# 0.07–0.16 m: Greco (2001), followed by Adami, Hu & Adams (2012, JCP 231:7057), who cite the
# measurement's uncertainties, shift the sensor so; the 0.09 m length is from one version of
# TrixiParticles' validation of this case, whose earlier versions use 9 mm. P1_centre is the
# point at 0.16 m, where the model agrees with De Courcy et al.'s (2024) δ-SPH and both read a
# third less than the measurement (docs/notes/v3_buchner_p1.md).
name: dam_break_buchner
description: Dam break H = 0.6 m hitting the far wall; pressure at sensor P1 (V3).
dimension: 2
domain:
  box: {min: {x: 0, y: 0}, max: {x: 3.2196, y: 1.8}}
resolution:
  dx: 0.01            # H/dx = 60
terrain:
  walls:
    - name: tank
      polyline:
        points: [{x: 0, y: 1.8}, {x: 0, y: 0}, {x: 3.2196, y: 0}, {x: 3.2196, y: 1.8}]
water:
  regions:
    - box: {min: {x: 0, y: 0}, max: {x: 1.2, y: 0.6}}
probes:
  - {name: P1, kind: PROBE_KIND_PRESSURE, position: {x: 3.2196, y: 0.07}, position_end: {x: 3.2196, y: 0.16}}
  - {name: P1_centre, kind: PROBE_KIND_PRESSURE, position: {x: 3.2196, y: 0.16}}
  - name: front
    kind: PROBE_KIND_SURGE_FRONT
    window: {min: {x: 0, y: 0}, max: {x: 3.2196, y: 0.03}}
run:
  end_time: 1.75
  sample_interval: 0.001
  output_interval: 0.25
