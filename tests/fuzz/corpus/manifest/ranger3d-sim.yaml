brick: ranger3d-sim
health_period: 5.0
supervision: {watchdog: 60}   # a 512-profile image is fitted in seconds, not milliseconds
modules:
  - name: scanner
    kind: sensor
    plugin: sim-scanner
    config:
      scene: scenes/sedan_exhaust.yaml
      calibration: calibration/sim-ranger.yaml
      realtime: true
      passes: 0                 # every pass of the scene...
      loop: true                # ...over and over, until the brick is stopped
  - name: mesher
    kind: fusion
    plugin: range-mesh
    inputs:                   # a live scanner does not wait: fusion takes the newest image it can
      images: {from: scanner.images, policy: drop-oldest, capacity: 1}
    config: {calibration: calibration/sim-ranger.yaml}
  - name: segmenter
    kind: fusion
    plugin: segment
    inputs: {mesh: {from: mesher.mesh, capacity: 1}}   # short queues: a stop drains in a few scans
  - name: fitter
    kind: fusion
    plugin: superquadric-fit
    inputs: {parts: {from: segmenter.parts, capacity: 1}}
  - name: uplink
    kind: comms
    plugin: dds-publisher
    inputs:
      reports: fitter.superquadrics
      parts: segmenter.parts              # for the points no part explains
      health: {from: brick.health, policy: drop-oldest, capacity: 4}
    config:
      domain: 0
      dds_config: dds/loopback.xml        # this computer only; see docs/comms.md for a network
      vehicle_id: sim-sedan
      routes:
        reports: {partitions: [operator, archive], history: 32}
        health: {partitions: [operator], history: 1}
