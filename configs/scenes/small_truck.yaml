# A light cab-over truck on a ladder frame from below (5.6 m long, 3.0 m wheelbase, 1.66 m front
# track, dual rear wheels, 7.00 R16 tyres): two straight frame rails 0.52-0.72 m up with five cross
# members; the cargo bed's floor 0.8 m up (beyond the scanner's reach from the road: nothing of it
# is seen); a front I-beam axle on leaf springs under the engine's oil pan; gearbox, propeller
# shaft, the rear axle with its differential on leaf springs; the diesel exhaust on the right
# inside the rail (bent front pipe, particulate filter under its heat shield, mid pipe, tapered
# muffler, tail pipe turned out ahead of the rear wheels); the fuel tank hung outside the left
# rail, the battery box outside the right one; the spare wheel under the rear of the frame; the
# wheels (of each rear twin only the inner one: the outer one is hidden behind it from below) and
# the front wheel-house walls. Lowest point 0.21 m (the differential). The robot's
# sensor rides 0.05 m above the road. World frame: metres, z up, ground at z = 0, the front
# bumper at x = 0, the length along +x, +y to the vehicle's left. Format and part classes:
# docs/simulator.md.
scene: small-truck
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
  start: [0.25, 0.0]
  heading_deg: 0
  length: 5.45
  # Between the rear twin tyres (inner walls at |y| = 0.54 m): the first three passes are the
  # short inspection, the outer two run under the rails.
  passes:
    - {lateral_offset: 0.0, heading_deg: 0}
    - {lateral_offset: 0.18, heading_deg: -1}
    - {lateral_offset: -0.18, heading_deg: 1}
    - {lateral_offset: 0.32, heading_deg: -0.5}
    - {lateral_offset: -0.32, heading_deg: 0.5}
  bumps:
    - {at: 1.4, length: 0.2, height: 0.012, pitch_deg: 1.5, roll_deg: -1.5}
    - {at: 4.0, length: 0.15, height: -0.012, pitch_deg: -1.5, roll_deg: 1.0}
parts:
  - id: 1
    name: left_rail
    class: rail
    superquadric:
      size: [0.1, 0.03, 2.6]
      epsilon1: 0.1
      epsilon2: 0.15
      rotation_deg: [0, 90, 0]
      translation: [2.95, 0.43, 0.62]
  - id: 2
    name: right_rail
    class: rail
    superquadric:
      size: [0.1, 0.03, 2.6]
      epsilon1: 0.1
      epsilon2: 0.15
      rotation_deg: [0, 90, 0]
      translation: [2.95, -0.43, 0.62]
  - id: 3
    name: front_cross_member
    class: rail
    superquadric:
      size: [0.06, 0.035, 0.4]
      epsilon1: 0.2
      epsilon2: 0.3
      rotation_deg: [90, 90, 0]
      translation: [0.5, 0.0, 0.62]
  - id: 4
    name: cab_cross_member
    class: rail
    superquadric:
      size: [0.06, 0.035, 0.4]
      epsilon1: 0.2
      epsilon2: 0.3
      rotation_deg: [90, 90, 0]
      translation: [2.7, 0.0, 0.62]
  - id: 5
    name: middle_cross_member
    class: rail
    superquadric:
      size: [0.06, 0.035, 0.4]
      epsilon1: 0.2
      epsilon2: 0.3
      rotation_deg: [90, 90, 0]
      translation: [3.6, 0.0, 0.62]
  - id: 6
    name: rear_cross_member
    class: rail
    superquadric:
      size: [0.06, 0.035, 0.4]
      epsilon1: 0.2
      epsilon2: 0.3
      rotation_deg: [90, 90, 0]
      translation: [4.45, 0.0, 0.62]
  - id: 7
    name: end_cross_member
    class: rail
    superquadric:
      size: [0.06, 0.035, 0.4]
      epsilon1: 0.2
      epsilon2: 0.3
      rotation_deg: [90, 90, 0]
      translation: [5.4, 0.0, 0.62]
  - id: 8
    name: bed_floor
    class: sheet
    plane: {center: [4.0, 0.0, 0.8], normal: [0, 0, -1], axis: [1, 0, 0], size: [3.2, 1.9]}
  - id: 9
    name: front_axle
    class: axle
    superquadric:
      size: [0.05, 0.04, 0.72]
      epsilon1: 0.2
      epsilon2: 0.4
      rotation_deg: [90, 90, 0]
      translation: [1.1, 0.0, 0.32]
  - id: 10
    name: left_front_leaf_spring
    class: suspension
    superquadric:
      size: [0.025, 0.035, 0.45]
      epsilon1: 0.2
      epsilon2: 0.3
      rotation_deg: [0, 90, 0]
      translation: [1.1, 0.43, 0.47]
  - id: 11
    name: right_front_leaf_spring
    class: suspension
    superquadric:
      size: [0.025, 0.035, 0.45]
      epsilon1: 0.2
      epsilon2: 0.3
      rotation_deg: [0, 90, 0]
      translation: [1.1, -0.43, 0.47]
  - id: 12
    name: oil_pan
    class: box
    superquadric:
      size: [0.25, 0.18, 0.08]
      epsilon1: 0.2
      epsilon2: 0.2
      translation: [1.5, 0.0, 0.45]
  - id: 13
    name: transmission
    class: box
    superquadric:
      size: [0.1, 0.15, 0.35]
      epsilon1: 0.3
      epsilon2: 0.4
      rotation_deg: [0, 90, 0]
      translation: [2.15, 0.0, 0.48]
      taper_x: -0.3
      taper_y: -0.3
  - id: 14
    name: propeller_shaft
    class: pipe
    superquadric:
      size: [0.04, 0.04, 0.725]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [3.225, 0.0, 0.47]
    specular: 0.02
  - id: 15
    name: rear_axle
    class: axle
    superquadric:
      size: [0.06, 0.06, 0.55]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [4.1, 0.0, 0.37]
  - id: 16
    name: differential
    class: differential
    superquadric:
      size: [0.17, 0.15, 0.15]
      epsilon1: 0.6
      epsilon2: 0.9
      translation: [4.1, 0.0, 0.36]
  - id: 17
    name: left_rear_leaf_spring
    class: suspension
    superquadric:
      size: [0.03, 0.035, 0.6]
      epsilon1: 0.2
      epsilon2: 0.3
      rotation_deg: [0, 90, 0]
      translation: [4.1, 0.43, 0.475]
  - id: 18
    name: right_rear_leaf_spring
    class: suspension
    superquadric:
      size: [0.03, 0.035, 0.6]
      epsilon1: 0.2
      epsilon2: 0.3
      rotation_deg: [0, 90, 0]
      translation: [4.1, -0.43, 0.475]
  - id: 19
    name: front_pipe
    class: bent_pipe
    superquadric:
      size: [0.03, 0.03, 0.22]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [1.75, 0.27, 0.46]
      bend_curvature: 1.0
      bend_angle_deg: 90
  - id: 20
    name: particulate_filter
    class: can
    superquadric:
      size: [0.1, 0.1, 0.3]
      epsilon1: 0.3
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [2.27, 0.29, 0.45]
  - id: 21
    name: filter_heat_shield
    class: sheet
    plane: {center: [2.27, 0.29, 0.558], normal: [0, 0, -1], axis: [1, 0, 0], size: [0.76, 0.2]}
    specular: 0.08
  - id: 22
    name: mid_pipe
    class: pipe
    superquadric:
      size: [0.03, 0.03, 0.215]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [2.785, 0.27, 0.47]
    specular: 0.03
  - id: 23
    name: muffler
    class: muffler
    superquadric:
      size: [0.085, 0.12, 0.25]
      epsilon1: 0.4
      epsilon2: 0.6
      rotation_deg: [0, 90, 0]
      translation: [3.25, 0.27, 0.46]
      taper_x: 0.2
    specular: 0.02
  - id: 24
    name: tail_pipe
    class: bent_pipe
    superquadric:
      size: [0.025, 0.025, 0.12]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [3.62, 0.3, 0.46]
      bend_curvature: 3.0
      bend_angle_deg: 90
    specular: 0.1
  - id: 25
    name: fuel_tank
    class: tank
    superquadric:
      size: [0.4, 0.15, 0.13]
      epsilon1: 0.3
      epsilon2: 0.4
      translation: [2.9, -0.62, 0.54]
  - id: 26
    name: battery_box
    class: box
    superquadric:
      size: [0.2, 0.1, 0.1]
      epsilon1: 0.2
      epsilon2: 0.2
      translation: [2.9, 0.58, 0.58]
  - id: 27
    name: spare_wheel
    class: wheel
    superquadric:
      size: [0.36, 0.36, 0.11]
      epsilon1: 0.3
      epsilon2: 1.0
      translation: [4.9, 0.0, 0.5]
  - id: 28
    name: front_left_wheel
    class: wheel
    superquadric:
      size: [0.37, 0.37, 0.1]
      epsilon1: 0.3
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [1.1, 0.83, 0.37]
  - id: 29
    name: front_right_wheel
    class: wheel
    superquadric:
      size: [0.37, 0.37, 0.1]
      epsilon1: 0.3
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [1.1, -0.83, 0.37]
  - id: 30
    name: rear_left_wheel
    class: wheel
    superquadric:
      size: [0.37, 0.37, 0.1]
      epsilon1: 0.3
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [4.1, 0.64, 0.37]
  - id: 31
    name: rear_right_wheel
    class: wheel
    superquadric:
      size: [0.37, 0.37, 0.1]
      epsilon1: 0.3
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [4.1, -0.64, 0.37]
  - id: 32
    name: front_left_wheel_house
    class: sheet
    plane: {center: [1.1, 0.7, 0.62], normal: [0, -1, 0], axis: [1, 0, 0], size: [0.84, 0.34]}
  - id: 33
    name: front_right_wheel_house
    class: sheet
    plane: {center: [1.1, -0.7, 0.62], normal: [0, 1, 0], axis: [1, 0, 0], size: [0.84, 0.34]}
