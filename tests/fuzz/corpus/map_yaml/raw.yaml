image: "maps/raw map.pgm"
mode: raw
resolution: 0.025
origin: [0, 0, 0]
