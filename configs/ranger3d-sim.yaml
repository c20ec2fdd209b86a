# The simulated 3D range brick, and the embedded default of `sfc-brick run`: the simulator scans
# the sedan's exhaust system at the scanner's real rate, its three passes making one inspection,
# round after round. vehicle-model registers and fuses the passes into one surface and, after each
# pass (a provisional report) and at the inspection's end (the final one), segments the whole
# vehicle once and fits one primitive per part; threat-check compares each final model with the
# vehicle's reference (recorded from its first inspection, which its INFO alarm says) and raises
# an ALARM for anything added under it; the uplink publishes each report and alarm over DDS to the
# operator's and the archive's partitions, through a disk spool, with the brick's health. Watch it
# from another terminal:
#   sfc listen --config configs/dds/loopback.xml
brick: ranger3d-sim
health_period: 5.0
supervision: {watchdog: 60}   # a vehicle model is built in seconds, not milliseconds
modules:
  - name: scanner
    kind: sensor
    plugin: sim-scanner
    config:
      scene: scenes/sedan_exhaust.yaml
      calibration: calibration/sim-ranger.yaml
      realtime: true
      passes: 0                 # every pass of the scene: one inspection...
      loop: true                # ...then the next, until the brick is stopped
  - name: modeler
    kind: fusion
    plugin: vehicle-model
    inputs:
      images: {from: scanner.images, capacity: 8}   # block: an inspection loses no image
    config: {calibration: calibration/sim-ranger.yaml}
  - name: threat
    kind: fusion
    plugin: threat-check
    inputs: {model: modeler.model}
    config: {vehicle_id: sim-sedan}     # references in the brick's state directory
  - name: uplink
    kind: comms
    plugin: dds-publisher
    inputs:
      reports: modeler.superquadrics
      parts: modeler.model                # for the points no part explains
      alarms: threat.alarms
      health: {from: brick.health, policy: drop-oldest, capacity: 4}
    config:
      domain: 0
      dds_config: dds/loopback.xml        # this computer only; see docs/comms.md for a network
      vehicle_id: sim-sedan
      routes:
        reports: {partitions: [operator, archive], history: 32}
        alarms: {partitions: [operator, archive], history: 64}
        health: {partitions: [operator], history: 1}
