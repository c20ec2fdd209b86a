brick: demo-01
modules:
  - { name: ticker, kind: sensor, plugin: ticker }
