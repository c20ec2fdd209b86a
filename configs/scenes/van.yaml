# A large rear-wheel-drive panel van from below (5.5 m long, 3.3 m wheelbase, 1.72 m track,
# 235/65 R16 tyres): a unibody with two longitudinal rails and three cross members under the
# load floor (0.545 m up), the cab floor lower in front; oil pan, front subframe and lower arms,
# gearbox, propeller shaft, a solid rear axle with its differential on leaf springs; the diesel
# exhaust on the left (bent front pipe, catalytic converter under its heat shield, particulate
# filter, mid pipe, tapered muffler ahead of the axle, a pipe arching over it, bent tail pipe);
# the fuel tank on the right; the spare wheel hung under the rear; the four wheels and their
# wheel-house walls. Lowest point 0.22 m. The robot's sensor rides 0.05 m above the road. World
# frame: metres, z up, ground at z = 0, the front bumper at x = 0, the length along +x, +y to the
# vehicle's left. Format and part classes: docs/simulator.md.
scene: van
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
  length: 5.3
  # Between the wheels (inner tyre walls at |y| = 0.74 m): the first three passes are the short
  # inspection, the outer two run under the rails.
  passes:
    - {lateral_offset: 0.0, heading_deg: 0}
    - {lateral_offset: -0.26, heading_deg: 1}
    - {lateral_offset: 0.26, heading_deg: -1}
    - {lateral_offset: -0.5, heading_deg: 1.5}
    - {lateral_offset: 0.5, heading_deg: -1.5}
  bumps:
    - {at: 1.0, length: 0.2, height: 0.01, pitch_deg: 1.0, roll_deg: 1.5}
    - {at: 3.8, length: 0.2, height: -0.015, pitch_deg: -2.0, roll_deg: -1.0}
parts:
  - id: 1
    name: cab_floor
    class: sheet
    plane: {center: [1.675, 0.0, 0.48], normal: [0, 0, -1], axis: [1, 0, 0], size: [0.85, 1.42]}
  - id: 2
    name: load_floor
    class: sheet
    plane: {center: [3.75, 0.0, 0.545], normal: [0, 0, -1], axis: [1, 0, 0], size: [3.3, 1.42]}
  - id: 3
    name: left_rail
    class: rail
    superquadric:
      size: [0.04, 0.04, 1.65]
      epsilon1: 0.1
      epsilon2: 0.25
      rotation_deg: [0, 90, 0]
      translation: [3.75, 0.55, 0.502]
  - id: 4
    name: right_rail
    class: rail
    superquadric:
      size: [0.04, 0.04, 1.65]
      epsilon1: 0.1
      epsilon2: 0.25
      rotation_deg: [0, 90, 0]
      translation: [3.75, -0.55, 0.502]
  - id: 5
    name: front_cross_member
    class: rail
    superquadric:
      size: [0.03, 0.03, 0.51]
      epsilon1: 0.2
      epsilon2: 0.3
      rotation_deg: [90, 90, 0]
      translation: [2.6, 0.0, 0.51]
  - id: 6
    name: middle_cross_member
    class: rail
    superquadric:
      size: [0.03, 0.03, 0.51]
      epsilon1: 0.2
      epsilon2: 0.3
      rotation_deg: [90, 90, 0]
      translation: [3.5, 0.0, 0.51]
  - id: 7
    name: rear_cross_member
    class: rail
    superquadric:
      size: [0.03, 0.03, 0.51]
      epsilon1: 0.2
      epsilon2: 0.3
      rotation_deg: [90, 90, 0]
      translation: [4.6, 0.0, 0.51]
  - id: 8
    name: oil_pan
    class: box
    superquadric:
      size: [0.2, 0.17, 0.08]
      epsilon1: 0.2
      epsilon2: 0.2
      translation: [0.6, 0.0, 0.3]
  - id: 9
    name: front_subframe
    class: rail
    superquadric:
      size: [0.035, 0.04, 0.45]
      epsilon1: 0.2
      epsilon2: 0.3
      rotation_deg: [90, 90, 0]
      translation: [0.85, 0.0, 0.3]
  - id: 10
    name: left_lower_arm
    class: suspension
    superquadric:
      size: [0.022, 0.07, 0.14]
      epsilon1: 0.3
      epsilon2: 0.4
      rotation_deg: [90, 90, 0]
      translation: [0.85, 0.59, 0.3]
      taper_y: -0.4
  - id: 11
    name: right_lower_arm
    class: suspension
    superquadric:
      size: [0.022, 0.07, 0.14]
      epsilon1: 0.3
      epsilon2: 0.4
      rotation_deg: [90, 90, 0]
      translation: [0.85, -0.59, 0.3]
      taper_y: 0.4
  - id: 12
    name: transmission
    class: box
    superquadric:
      size: [0.1, 0.15, 0.38]
      epsilon1: 0.3
      epsilon2: 0.4
      rotation_deg: [0, 90, 0]
      translation: [1.3, 0.0, 0.37]
      taper_x: -0.3
      taper_y: -0.3
  - id: 13
    name: propeller_shaft
    class: pipe
    superquadric:
      size: [0.04, 0.04, 1.2]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [2.9, 0.0, 0.34]
    specular: 0.02
  - id: 14
    name: rear_axle
    class: axle
    superquadric:
      size: [0.05, 0.05, 0.73]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [4.2, 0.0, 0.357]
  - id: 15
    name: differential
    class: differential
    superquadric:
      size: [0.14, 0.13, 0.12]
      epsilon1: 0.6
      epsilon2: 0.9
      translation: [4.2, 0.04, 0.34]
  - id: 16
    name: left_leaf_spring
    class: suspension
    superquadric:
      size: [0.025, 0.035, 0.5]
      epsilon1: 0.2
      epsilon2: 0.3
      rotation_deg: [0, 90, 0]
      translation: [4.2, 0.55, 0.433]
  - id: 17
    name: right_leaf_spring
    class: suspension
    superquadric:
      size: [0.025, 0.035, 0.5]
      epsilon1: 0.2
      epsilon2: 0.3
      rotation_deg: [0, 90, 0]
      translation: [4.2, -0.55, 0.433]
  - id: 18
    name: front_pipe
    class: bent_pipe
    superquadric:
      size: [0.025, 0.025, 0.2]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [1.25, -0.28, 0.36]
      bend_curvature: 1.0
      bend_angle_deg: -90
  - id: 19
    name: catalytic_converter
    class: can
    superquadric:
      size: [0.06, 0.09, 0.2]
      epsilon1: 0.3
      epsilon2: 0.8
      rotation_deg: [0, 90, 0]
      translation: [1.65, -0.3, 0.36]
  - id: 20
    name: converter_heat_shield
    class: sheet
    plane: {center: [1.65, -0.3, 0.455], normal: [0, 0, -1], axis: [1, 0, 0], size: [0.45, 0.3]}
    specular: 0.08
  - id: 21
    name: particulate_filter
    class: can
    superquadric:
      size: [0.075, 0.075, 0.3]
      epsilon1: 0.3
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [2.15, -0.3, 0.38]
  - id: 22
    name: mid_pipe
    class: pipe
    superquadric:
      size: [0.024, 0.024, 0.45]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [2.9, -0.3, 0.38]
    specular: 0.03
  - id: 23
    name: muffler
    class: muffler
    superquadric:
      size: [0.065, 0.16, 0.25]
      epsilon1: 0.4
      epsilon2: 0.6
      rotation_deg: [0, 90, 0]
      translation: [3.6, -0.3, 0.395]
      taper_x: 0.2
    specular: 0.02
  - id: 24
    name: over_axle_pipe
    class: bent_pipe
    superquadric:
      size: [0.024, 0.024, 0.35]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [4.2, -0.3, 0.44]
      bend_curvature: 0.65
      bend_angle_deg: 0
    specular: 0.03
  - id: 25
    name: tail_pipe
    class: bent_pipe
    superquadric:
      size: [0.02, 0.02, 0.15]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [4.7, -0.3, 0.4]
      bend_curvature: 1.5
      bend_angle_deg: -90
    specular: 0.1
  - id: 26
    name: fuel_tank
    class: tank
    superquadric:
      size: [0.3, 0.22, 0.09]
      epsilon1: 0.25
      epsilon2: 0.3
      translation: [3.0, 0.28, 0.39]
  - id: 27
    name: spare_wheel
    class: wheel
    superquadric:
      size: [0.36, 0.36, 0.1]
      epsilon1: 0.3
      epsilon2: 1.0
      translation: [5.05, 0.1, 0.42]
  - id: 28
    name: front_left_wheel
    class: wheel
    superquadric:
      size: [0.36, 0.36, 0.1175]
      epsilon1: 0.3
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [0.9, 0.86, 0.36]
  - id: 29
    name: front_right_wheel
    class: wheel
    superquadric:
      size: [0.36, 0.36, 0.1175]
      epsilon1: 0.3
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [0.9, -0.86, 0.36]
  - id: 30
    name: rear_left_wheel
    class: wheel
    superquadric:
      size: [0.36, 0.36, 0.1175]
      epsilon1: 0.3
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [4.2, 0.86, 0.36]
  - id: 31
    name: rear_right_wheel
    class: wheel
    superquadric:
      size: [0.36, 0.36, 0.1175]
      epsilon1: 0.3
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [4.2, -0.86, 0.36]
  - id: 32
    name: front_left_wheel_house
    class: sheet
    plane: {center: [0.9, 0.72, 0.6], normal: [0, -1, 0], axis: [1, 0, 0], size: [0.84, 0.32]}
  - id: 33
    name: front_right_wheel_house
    class: sheet
    plane: {center: [0.9, -0.72, 0.6], normal: [0, 1, 0], axis: [1, 0, 0], size: [0.84, 0.32]}
  - id: 34
    name: rear_left_wheel_house
    class: sheet
    plane: {center: [4.2, 0.72, 0.6], normal: [0, -1, 0], axis: [1, 0, 0], size: [0.84, 0.32]}
  - id: 35
    name: rear_right_wheel_house
    class: sheet
    plane: {center: [4.2, -0.72, 0.6], normal: [0, 1, 0], axis: [1, 0, 0], size: [0.84, 0.32]}
