# A sedan's exhaust system seen from below: front pipe, catalytic converter under a heat shield,
# mid pipe, muffler and a bent tail pipe, under a flat floor pan. World frame: metres, z up,
# ground at z = 0, the car's length along +x. Format: docs/simulator.md.
scene: sedan-exhaust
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
  inter_reflections: true
trajectory:
  speed: 0.5
  sensor_height: 0.1
  start: [-0.1, 0.0]
  heading_deg: 0
  length: 3.0
  passes:
    - {lateral_offset: 0.0, heading_deg: 0}
    - {lateral_offset: 0.2, heading_deg: 3}
    - {lateral_offset: -0.15, heading_deg: -2}
  bumps:
    - {at: 0.8, length: 0.15, height: 0.01, pitch_deg: 1.5, roll_deg: 1.0}
    - {at: 2.0, length: 0.2, height: -0.015, pitch_deg: -2.0, roll_deg: -1.5}
parts:
  - id: 1
    name: floor_pan
    plane: {center: [1.4, 0.0, 0.45], normal: [0, 0, -1], axis: [1, 0, 0], size: [3.4, 1.6]}
  - id: 2
    name: front_pipe
    superquadric:
      size: [0.025, 0.025, 0.3]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [0.5, 0.18, 0.38]
      bend_curvature: 0.6
      bend_angle_deg: 90
  - id: 3
    name: catalytic_converter
    superquadric:
      size: [0.07, 0.1, 0.16]
      epsilon1: 0.3
      epsilon2: 0.8
      rotation_deg: [0, 90, 0]
      translation: [0.98, 0.2, 0.37]
  - id: 4
    name: heat_shield
    plane: {center: [0.98, 0.2, 0.435], normal: [0, 0, -1], axis: [1, 0, 0], size: [0.5, 0.32]}
    specular: 0.08
  - id: 5
    name: mid_pipe
    superquadric:
      size: [0.025, 0.025, 0.4]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [1.55, 0.2, 0.38]
  - id: 6
    name: muffler
    superquadric:
      size: [0.11, 0.2, 0.26]
      epsilon1: 0.4
      epsilon2: 0.6
      rotation_deg: [0, 90, 0]
      translation: [2.22, 0.24, 0.33]
      taper_x: 0.2
    specular: 0.02
  - id: 7
    name: tail_pipe
    superquadric:
      size: [0.02, 0.02, 0.22]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [2.72, 0.3, 0.36]
      bend_curvature: 1.5
      bend_angle_deg: 90
    specular: 0.1
