brick: demo
plugin_paths: plugins
modules:
  - name: ticker
    kind: sensor
    kind: sensor
    plugin: ticker
  - name: a
    kind: fuson
    plugin: f
    inptus: {}
    inputs: { in: b.out, x: {from: a.out, policy: drop_oldest, capacity: 0} }
  - name: b
    kind: fusion
    plugin: f
    inputs: { in: a.out }
