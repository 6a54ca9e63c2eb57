---
image: "m.pgm" # c
mode: raw
resolution: 0.1
origin: [1, -2, 0.5]
negate: false
occupied_thresh: 0.65
free_thresh: 0.196
