# The simulated 3D range brick, printing to the console: no DDS needed. The simulator scans the
# sedan's exhaust system in its three passes (one inspection); vehicle-model registers and fuses
# the passes into one surface and, after each pass (provisional) and at the inspection's end
# (final), segments it once and fits one primitive per part; threat-check compares the final model
# with the vehicle's reference (recorded from its first inspection). The DDS version is
# ranger3d-sim.yaml; the per-image quick look is ranger3d-per-image.yaml.
brick: ranger3d-local
health_period: 5.0
supervision: {watchdog: 60}   # a vehicle model is built in seconds, not milliseconds
modules:
  - name: scanner
    kind: sensor
    plugin: sim-scanner
    config:
      scene: scenes/sedan_exhaust.yaml
      calibration: calibration/sim-ranger.yaml
      realtime: false
      passes: 0                 # every pass of the scene: one inspection
  - name: modeler
    kind: fusion
    plugin: vehicle-model
    inputs: {images: scanner.images}   # block: an inspection loses no image
    config: {calibration: calibration/sim-ranger.yaml}
  - name: console
    kind: comms
    plugin: console
    inputs:
      frames: modeler.superquadrics
      health: {from: brick.health, policy: drop-oldest, capacity: 4}
  - name: threat
    kind: fusion
    plugin: threat-check
    inputs: {model: modeler.model}
    config: {vehicle_id: sim-sedan}     # references in the brick's state directory
  - name: alarms
    kind: comms
    plugin: console
    inputs: {frames: threat.alarms}
