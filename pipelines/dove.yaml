# Rock dove (Columba livia): the reference subject of the source paper
# (../shared/reference/source_paper.md). Every number below is cited to its table.
species: Columba livia (rock dove)
source: "Source paper Tables 7-9 (Table 7: parameters; Table 8: DH matrix; Table 9: segments)"
mass_g: 310                 # Table 7 (Bird 3, Table 3)
gravity_m_s2: 9.81

# Craig's modified DH rows (alpha_{i-1}, a_{i-1}, theta_i, d_i), Table 8. Frame 0 is the hip,
# with X along the direction of travel and Y up (the sagittal frame). The joint limits are
# generous anatomical ranges chosen here; the paper gives none.
chain:
  - {name: hip_offset, alpha_deg: 0, a_mm: 0,    theta_rad: 0.7505, d_mm: 0, type: fixed}
  - {name: hip,        alpha_deg: 0, a_mm: 0,    theta_rad: 0,      d_mm: 0, type: revolute, min_deg: -160, max_deg: -15}
  - {name: knee,       alpha_deg: 0, a_mm: 43.8, theta_rad: 0,      d_mm: 0, type: revolute, min_deg: -160, max_deg: -10}
  - {name: ankle,      alpha_deg: 0, a_mm: 61.7, theta_rad: 0,      d_mm: 0, type: revolute, min_deg: -30,  max_deg: 170}
  - {name: foot,       alpha_deg: 0, a_mm: 32.9, theta_rad: 0,      d_mm: 0, type: fixed}

# Table 9: mass (g), length (mm), centre of mass from the proximal joint (mm) and the inertia
# diagonal (g·cm², x along the segment). Each leg segment hangs on the frame of its proximal
# joint; the trunk rides on the hip (base) frame with its centre of mass ahead of the hip.
inertia:
  model: table
  density_kg_m3: 705.56     # Table 7; used by the density model comparison
segments:
  - {name: trunk,           frame: base,  length_mm: 98.3, mass_g: 295.5, com_mm: 43.8,  inertia_g_cm2: [2.73e3, 2.64e3, 2.64e3]}
  - {name: femur,           frame: hip,   length_mm: 43.8, mass_g: 8.94,  com_mm: 18.42, inertia_g_cm2: [4.76, 16.86, 16.86]}
  - {name: tibiotarsus,     frame: knee,  length_mm: 61.7, mass_g: 4.35,  com_mm: 25.25, inertia_g_cm2: [0.83, 15.30, 15.30]}
  - {name: tarsometatarsus, frame: ankle, length_mm: 32.9, mass_g: 0.29,  com_mm: 15.24, inertia_g_cm2: [6.15e-3, 0.3124, 0.3124]}

# Lateral offsets from the midsagittal plane, mm, positive toward the camera.
legs:
  - {name: left,  lateral_offset_mm: 12}
  - {name: right, lateral_offset_mm: -12}

# One coloured dot (6 mm) per joint centre and leg (OpenCV HSV: hue 0-180). The value gate
# (120) keeps out dark shadows and seams, where H.264's half-resolution chroma inflates the
# saturation of dark pixels.
markers:
  - {name: hip_L,   leg: left,  joint: hip,   size_mm: 6, color: {hue: 0,   hue_tol: 6, sat_min: 120, val_min: 120}}
  - {name: knee_L,  leg: left,  joint: knee,  size_mm: 6, color: {hue: 30,  hue_tol: 6, sat_min: 120, val_min: 120}}
  - {name: ankle_L, leg: left,  joint: ankle, size_mm: 6, color: {hue: 60,  hue_tol: 6, sat_min: 120, val_min: 120}}
  - {name: foot_L,  leg: left,  joint: foot,  size_mm: 6, color: {hue: 120, hue_tol: 6, sat_min: 120, val_min: 120}}
  - {name: hip_R,   leg: right, joint: hip,   size_mm: 6, color: {hue: 15,  hue_tol: 6, sat_min: 120, val_min: 120}}
  - {name: knee_R,  leg: right, joint: knee,  size_mm: 6, color: {hue: 90,  hue_tol: 6, sat_min: 120, val_min: 120}}
  - {name: ankle_R, leg: right, joint: ankle, size_mm: 6, color: {hue: 140, hue_tol: 6, sat_min: 120, val_min: 120}}
  - {name: foot_R,  leg: right, joint: foot,  size_mm: 6, color: {hue: 165, hue_tol: 6, sat_min: 120, val_min: 120}}

# Table 7 walks. The paper's "step length/frequency/velocity" are the stride length,
# stride frequency and mean forward velocity; the duty factor is the contact share of §4.4.
# velocity_mm_s is the value the paper states, kept to compare with length × frequency.
gaits:
  slow:     {stride_length_mm: 182,   stride_frequency_hz: 2.27, duty_factor: 0.65, velocity_mm_s: 414,   source: "Table 7 (Test 2, Table 1); contact 65 % (§4.4)"}
  moderate: {stride_length_mm: 237.6, stride_frequency_hz: 2.59, duty_factor: 0.60, velocity_mm_s: 628.5, source: "Table 7 (Fujita, Table 5); contact 60 % (§4.4)"}

# Roberts et al. 1998, eq. 9: the quail's cost coefficient, as the paper uses it.
metabolic:
  cost_coefficient_j_per_n: 0.225

# Stage options. Every key is optional; these are the defaults written out.
fit:
  marker_sigma_mm: 0.5      # a tracked dot's position uncertainty
  huber_mm: 2               # residuals beyond this are down-weighted (robust loss)
gait_events:                # contact = foot near the floor line and nearly still (hysteresis)
  height_on_mm: 4
  height_off_mm: 8
  speed_on_mm_s: 50
  speed_off_mm_s: 100
  min_phase_s: 0.04
  floor_percentile: 0.1     # the floor line is learned from the foot's lowest 10 %
  refine_events: true       # move each event to where the height leaves its stance level
  refine_min_height_mm: 0.2
  # Thresholds from the trial: each threshold above is a floor, raised to a fraction of the
  # trial's own scale (speeds: the foot's mean forward speed; heights: its height excursion).
  speed_fraction_of_walk: 0.1         # speed_on >= 0.1 x walking speed, speed_off >= 0.2 x
  height_fraction_of_excursion: 0.1   # height_on >= 0.1 x excursion, height_off >= 0.2 x
  same_footprint_mm: 5      # stances whose footprints lie closer than this are one stance
  floor_still_speed_mm_s: 50          # a foot slower than this is planted (floor line)...
  floor_still_fraction_of_walk: 0.1   # ...or than 0.1 x the walking speed, if larger
  floor_min_still_s: 0.04
  # Strides kept out of the means, each listed with its reason (strides.csv `status`):
  stride_outlier_mad: 4               # beyond 4 robust SDs of the pooled median length or duration...
  stride_outlier_min_fraction: 0.05   # ...and beyond 5 % of it
  stride_flag_fraction: 0.05          # kept but warned: more than 5 % from the median
  stride_fall_hip_fraction: 0.6       # across a fall: the hip below 0.6 x its median height
  stride_stop_speed_fraction: 0.25    # across a stop: the hip's pace below 0.25 x the walk's
  stride_hidden_stance_fraction: 0.5  # warned: the foot unseen in its swing for 0.5 x its stance (a footfall may hide there)
smoothing:                  # joint rates and accelerations for the energy model
  method: savitzky_golay
  cutoff_hz: 12             # a dove's joint angles carry little above ~10 Hz at 2-3 Hz strides
  order: 3
