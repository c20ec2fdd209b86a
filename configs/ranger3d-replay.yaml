# The 3D range brick on a recorded scan instead of the live scanner, printing to the console:
# replay-scanner -> vehicle-model -> console. The recording's passes make one inspection: one
# provisional model after each pass but the last, one final model; the brick exits 0 when the
# recording ends.
#
# A pass is ~9 MB with its ground truth, so no recording ships: make it first (docs/replay.md),
#   build/bin/sfc scan configs/scenes/sedan_exhaust.yaml --passes 1 --seed 7 -o configs/recordings/sedan_exhaust
# or point `path` at any scan directory, 16-bit PGM/PNG (+ `calibration`), or a directory of them.
brick: ranger3d-replay
health_period: 5.0
supervision: {watchdog: 60}   # a vehicle model is built in seconds, not milliseconds
modules:
  - name: scanner
    kind: sensor
    plugin: replay-scanner
    config:
      path: recordings/sedan_exhaust
      rate: 0                  # as fast as the chain takes them; 500 = the scanner's own pace
  - name: modeler
    kind: fusion
    plugin: vehicle-model
    inputs: {images: scanner.images}
    config: {calibration: recordings/sedan_exhaust/calibration.yaml}
  - name: console
    kind: comms
    plugin: console
    inputs:
      frames: modeler.superquadrics
      health: {from: brick.health, policy: drop-oldest, capacity: 4}
