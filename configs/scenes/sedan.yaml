# A mid-size front-wheel-drive sedan from below (4.8 m long, 2.78 m wheelbase, 1.58 m track,
# 215/55 R17 tyres): engine oil pan and front subframe ahead of the cabin; the exhaust on the
# right of the tunnel (bent front pipe, catalytic converter under its heat shield, mid pipe, a
# pipe arching over the rear twist-beam axle, tapered muffler under its shield, bent tail pipe);
# a flat fuel tank under the rear seat on the left; trailing arms and the four wheels with their
# wheel-house walls. Lowest point 0.155 m (the converter). The robot's sensor rides 0.05 m above
# the road. World frame: metres, z up, ground at z = 0, the front bumper at x = 0 and the car's
# length along +x, +y to its left. Format and part classes: docs/simulator.md.
scene: sedan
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
  sensor_height: 0.05
  start: [0.2, 0.0]
  heading_deg: 0
  length: 4.9
  # The robot drives between the wheels (inner tyre walls at |y| = 0.68 m): the first three
  # passes are the short inspection, the outer two see the sills and wheel houses.
  passes:
    - {lateral_offset: 0.0, heading_deg: 0}
    - {lateral_offset: 0.22, heading_deg: 1.5}
    - {lateral_offset: -0.22, heading_deg: -1.5}
    - {lateral_offset: 0.42, heading_deg: 0.3}
    - {lateral_offset: -0.42, heading_deg: -0.3}
  bumps:
    - {at: 1.2, length: 0.15, height: 0.01, pitch_deg: 1.5, roll_deg: 1.0}
    - {at: 3.1, length: 0.2, height: -0.012, pitch_deg: -1.5, roll_deg: -1.2}
parts:
  - id: 1
    name: floor_pan
    class: sheet
    plane: {center: [1.95, 0.0, 0.28], normal: [0, 0, -1], axis: [1, 0, 0], size: [1.3, 1.5]}
  - id: 2
    name: rear_seat_floor
    class: sheet
    plane: {center: [2.95, 0.0, 0.4], normal: [0, 0, -1], axis: [1, 0, 0], size: [0.7, 1.4]}
  - id: 3
    name: rear_floor
    class: sheet
    plane: {center: [4.05, 0.0, 0.36], normal: [0, 0, -1], axis: [1, 0, 0], size: [1.5, 1.3]}
  - id: 4
    name: oil_pan
    class: box
    superquadric:
      size: [0.18, 0.16, 0.06]
      epsilon1: 0.2
      epsilon2: 0.2
      translation: [0.62, -0.05, 0.235]
  - id: 5
    name: front_subframe
    class: rail
    superquadric:
      size: [0.035, 0.05, 0.4]
      epsilon1: 0.2
      epsilon2: 0.3
      rotation_deg: [90, 90, 0]
      translation: [0.95, 0.0, 0.22]
  - id: 6
    name: left_lower_arm
    class: suspension
    superquadric:
      size: [0.02, 0.07, 0.135]
      epsilon1: 0.3
      epsilon2: 0.4
      rotation_deg: [90, 90, 0]
      translation: [0.95, 0.54, 0.225]
      taper_y: -0.4
  - id: 7
    name: right_lower_arm
    class: suspension
    superquadric:
      size: [0.02, 0.07, 0.135]
      epsilon1: 0.3
      epsilon2: 0.4
      rotation_deg: [90, 90, 0]
      translation: [0.95, -0.54, 0.225]
      taper_y: 0.4
  - id: 8
    name: front_pipe
    class: bent_pipe
    superquadric:
      size: [0.025, 0.025, 0.22]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [1.23, 0.12, 0.245]
      bend_curvature: 1.2
      bend_angle_deg: 90
  - id: 9
    name: catalytic_converter
    class: can
    superquadric:
      size: [0.055, 0.085, 0.15]
      epsilon1: 0.3
      epsilon2: 0.8
      rotation_deg: [0, 90, 0]
      translation: [1.6, 0.15, 0.21]
  - id: 10
    name: converter_heat_shield
    class: sheet
    plane: {center: [1.6, 0.15, 0.273], normal: [0, 0, -1], axis: [1, 0, 0], size: [0.42, 0.28]}
    specular: 0.08
  - id: 11
    name: mid_pipe
    class: pipe
    superquadric:
      size: [0.024, 0.024, 0.75]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [2.5, 0.15, 0.245]
    specular: 0.03
  - id: 12
    name: fuel_tank
    class: tank
    superquadric:
      size: [0.3, 0.3, 0.1]
      epsilon1: 0.25
      epsilon2: 0.3
      translation: [2.95, -0.28, 0.29]
  - id: 13
    name: over_axle_pipe
    class: bent_pipe
    superquadric:
      size: [0.024, 0.024, 0.35]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [3.6, 0.15, 0.31]
      bend_curvature: 0.98
      bend_angle_deg: 0
    specular: 0.03
  - id: 14
    name: rear_twist_beam
    class: axle
    superquadric:
      size: [0.05, 0.06, 0.57]
      epsilon1: 0.3
      epsilon2: 0.5
      rotation_deg: [90, 90, 0]
      translation: [3.6, 0.0, 0.23]
  - id: 15
    name: left_trailing_arm
    class: suspension
    superquadric:
      size: [0.03, 0.03, 0.26]
      epsilon1: 0.3
      epsilon2: 0.5
      rotation_deg: [0, 90, 0]
      translation: [3.4, 0.6, 0.25]
      taper_x: 0.3
      taper_y: 0.3
  - id: 16
    name: right_trailing_arm
    class: suspension
    superquadric:
      size: [0.03, 0.03, 0.26]
      epsilon1: 0.3
      epsilon2: 0.5
      rotation_deg: [0, 90, 0]
      translation: [3.4, -0.6, 0.25]
      taper_x: 0.3
      taper_y: 0.3
  - id: 17
    name: muffler
    class: muffler
    superquadric:
      size: [0.07, 0.17, 0.275]
      epsilon1: 0.4
      epsilon2: 0.6
      rotation_deg: [0, 90, 0]
      translation: [4.225, 0.15, 0.262]
      taper_x: 0.2
    specular: 0.02
  - id: 18
    name: muffler_heat_shield
    class: sheet
    plane: {center: [4.2, 0.15, 0.353], normal: [0, 0, -1], axis: [1, 0, 0], size: [0.66, 0.4]}
    specular: 0.08
  - id: 19
    name: tail_pipe
    class: bent_pipe
    superquadric:
      size: [0.02, 0.02, 0.17]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [4.67, 0.22, 0.29]
      bend_curvature: 1.5
      bend_angle_deg: 90
    specular: 0.1
  - id: 20
    name: front_left_wheel
    class: wheel
    superquadric:
      size: [0.325, 0.325, 0.1075]
      epsilon1: 0.3
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [0.95, 0.79, 0.325]
  - id: 21
    name: front_right_wheel
    class: wheel
    superquadric:
      size: [0.325, 0.325, 0.1075]
      epsilon1: 0.3
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [0.95, -0.79, 0.325]
  - id: 22
    name: rear_left_wheel
    class: wheel
    superquadric:
      size: [0.325, 0.325, 0.1075]
      epsilon1: 0.3
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [3.73, 0.79, 0.325]
  - id: 23
    name: rear_right_wheel
    class: wheel
    superquadric:
      size: [0.325, 0.325, 0.1075]
      epsilon1: 0.3
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [3.73, -0.79, 0.325]
  - id: 24
    name: front_left_wheel_house
    class: sheet
    plane: {center: [0.95, 0.66, 0.5], normal: [0, -1, 0], axis: [1, 0, 0], size: [0.76, 0.3]}
  - id: 25
    name: front_right_wheel_house
    class: sheet
    plane: {center: [0.95, -0.66, 0.5], normal: [0, 1, 0], axis: [1, 0, 0], size: [0.76, 0.3]}
  - id: 26
    name: rear_left_wheel_house
    class: sheet
    plane: {center: [3.73, 0.66, 0.5], normal: [0, -1, 0], axis: [1, 0, 0], size: [0.76, 0.3]}
  - id: 27
    name: rear_right_wheel_house
    class: sheet
    plane: {center: [3.73, -0.66, 0.5], normal: [0, 1, 0], axis: [1, 0, 0], size: [0.76, 0.3]}
