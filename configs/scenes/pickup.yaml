# A full-size pickup on a ladder frame from below (5.5 m long, 3.2 m wheelbase, 1.62 m track,
# 265/70 R17 tyres): two C-section frame rails, kicked up 8 cm behind the cab, with five cross
# members; the cab floor 0.6 m up above the rails (the bed floor, 0.9 m up, is beyond the
# scanner's reach and left out); oil pan, gearbox, propeller shaft; a solid rear axle with its
# differential on leaf springs; the exhaust on the right between the rails (bent front pipe,
# catalytic converter and muffler under heat shields, mid pipe, tail pipe bent out ahead of the
# rear wheel); the fuel tank between the rails on the left; the spare wheel under the bed's rear;
# front lower arms, the four wheels and their wheel-house walls. Lowest point 0.25 m (the
# differential). The robot's sensor rides 0.05 m above the road. World frame: metres, z up,
# ground at z = 0, the front bumper at x = 0, the length along +x, +y to the vehicle's left.
# Format and part classes: docs/simulator.md.
scene: pickup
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
  start: [0.3, 0.0]
  heading_deg: 0
  length: 5.3
  # Between the wheels (inner tyre walls at |y| = 0.68 m): the first three passes are the short
  # inspection, the outer two run under the rails.
  passes:
    - {lateral_offset: 0.0, heading_deg: 0}
    - {lateral_offset: 0.25, heading_deg: -1.5}
    - {lateral_offset: -0.25, heading_deg: 1}
    - {lateral_offset: 0.45, heading_deg: -1}
    - {lateral_offset: -0.45, heading_deg: 1}
  bumps:
    - {at: 1.5, length: 0.2, height: 0.015, pitch_deg: 2.0, roll_deg: 1.0}
    - {at: 3.6, length: 0.15, height: -0.01, pitch_deg: -1.0, roll_deg: -2.0}
parts:
  - id: 1
    name: cab_floor
    class: sheet
    plane: {center: [2.13, 0.0, 0.605], normal: [0, 0, -1], axis: [1, 0, 0], size: [1.54, 1.5]}
  - id: 2
    name: left_front_rail
    class: rail
    superquadric:
      size: [0.09, 0.035, 1.6]
      epsilon1: 0.1
      epsilon2: 0.2
      rotation_deg: [0, 90, 0]
      translation: [2.0, 0.48, 0.51]
  - id: 3
    name: right_front_rail
    class: rail
    superquadric:
      size: [0.09, 0.035, 1.6]
      epsilon1: 0.1
      epsilon2: 0.2
      rotation_deg: [0, 90, 0]
      translation: [2.0, -0.48, 0.51]
  - id: 4
    name: left_rear_rail
    class: rail
    superquadric:
      size: [0.09, 0.035, 0.9]
      epsilon1: 0.1
      epsilon2: 0.2
      rotation_deg: [0, 90, 0]
      translation: [4.5, 0.48, 0.59]
  - id: 5
    name: right_rear_rail
    class: rail
    superquadric:
      size: [0.09, 0.035, 0.9]
      epsilon1: 0.1
      epsilon2: 0.2
      rotation_deg: [0, 90, 0]
      translation: [4.5, -0.48, 0.59]
  - id: 6
    name: front_cross_member
    class: rail
    superquadric:
      size: [0.04, 0.04, 0.445]
      epsilon1: 0.2
      epsilon2: 0.3
      rotation_deg: [90, 90, 0]
      translation: [0.98, 0.0, 0.46]
  - id: 7
    name: transmission_cross_member
    class: rail
    superquadric:
      size: [0.04, 0.04, 0.445]
      epsilon1: 0.2
      epsilon2: 0.3
      rotation_deg: [90, 90, 0]
      translation: [2.0, 0.0, 0.52]
  - id: 8
    name: middle_cross_member
    class: rail
    superquadric:
      size: [0.04, 0.04, 0.445]
      epsilon1: 0.2
      epsilon2: 0.3
      rotation_deg: [90, 90, 0]
      translation: [2.75, 0.0, 0.52]
  - id: 9
    name: rear_cross_member
    class: rail
    superquadric:
      size: [0.04, 0.04, 0.445]
      epsilon1: 0.2
      epsilon2: 0.3
      rotation_deg: [90, 90, 0]
      translation: [3.85, 0.0, 0.6]
  - id: 10
    name: end_cross_member
    class: rail
    superquadric:
      size: [0.04, 0.04, 0.445]
      epsilon1: 0.2
      epsilon2: 0.3
      rotation_deg: [90, 90, 0]
      translation: [5.35, 0.0, 0.6]
  - id: 11
    name: oil_pan
    class: box
    superquadric:
      size: [0.2, 0.16, 0.08]
      epsilon1: 0.2
      epsilon2: 0.2
      translation: [0.7, 0.0, 0.4]
  - id: 12
    name: transmission
    class: box
    superquadric:
      size: [0.1, 0.15, 0.4]
      epsilon1: 0.3
      epsilon2: 0.4
      rotation_deg: [0, 90, 0]
      translation: [1.45, 0.0, 0.45]
      taper_x: -0.3
      taper_y: -0.3
  - id: 13
    name: propeller_shaft
    class: pipe
    superquadric:
      size: [0.04, 0.04, 1.07]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [2.92, 0.0, 0.43]
    specular: 0.02
  - id: 14
    name: rear_axle
    class: axle
    superquadric:
      size: [0.045, 0.045, 0.67]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [4.15, 0.0, 0.39]
  - id: 15
    name: differential
    class: differential
    superquadric:
      size: [0.15, 0.14, 0.13]
      epsilon1: 0.6
      epsilon2: 0.9
      translation: [4.15, 0.05, 0.38]
  - id: 16
    name: left_leaf_spring
    class: suspension
    superquadric:
      size: [0.025, 0.035, 0.55]
      epsilon1: 0.2
      epsilon2: 0.3
      rotation_deg: [0, 90, 0]
      translation: [4.2, 0.48, 0.465]
  - id: 17
    name: right_leaf_spring
    class: suspension
    superquadric:
      size: [0.025, 0.035, 0.55]
      epsilon1: 0.2
      epsilon2: 0.3
      rotation_deg: [0, 90, 0]
      translation: [4.2, -0.48, 0.465]
  - id: 18
    name: left_lower_arm
    class: suspension
    superquadric:
      size: [0.022, 0.08, 0.11]
      epsilon1: 0.3
      epsilon2: 0.4
      rotation_deg: [90, 90, 0]
      translation: [0.95, 0.56, 0.36]
      taper_y: -0.4
  - id: 19
    name: right_lower_arm
    class: suspension
    superquadric:
      size: [0.022, 0.08, 0.11]
      epsilon1: 0.3
      epsilon2: 0.4
      rotation_deg: [90, 90, 0]
      translation: [0.95, -0.56, 0.36]
      taper_y: 0.4
  - id: 20
    name: front_pipe
    class: bent_pipe
    superquadric:
      size: [0.028, 0.028, 0.2]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [1.25, 0.28, 0.44]
      bend_curvature: 1.0
      bend_angle_deg: 90
  - id: 21
    name: catalytic_converter
    class: can
    superquadric:
      size: [0.065, 0.095, 0.2]
      epsilon1: 0.3
      epsilon2: 0.8
      rotation_deg: [0, 90, 0]
      translation: [1.65, 0.3, 0.44]
  - id: 22
    name: converter_heat_shield
    class: sheet
    plane: {center: [1.65, 0.3, 0.52], normal: [0, 0, -1], axis: [1, 0, 0], size: [0.5, 0.28]}
    specular: 0.08
  - id: 23
    name: mid_pipe
    class: pipe
    superquadric:
      size: [0.028, 0.028, 0.575]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [2.425, 0.3, 0.44]
    specular: 0.03
  - id: 24
    name: muffler
    class: muffler
    superquadric:
      size: [0.08, 0.15, 0.35]
      epsilon1: 0.4
      epsilon2: 0.6
      rotation_deg: [0, 90, 0]
      translation: [3.35, 0.28, 0.45]
      taper_x: 0.2
    specular: 0.02
  - id: 25
    name: muffler_heat_shield
    class: sheet
    plane: {center: [3.35, 0.28, 0.565], normal: [0, 0, -1], axis: [1, 0, 0], size: [0.85, 0.3]}
    specular: 0.08
  - id: 26
    name: tail_pipe
    class: bent_pipe
    superquadric:
      size: [0.025, 0.025, 0.15]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [3.85, 0.3, 0.44]
      bend_curvature: 2.0
      bend_angle_deg: 90
    specular: 0.1
  - id: 27
    name: fuel_tank
    class: tank
    superquadric:
      size: [0.35, 0.19, 0.11]
      epsilon1: 0.25
      epsilon2: 0.3
      translation: [3.35, -0.245, 0.45]
  - id: 28
    name: spare_wheel
    class: wheel
    superquadric:
      size: [0.36, 0.36, 0.11]
      epsilon1: 0.3
      epsilon2: 1.0
      translation: [4.9, 0.0, 0.55]
  - id: 29
    name: front_left_wheel
    class: wheel
    superquadric:
      size: [0.39, 0.39, 0.1325]
      epsilon1: 0.3
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [0.95, 0.81, 0.39]
  - id: 30
    name: front_right_wheel
    class: wheel
    superquadric:
      size: [0.39, 0.39, 0.1325]
      epsilon1: 0.3
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [0.95, -0.81, 0.39]
  - id: 31
    name: rear_left_wheel
    class: wheel
    superquadric:
      size: [0.39, 0.39, 0.1325]
      epsilon1: 0.3
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [4.15, 0.81, 0.39]
  - id: 32
    name: rear_right_wheel
    class: wheel
    superquadric:
      size: [0.39, 0.39, 0.1325]
      epsilon1: 0.3
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [4.15, -0.81, 0.39]
  - id: 33
    name: front_left_wheel_house
    class: sheet
    plane: {center: [0.95, 0.655, 0.62], normal: [0, -1, 0], axis: [1, 0, 0], size: [0.92, 0.36]}
  - id: 34
    name: front_right_wheel_house
    class: sheet
    plane: {center: [0.95, -0.655, 0.62], normal: [0, 1, 0], axis: [1, 0, 0], size: [0.92, 0.36]}
  - id: 35
    name: rear_left_wheel_house
    class: sheet
    plane: {center: [4.15, 0.655, 0.62], normal: [0, -1, 0], axis: [1, 0, 0], size: [0.92, 0.36]}
  - id: 36
    name: rear_right_wheel_house
    class: sheet
    plane: {center: [4.15, -0.655, 0.62], normal: [0, 1, 0], axis: [1, 0, 0], size: [0.92, 0.36]}
