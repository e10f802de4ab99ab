camera_in_base:
  translation: [0.1, -0.05, 1.2]
  quaternion: [0, 0, 0, 1]
time_offset_s: -0.033
