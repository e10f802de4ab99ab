camera_matrix: [525, 0, 319.5, 0, 525, 239.5, 0, 0, 1]
distortion_model: rational_polynomial
distortion_coefficients: [0.1, -0.2, 0, 0, 0, 0.01, 0, 0]
image_width: 640
image_height: 480
