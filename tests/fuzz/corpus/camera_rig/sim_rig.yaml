# Where the camera sits on the robot: T_base<-camera. Base frame REP 103 (x forward, y left, z up);
# camera optical frame x right, y down, z forward. Quaternion as [qx, qy, qz, qw].
camera_in_base:
  translation: [0.2, 0, 1]
  quaternion: [-0.43045933457687935, 0.43045933457687935, -0.5609855267969309, 0.560985526796931]
time_offset_s: 0
