# SFC sheet-of-light calibration (docs/scan-format.md)
sfc_calibration: 1
columns: 512
bins: 256
codes_per_bin: 1
no_measurement: 65535
model: lookup_table
lookup_table: sim-ranger.lut
motion: {speed: 0.5, profile_rate: 500}
