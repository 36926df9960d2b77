# SR108 / S-175 container ship (ITTC manoeuvring benchmark hull): Lpp 175 m, B 25.4 m, d 9.5 m,
# C_b 0.572, displacement C_b L B d; rudder area and height approximate. The tests' course-stable
# ship. Explicit derivatives (MMG convention): the Clarke (1983) hull terms as dqsd computes them,
# plus the rudder's linearised contribution (the MMG effective rudder angle δ + γ_R (v' + l'_R r')
# with γ_R = 0.5175 and l'_R = -0.710, the KVLCC2 values of Yasukawa & Yoshimura 2015), which makes
# the linear model course-stable (C' = 0.0112) as a real container ship is.
name: s175
length_m: 175.0
beam_m: 25.4
draft_m: 9.5
displacement_m3: 24154
block_coefficient: 0.572
design_speed_kn: 20
rudder: {area_m2: 33.0, height_m: 7.7, max_deg: 35, rate_deg_s: 3, time_constant_s: 2.5}
derivatives:
  convention: mmg
  m: 0.166043
  mx: 0.008302
  my: 0.193952
  Izz: 0.010378
  Jzz: 0.010477
  Yv: -0.311552
  Yr: 0.093336
  Nv: -0.089465
  Nr: -0.059356
  Ydelta: -0.070879
  Ndelta: 0.034833
