# A foreign object attached under the floor pan: a small box-like package strapped between the
# exhaust pipe and a cross member, the thing an inspector must find. World frame: metres, z up,
# ground at z = 0, the car's length along +x. Format: docs/simulator.md.
scene: foreign-object
scanner:
  columns: 512
  bins: 256
  field_of_view_deg: 90
  baseline: 0.2
  range_near: 0.1
  range_far: 0.6
  profile_rate: 500
noise:
  range_sigma: 0.0005
  dropout: 0.002
  grazing_limit_deg: 80
trajectory:
  speed: 0.5
  sensor_height: 0.1
  start: [0.0, 0.0]
  length: 2.0
  passes:
    - {lateral_offset: 0.0, heading_deg: 0}
    - {lateral_offset: 0.25, heading_deg: 0}
  bumps:
    - {at: 0.5, length: 0.1, height: -0.01, pitch_deg: -1.0, roll_deg: 1.5}
parts:
  - id: 1
    name: floor_pan
    plane: {center: [1.0, 0.0, 0.45], normal: [0, 0, -1], axis: [1, 0, 0], size: [2.4, 1.6]}
  - id: 2
    name: exhaust_pipe
    superquadric:
      size: [0.025, 0.025, 0.9]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [1.0, 0.22, 0.38]
  - id: 3
    name: cross_member
    superquadric:
      size: [0.03, 0.04, 0.7]
      epsilon1: 0.2
      epsilon2: 0.3
      rotation_deg: [90, 90, 0]
      translation: [1.5, 0.0, 0.415]
  - id: 4
    name: foreign_object
    superquadric:
      size: [0.045, 0.07, 0.1]
      epsilon1: 0.3
      epsilon2: 0.4
      rotation_deg: [15, 90, 0]
      translation: [1.15, -0.05, 0.403]
