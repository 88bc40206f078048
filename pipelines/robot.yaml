# A small biped robot built on the dove's leg: Table 8's chain with every link scaled 2.5×
# (femur 109.5, tibiotarsus 154.25, tarsometatarsus 82.25 mm), aluminium bars whose mass
# comes from the density model, and an AprilTag (tag36h11) on every leg segment and on the
# trunk so each segment's orientation can be measured.
species: bird-leg biped robot (dove proportions × 2.5)
source: "Source paper Table 8 scaled 2.5×; masses from the density model"
mass_g: 2400
gravity_m_s2: 9.81

chain:
  - {name: hip_offset, alpha_deg: 0, a_mm: 0,      theta_rad: 0.7505, d_mm: 0, type: fixed}
  - {name: hip,        alpha_deg: 0, a_mm: 0,      theta_rad: 0,      d_mm: 0, type: revolute, min_deg: -160, max_deg: -15}
  - {name: knee,       alpha_deg: 0, a_mm: 109.5,  theta_rad: 0,      d_mm: 0, type: revolute, min_deg: -160, max_deg: -10}
  - {name: ankle,      alpha_deg: 0, a_mm: 154.25, theta_rad: 0,      d_mm: 0, type: revolute, min_deg: -30,  max_deg: 170}
  - {name: foot,       alpha_deg: 0, a_mm: 82.25,  theta_rad: 0,      d_mm: 0, type: fixed}

# Solid-equivalent cylinders of the bars and a box-like trunk at an effective density of
# 1200 kg/m³ (aluminium tube plus electronics).
inertia:
  model: density
  density_kg_m3: 1200
segments:
  - {name: trunk,           frame: base,  length_mm: 245, radius_mm: [45, 45]}
  - {name: femur,           frame: hip,   radius_mm: [11, 9]}
  - {name: tibiotarsus,     frame: knee,  radius_mm: [9, 8]}
  - {name: tarsometatarsus, frame: ankle, radius_mm: [8, 7]}

legs:
  - {name: left,  lateral_offset_mm: 45}
  - {name: right, lateral_offset_mm: -45}

# Tags sit mid-segment (offset along the segment's X axis); the trunk's tag rides on the hip
# frame. size_mm is the black square's edge. The trunk tag is listed under the left leg only
# because every marker names a leg; it sits on the trunk's side, 60 mm toward the camera (the
# trunk's half width), not at the left hip's 45 mm, so it gives its own lateral_offset_mm.
markers:
  - {name: trunk_tag,   leg: left,  joint: base,  offset_mm: [40, 70],      lateral_offset_mm: 60, size_mm: 50, tag: {family: tag36h11, id: 0}}
  - {name: femur_L,     leg: left,  joint: hip,   offset_mm: [54.75, 0],    size_mm: 40, tag: {family: tag36h11, id: 1}}
  - {name: tibia_L,     leg: left,  joint: knee,  offset_mm: [77.125, 0],   size_mm: 40, tag: {family: tag36h11, id: 2}}
  - {name: tarsus_L,    leg: left,  joint: ankle, offset_mm: [41.125, 0],   size_mm: 34, tag: {family: tag36h11, id: 3}}
  - {name: femur_R,     leg: right, joint: hip,   offset_mm: [54.75, 0],    size_mm: 40, tag: {family: tag36h11, id: 4}}
  - {name: tibia_R,     leg: right, joint: knee,  offset_mm: [77.125, 0],   size_mm: 40, tag: {family: tag36h11, id: 5}}
  - {name: tarsus_R,    leg: right, joint: ankle, offset_mm: [41.125, 0],   size_mm: 34, tag: {family: tag36h11, id: 6}}

# Dynamic similarity (Froude) for a leg 2.5× longer: stride 2.5×, frequency ÷ √2.5.
gaits:
  walk: {stride_length_mm: 455, stride_frequency_hz: 1.44, duty_factor: 0.65, source: "dove slow walk scaled by Froude similarity"}

metabolic:
  cost_coefficient_j_per_n: 0.225

# Stage options. Every key is optional. The gait-event thresholds are the dove's scaled by
# geometric similarity (lengths × 2.5, speeds × √2.5 by Froude similarity). quad_decimate
# auto: the quads are found at half resolution (edges refined on the full image) when every
# tag is at least 28 px across in the video, else at full resolution. On
# sample_videos/robot_walk (tags 30-43 px) half resolution keeps the tag centres within
# 0.12 px RMS, decodes more motion-blurred tags than full resolution and is ~3× faster; on
# tags of 17-27 px it lost most of them (a tarsus tag in 8 of 71 frames, against 48).
detection:
  apriltag: {quad_decimate: auto, quad_sigma: 0, refine_edges: true, threads: 1, max_hamming: 1}
fit:
  marker_sigma_mm: 0.5
  huber_mm: 5
gait_events:
  height_on_mm: 10
  height_off_mm: 20
  speed_on_mm_s: 80
  speed_off_mm_s: 160
  min_phase_s: 0.06
smoothing:
  method: savitzky_golay
  cutoff_hz: 8
  order: 3
