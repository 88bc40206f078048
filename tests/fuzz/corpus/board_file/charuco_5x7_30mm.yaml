# A ChArUco board (OpenCV contrib aruco): 5 x 7 squares of 30 mm with 22 mm markers from
# DICT_4X4_50. Partial views count, so it suits calibrating the image corners.
type: charuco
squares_x: 5
squares_y: 7
square_mm: 30
marker_mm: 22
dictionary: DICT_4X4_50
margin_mm: 10
