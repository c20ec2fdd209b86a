# The rear of a car from below: a rear axle beam with its differential, two shock absorbers,
# two tapered trailing arms and a box-like fuel tank in front of the axle, under the floor pan.
# World frame: metres, z up, ground at z = 0, the car's length along +x. Format: docs/simulator.md.
scene: axle-fuel-tank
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
  length: 2.2
  passes:
    - {lateral_offset: 0.0, heading_deg: 0}
    - {lateral_offset: 0.3, heading_deg: 2}
    - {lateral_offset: -0.3, heading_deg: -2}
  bumps:
    - {at: 1.1, length: 0.12, height: 0.012, pitch_deg: 2.0, roll_deg: -1.0}
parts:
  - id: 1
    name: floor_pan
    class: sheet
    plane: {center: [1.1, 0.0, 0.48], normal: [0, 0, -1], axis: [1, 0, 0], size: [2.6, 1.7]}
  - id: 2
    name: fuel_tank
    class: tank
    superquadric:
      size: [0.09, 0.38, 0.26]
      epsilon1: 0.25
      epsilon2: 0.25
      rotation_deg: [0, 90, 0]
      translation: [0.7, 0.0, 0.38]
  - id: 3
    name: axle_beam
    class: axle
    superquadric:
      size: [0.045, 0.045, 0.68]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [1.5, 0.0, 0.3]
  - id: 4
    name: differential
    class: differential
    superquadric:
      size: [0.11, 0.1, 0.1]
      epsilon1: 0.7
      epsilon2: 0.9
      translation: [1.5, 0.05, 0.3]
  - id: 5
    name: left_shock_absorber
    class: suspension
    superquadric:
      size: [0.03, 0.03, 0.08]
      epsilon1: 0.3
      epsilon2: 1.0
      translation: [1.6, 0.55, 0.4]
  - id: 6
    name: right_shock_absorber
    class: suspension
    superquadric:
      size: [0.03, 0.03, 0.08]
      epsilon1: 0.3
      epsilon2: 1.0
      translation: [1.6, -0.55, 0.4]
  - id: 7
    name: left_trailing_arm
    class: suspension
    superquadric:
      size: [0.03, 0.05, 0.3]
      epsilon1: 0.3
      epsilon2: 0.5
      rotation_deg: [0, 90, 0]
      translation: [1.2, 0.62, 0.33]
      taper_x: 0.3
      taper_y: 0.3
  - id: 8
    name: right_trailing_arm
    class: suspension
    superquadric:
      size: [0.03, 0.05, 0.3]
      epsilon1: 0.3
      epsilon2: 0.5
      rotation_deg: [0, 90, 0]
      translation: [1.2, -0.62, 0.33]
      taper_x: 0.3
      taper_y: 0.3
