# A dry rigid block, 0.3 m by 0.1 m, released from rest on a 30° ramp with a Coulomb bed at
# δ = 20°: a body that translates without rotating slides at a = g (sin 30° − tan 20° cos 30°)
# = 1.813 m/s², and with δ ≥ 30° it stays put. Checks the freely sliding rigid slide's wall
# contact and friction (physics/rigid_body_contact.hpp).
# Used by tests/validation/rigid_slide_validation_test.cpp.
name: rigid_block_incline
dimension: 2
domain:
  box: {min: {x: 0, y: 0}, max: {x: 2.4, y: 1.4}}
resolution:
  dx: 0.01
terrain:
  walls:
    - name: ramp
      polyline:
        points: [{x: 0, y: 1.2}, {x: 2.07846, y: 0}, {x: 2.4, y: 0}]
      contact: WALL_CONTACT_COULOMB
      friction_deg: 20
slides:
  - name: block
    region:
      polygon:
        vertices: [{x: 0.17321, y: 1.1}, {x: 0.43301, y: 0.95}, {x: 0.48301, y: 1.03660}, {x: 0.22321, y: 1.18660}]
    rigid:
      density: 2000
      free_sliding: {}
probes:
  - {name: front, kind: PROBE_KIND_SLIDE_FRONT}
run:
  end_time: 0.8
  sample_interval: 0.01
  output_interval: 0
