brick: range-01
plugin_paths: [plugins, /opt/sfc/plugins]
health_period: 1.0
supervision: {watchdog: 5.0, restart_initial: 0.1, restart_max: 10, max_restarts: 0}
modules:
  - name: scanner
    kind: sensor
    plugin: sim_ranger
    config: {scene: "cafÃ©.yaml", passes: 0x10, rate: 2.5e2, mode: slow, seed: ~, window: [-1, 0.5], filter: {order: 3, paths: [a, b/c]}}
  - name: mesher
    kind: fusion
    plugin: ./local/libmesher.so
    sha256: 9f86d081884c7d659a2feaa0c55ad015a3bf4f1b2b0b822cd15d6c15b0f00a08
    inputs:
      range_image: scanner.range_image
  - name: uplink
    kind: comms
    plugin: dds-publisher
    inputs:
      reports: { from: mesher.report, policy: drop-oldest, capacity: 8 }
      health: brick.health
    config: { domain: 3, vehicle_id: "v1", routes: { reports: { partitions: [operator, archive], history: 4 } } }
