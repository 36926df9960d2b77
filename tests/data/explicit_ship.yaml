# A ship with explicit non-dimensional derivatives (MMG convention). The values are those of the
# KVLCC2 tank tests (Yasukawa & Yoshimura 2015) for the hull terms; Ydelta and Ndelta are set for
# the test (not from the source).
name: explicit-test
length_m: 320.0
beam_m: 58.0
draft_m: 20.8
displacement_m3: 312600
block_coefficient: 0.810
design_speed_kn: 15.5
rudder: {area_m2: 136.7, height_m: 15.8, max_deg: 35, rate_deg_s: 2.32, time_constant_s: 2.5}
derivatives:
  convention: mmg
  m: 0.2935
  mx: 0.022
  my: 0.223
  Izz: 0.01834
  Jzz: 0.011
  Yv: -0.315
  Yr: 0.083
  Nv: -0.137
  Nr: -0.049
  Ydelta: -0.06
  Ndelta: 0.03
