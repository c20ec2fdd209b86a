# A quick look at the simulated 3D range brick, one range image at a time, printing to the
# console: each 512-profile image is meshed, segmented and fitted on its own, so a part that spans
# two images comes out as two halves. The brick's product, one model per inspection, is
# ranger3d-local.yaml (console) and ranger3d-sim.yaml (DDS).
brick: ranger3d-per-image
health_period: 5.0
supervision: {watchdog: 60}   # a 512-profile image is fitted in seconds, not milliseconds
modules:
  - name: scanner
    kind: sensor
    plugin: sim-scanner
    config:
      scene: scenes/sedan_exhaust.yaml
      calibration: calibration/sim-ranger.yaml
      realtime: false
      passes: 1
  - name: mesher
    kind: fusion
    plugin: range-mesh
    inputs: {images: scanner.images}
    config: {calibration: calibration/sim-ranger.yaml}
  - name: segmenter
    kind: fusion
    plugin: segment
    inputs: {mesh: mesher.mesh}
  - name: fitter
    kind: fusion
    plugin: superquadric-fit
    inputs: {parts: segmenter.parts}
  - name: console
    kind: comms
    plugin: console
    inputs:
      frames: fitter.superquadrics
      health: {from: brick.health, policy: drop-oldest, capacity: 4}
