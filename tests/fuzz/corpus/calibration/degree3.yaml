sfc_calibration: 1
columns: 4
bins: 256
codes_per_bin: 16
no_measurement: 65535
model: polynomial
polynomial:
  degree: 3
  x: [0, 0, 0, 0, 0.1, 0, 0, 0, 0, 0]
  z: [0.3, 0.05, 0, 0, 0, 0, 0, 0, 0, 0]
