# OpenCV's classic 9x6 inner-corner chessboard (10 x 7 squares of 25 mm), as in OpenCV's
# sample photos. Print with: gaitkit calibrate board --board calib/boards/checkerboard_9x6_25mm.yaml --print board.pdf
type: checkerboard
cols: 9          # inner corners along a row
rows: 6          # inner corners along a column
square_mm: 25
margin_mm: 10    # white border around the pattern
