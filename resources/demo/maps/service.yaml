image: service.pgm
mode: trinary
resolution: 0.1
origin: [-31, -32, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
