<?xml version="1.0"?>
<opencv_storage>
<type>camera</type>
<pattern_width>8</pattern_width>
<pattern_height>5</pattern_height>
<pattern_type>chessboard</pattern_type>
<board_width>9</board_width>
<board_height>6</board_height>
<square_size>30.</square_size>
<calibration_error>0.21</calibration_error>
<calibration_time>"Thu Dec 17 09:00:00 2026"</calibration_time>
<DAVIS346_FIXTURE01>
  <camera_matrix type_id="opencv-matrix">
    <rows>3</rows>
    <cols>3</cols>
    <dt>d</dt>
    <data>
      2.4310000610351562e+02 0. 1.7319999694824219e+02 0.
      2.4339999389648438e+02 1.2980000305175781e+02 0. 0. 1.</data></camera_matrix>
  <distortion_coefficients type_id="opencv-matrix">
    <rows>1</rows>
    <cols>5</cols>
    <dt>d</dt>
    <data>
      -3.4999999403953552e-01 1.1999999731779099e-01 5.0000002374872565e-04
      -3.0000001424923539e-04 0.</data></distortion_coefficients>
  <image_width>346</image_width>
  <image_height>260</image_height>
</DAVIS346_FIXTURE01>
<use_fisheye_model>0</use_fisheye_model>
<time_offset_cam_imu>1.2500000000000000e-03</time_offset_cam_imu>
<transformation_cam_imu type_id="opencv-matrix">
  <rows>4</rows>
  <cols>4</cols>
  <dt>d</dt>
  <data>
    0. -1. 0. 0. 1. 0. 0. 0. 0. 0. 1. 0. 0. 0. 0. 1.</data></transformation_cam_imu>
</opencv_storage>
