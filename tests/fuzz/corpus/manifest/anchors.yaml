brick: a
modules:
  - &m {name: x, kind: sensor, plugin: p, config: &c {scene: s, rate: 1}}
  - {name: y, kind: fusion, plugin: p, inputs: {in: x.out}, config: *c}
