# A mid-size all-wheel-drive unibody SUV from below (4.75 m long, 2.75 m wheelbase, 1.63 m
# track, 235/60 R18 tyres): oil pan and front subframe; the propeller shaft in the tunnel to the
# rear differential and its half shafts; the exhaust on the right (bent front pipe, catalytic
# converter under its heat shield, mid pipe, resonator, rear pipe, a pipe arching over the half
# shaft, tapered muffler, bent tail pipe); the fuel tank under the rear seat on the left, the spare
# wheel hung under the boot; rear lower arms, the four wheels and their wheel-house walls. Lowest
# points 0.225-0.25 m. The robot's sensor rides 0.05 m above the road. World frame: metres, z up,
# ground at z = 0, the front bumper at x = 0, the length along +x, +y to the vehicle's left.
# Format and part classes: docs/simulator.md.
scene: suv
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
  start: [0.15, 0.0]
  heading_deg: 0
  length: 4.8
  # Between the wheels (inner tyre walls at |y| = 0.70 m): the first three passes are the short
  # inspection, the outer two see the sills and wheel houses.
  passes:
    - {lateral_offset: 0.0, heading_deg: 0}
    - {lateral_offset: -0.24, heading_deg: -1}
    - {lateral_offset: 0.24, heading_deg: 1.5}
    - {lateral_offset: -0.45, heading_deg: 1}
    - {lateral_offset: 0.45, heading_deg: -1.5}
  bumps:
    - {at: 0.9, length: 0.18, height: 0.012, pitch_deg: 1.2, roll_deg: -1.0}
    - {at: 2.6, length: 0.12, height: -0.01, pitch_deg: -1.5, roll_deg: 1.5}
parts:
  - id: 1
    name: floor_pan
    class: sheet
    plane: {center: [2.04, 0.0, 0.36], normal: [0, 0, -1], axis: [1, 0, 0], size: [1.42, 1.55]}
  - id: 2
    name: rear_seat_floor
    class: sheet
    plane: {center: [3.075, 0.0, 0.47], normal: [0, 0, -1], axis: [1, 0, 0], size: [0.65, 1.3]}
  - id: 3
    name: rear_floor
    class: sheet
    plane: {center: [4.05, 0.0, 0.46], normal: [0, 0, -1], axis: [1, 0, 0], size: [1.3, 1.3]}
  - id: 4
    name: oil_pan
    class: box
    superquadric:
      size: [0.2, 0.17, 0.07]
      epsilon1: 0.2
      epsilon2: 0.2
      translation: [0.6, 0.0, 0.3]
  - id: 5
    name: front_subframe
    class: rail
    superquadric:
      size: [0.04, 0.06, 0.45]
      epsilon1: 0.2
      epsilon2: 0.3
      rotation_deg: [90, 90, 0]
      translation: [1.0, 0.0, 0.29]
  - id: 6
    name: left_lower_arm
    class: suspension
    superquadric:
      size: [0.022, 0.075, 0.12]
      epsilon1: 0.3
      epsilon2: 0.4
      rotation_deg: [90, 90, 0]
      translation: [1.0, 0.57, 0.29]
      taper_y: -0.4
  - id: 7
    name: right_lower_arm
    class: suspension
    superquadric:
      size: [0.022, 0.075, 0.12]
      epsilon1: 0.3
      epsilon2: 0.4
      rotation_deg: [90, 90, 0]
      translation: [1.0, -0.57, 0.29]
      taper_y: 0.4
  - id: 8
    name: propeller_shaft
    class: pipe
    superquadric:
      size: [0.035, 0.035, 1.22]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [2.38, 0.0, 0.3]
    specular: 0.02
  - id: 9
    name: front_pipe
    class: bent_pipe
    superquadric:
      size: [0.025, 0.025, 0.2]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [1.28, 0.22, 0.31]
      bend_curvature: 1.2
      bend_angle_deg: 90
  - id: 10
    name: catalytic_converter
    class: can
    superquadric:
      size: [0.06, 0.09, 0.175]
      epsilon1: 0.3
      epsilon2: 0.8
      rotation_deg: [0, 90, 0]
      translation: [1.655, 0.24, 0.285]
  - id: 11
    name: converter_heat_shield
    class: sheet
    plane: {center: [1.655, 0.24, 0.354], normal: [0, 0, -1], axis: [1, 0, 0], size: [0.45, 0.3]}
    specular: 0.08
  - id: 12
    name: mid_pipe
    class: pipe
    superquadric:
      size: [0.024, 0.024, 0.235]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [2.065, 0.24, 0.31]
    specular: 0.03
  - id: 13
    name: resonator
    class: can
    superquadric:
      size: [0.05, 0.07, 0.17]
      epsilon1: 0.3
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [2.47, 0.24, 0.3]
  - id: 14
    name: rear_pipe
    class: pipe
    superquadric:
      size: [0.024, 0.024, 0.33]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [2.97, 0.24, 0.31]
    specular: 0.03
  - id: 15
    name: over_axle_pipe
    class: bent_pipe
    superquadric:
      size: [0.024, 0.024, 0.355]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [3.65, 0.24, 0.42]
      bend_curvature: 1.745
      bend_angle_deg: 0
    specular: 0.03
  - id: 16
    name: rear_differential
    class: differential
    superquadric:
      size: [0.12, 0.13, 0.09]
      epsilon1: 0.6
      epsilon2: 0.8
      translation: [3.75, 0.0, 0.34]
  - id: 17
    name: left_half_shaft
    class: axle
    superquadric:
      size: [0.02, 0.02, 0.28]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [3.7, 0.41, 0.36]
  - id: 18
    name: right_half_shaft
    class: axle
    superquadric:
      size: [0.02, 0.02, 0.28]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [3.7, -0.41, 0.36]
  - id: 19
    name: left_rear_lower_arm
    class: suspension
    superquadric:
      size: [0.02, 0.05, 0.17]
      epsilon1: 0.3
      epsilon2: 0.4
      rotation_deg: [90, 90, 0]
      translation: [3.9, 0.47, 0.3]
  - id: 20
    name: right_rear_lower_arm
    class: suspension
    superquadric:
      size: [0.02, 0.05, 0.17]
      epsilon1: 0.3
      epsilon2: 0.4
      rotation_deg: [90, 90, 0]
      translation: [3.9, -0.47, 0.3]
  - id: 21
    name: fuel_tank
    class: tank
    superquadric:
      size: [0.3, 0.29, 0.1]
      epsilon1: 0.25
      epsilon2: 0.3
      translation: [3.075, -0.355, 0.365]
  - id: 22
    name: muffler
    class: muffler
    superquadric:
      size: [0.065, 0.13, 0.25]
      epsilon1: 0.4
      epsilon2: 0.6
      rotation_deg: [0, 90, 0]
      translation: [4.25, 0.36, 0.375]
      taper_x: 0.2
    specular: 0.02
  - id: 23
    name: tail_pipe
    class: bent_pipe
    superquadric:
      size: [0.02, 0.02, 0.15]
      epsilon1: 0.2
      epsilon2: 1.0
      rotation_deg: [0, 90, 0]
      translation: [4.65, 0.42, 0.37]
      bend_curvature: 1.5
      bend_angle_deg: 90
    specular: 0.1
  - id: 24
    name: spare_wheel
    class: wheel
    superquadric:
      size: [0.33, 0.33, 0.085]
      epsilon1: 0.3
      epsilon2: 1.0
      translation: [4.3, -0.2, 0.37]
  - id: 25
    name: front_left_wheel
    class: wheel
    superquadric:
      size: [0.36, 0.36, 0.1175]
      epsilon1: 0.3
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [0.95, 0.815, 0.36]
  - id: 26
    name: front_right_wheel
    class: wheel
    superquadric:
      size: [0.36, 0.36, 0.1175]
      epsilon1: 0.3
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [0.95, -0.815, 0.36]
  - id: 27
    name: rear_left_wheel
    class: wheel
    superquadric:
      size: [0.36, 0.36, 0.1175]
      epsilon1: 0.3
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [3.7, 0.815, 0.36]
  - id: 28
    name: rear_right_wheel
    class: wheel
    superquadric:
      size: [0.36, 0.36, 0.1175]
      epsilon1: 0.3
      epsilon2: 1.0
      rotation_deg: [90, 90, 0]
      translation: [3.7, -0.815, 0.36]
  - id: 29
    name: front_left_wheel_house
    class: sheet
    plane: {center: [0.95, 0.675, 0.55], normal: [0, -1, 0], axis: [1, 0, 0], size: [0.84, 0.34]}
  - id: 30
    name: front_right_wheel_house
    class: sheet
    plane: {center: [0.95, -0.675, 0.55], normal: [0, 1, 0], axis: [1, 0, 0], size: [0.84, 0.34]}
  - id: 31
    name: rear_left_wheel_house
    class: sheet
    plane: {center: [3.7, 0.675, 0.55], normal: [0, -1, 0], axis: [1, 0, 0], size: [0.84, 0.34]}
  - id: 32
    name: rear_right_wheel_house
    class: sheet
    plane: {center: [3.7, -0.675, 0.55], normal: [0, 1, 0], axis: [1, 0, 0], size: [0.84, 0.34]}
