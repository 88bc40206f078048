# A Kalibr-style AprilTag grid: 6 x 6 tag36h11 tags (ids 0-35, id 0 at the bottom-left) of
# 30 mm (black border), 9 mm apart (tag_spacing = gap / tag size, as Kalibr's tagSpacing),
# with Kalibr's black squares at the gap crossings. Detected with libapriltag.
type: aprilgrid
tag_cols: 6
tag_rows: 6
tag_size_mm: 30
tag_spacing: 0.3
family: tag36h11
first_id: 0
margin_mm: 10
