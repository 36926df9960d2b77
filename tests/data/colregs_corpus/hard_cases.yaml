# COLREGs encounter label corpus, hard cases (see README.md in this folder,
# section "Hard cases").
# Written by a separate labelling session acting as a master mariner, from
# the text of COLREGs 1972 (as amended), Part B Section II and Rule 8, and the
# readings of the vague terms in README.md, independently of the
# route-evaluation program it is meant to test. Unlike cases.yaml, these cases
# deliberately sit near the thresholds, where judgement is hard.
# Coordinates [north_nm, east_nm]; courses deg true; times s from t = 0.
# Geometry numbers quoted in the reasons come from
#   python3 kinematics.py hard_cases.yaml --case ID

cases:

  # ------------------------------------------------------------------
  # 1. Crossing ship converging from the starboard beam at 1 nm
  #    (A at rel 88 deg, 1.00 nm, course 345 = 15 deg off own 000,
  #    14.5 kn against own 12 kn; straight-line CPA 0.50 nm in 12.2 min).
  #    No action of the own ship can give 1 nm: the best (a port turn)
  #    gives 0.95 nm.
  # ------------------------------------------------------------------

  - id: hard_beam_crossing_port50_at_1nm
    description: >-
      A converges from 88 deg on the starboard side at 1.0 nm, course 15 deg
      off own course, 2.5 kn faster (CPA 0.50 nm). Own ship turns 50 deg to
      port at once (t=30 s), away from her, and holds the new course.
    duration_s: 1800
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 30, course_deg: 310, speed_kn: 12}
    targets:
      - id: A
        start_nm: [0.035, 0.999]
        course_deg: 345
        speed_kn: 14.5
    expected:
      A:
        situation: crossing_give_way
        verdict: compliant
        faults: []
        reason: "Rules 15, 16, 8(a)/(d): A 88.0 deg on the starboard side at 1.00 nm, own bears 283 deg from her head (forward of her beam), straight-line CPA 0.50 nm in 12m11s: crossing, own gives way. The 50 deg turn ordered at t=30 s (0.97 nm, 11m41s before the CPA) is early by time and large. It is away from a ship practically abeam and converging at a fine angle: the range opens at once, least distance 0.95 nm at t=64 s (A rel 102.6, starboard side), no bow crossing either way, A ends 4.67 nm off abaft the starboard beam, opening. Rules 15-16 name no side for the give-way ship and this port turn does not lead toward her track ahead, so it is not a port_turn fault. No action could give 1 nm here (the encounter began at 1.00 nm); 0.95 nm is the best attainable and is the safe distance the circumstances admit (8(d), 16 'so far as possible'). A large speed reduction (hard_beam_crossing_speed_to_3kn) is the other seamanlike option."

  - id: hard_beam_crossing_stbd_to_pass_astern
    description: >-
      The same ship from the starboard beam. Own ship turns 120 deg to
      starboard at t=30 s to pass astern of her, turning toward her.
    duration_s: 1800
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 30, course_deg: 120, speed_kn: 12}
    targets:
      - id: A
        start_nm: [0.035, 0.999]
        course_deg: 345
        speed_kn: 14.5
    expected:
      A:
        situation: crossing_give_way
        verdict: violation
        faults: [not_well_clear]
        reason: "Rules 15, 16, 8(d): crossing from 88.0 deg at 1.00 nm, CPA 0.50 nm in 12m11s. The 120 deg starboard turn at t=30 s is early by time, large and does pass astern (A crosses ahead of own bow at 0.62 nm, t=168 s), which is what Rule 15 prefers; but it swings the own ship toward a ship on the beam only 0.97 nm off and the least distance is 0.54 nm at t=216 s (A on own port side, rel 310.1), barely outside close quarters and 0.41 nm worse than the port turn of hard_beam_crossing_port50_at_1nm (0.95 nm) sailed from the same start. Rule 15's 'avoid crossing ahead' is met by the port turn too, so the circumstances did not require this turn; not a safe distance. Not late (CPA 11.7 min away), not crossed_ahead (own passes astern)."

  - id: hard_beam_crossing_holds_on_0p5nm
    description: >-
      The same ship from the starboard beam. Own ship, the give-way ship,
      keeps her course and speed; A crosses ahead at about 0.5 nm.
    duration_s: 2400
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
    targets:
      - id: A
        start_nm: [0.035, 0.999]
        course_deg: 345
        speed_kn: 14.5
    expected:
      A:
        situation: crossing_give_way
        verdict: violation
        faults: [not_substantial, not_well_clear]
        reason: "Rules 15, 16, 8(d): A on the starboard side (rel 88.0, 1.00 nm, CPA 0.50 nm in 12m11s) is a crossing ship and own must keep out of the way; own takes no action at all. A crosses ahead of own bow at 0.57 nm (t=964 s); least distance 0.50 nm at t=731 s (A rel 28.2): close quarters, and far short of the 0.95 nm a prompt port turn gave from the same start. The faster A ends ahead on own port bow, 2.04 nm, opening. No action at all is not_substantial; there is no action to be late."

  - id: hard_beam_crossing_speed_to_3kn
    description: >-
      The same ship from the starboard beam. Own ship reduces speed hard,
      12 to 3 kn, at t=30 s and lets her cross ahead; full speed is restored
      once she has crossed to the port side.
    duration_s: 1800
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 30, course_deg: 0, speed_kn: 3}
        - {t_s: 1200, course_deg: 0, speed_kn: 12}
    targets:
      - id: A
        start_nm: [0.035, 0.999]
        course_deg: 345
        speed_kn: 14.5
    expected:
      A:
        situation: crossing_give_way
        verdict: compliant
        faults: []
        reason: "Rules 15, 16, 8(b)/(e): crossing from 88.0 deg at 1.00 nm, CPA 0.50 nm in 12m11s. Speed to a quarter (12 to 3 kn) ordered at t=30 s, 11m41s before the CPA: early by time, readily apparent, and it lets A cross ahead rather than crossing ahead of her (Rule 15). Least distance 0.86 nm at t=186 s (A rel 69.0, while own is still slowing); A crosses ahead of own bow at 2.74 nm (t=982 s). 1 nm was not attainable by any action (best: 0.95 nm by a port turn, hard_beam_crossing_port50_at_1nm); 0.86 nm is within 0.1 nm of that and the range opens from t=186 s, so it is the safe distance the circumstances admit (8(d)); Rule 8(e) names slackening speed as a means of avoiding collision. Speed restored at t=1200 s with A crossed to the port side (rel 355.8, 3.41 nm, past her CPA); A, faster, ends 4.06 nm ahead on the port bow, opening."

  # ------------------------------------------------------------------
  # 2. Slightly abaft the starboard beam and faster: crossing, not
  #    overtaking
  # ------------------------------------------------------------------

  - id: hard_abaft_beam_faster_port50
    description: >-
      A 16 deg abaft the starboard beam (rel 106) at 1.0 nm, 16 kn against own
      12 kn, course 345, converging (CPA 0.40 nm). Not more than 22.5 deg abaft
      the beam, so a crossing ship, not an overtaking one. Own ship turns 50
      deg to port at t=30 s, away from her.
    duration_s: 1800
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 30, course_deg: 310, speed_kn: 12}
    targets:
      - id: A
        start_nm: [-0.276, 0.961]
        course_deg: 345
        speed_kn: 16
    expected:
      A:
        situation: crossing_give_way
        verdict: compliant
        faults: []
        reason: "Rules 13(b), 15, 16, 8(d): A bears 106.0 deg (16 deg abaft the starboard beam, less than the 22.5 deg of 13(b)) at 1.00 nm and own bears 301 deg from her head: she is not overtaking but crossing from own starboard side, straight-line CPA 0.40 nm in 10m11s, so own gives way (she sees own's green sidelight; 13(c)'s doubt is hers to resolve, own cannot rely on it). The 50 deg port turn at t=30 s (0.96 nm, A rel 104.9, abaft the beam) turns away from her: least distance 0.93 nm at t=80 s, A on the starboard side (rel 127.1), ends 4.79 nm abaft the beam, opening. 1 nm was not attainable; a trial run of the same start gives 0.73 nm for speed alone to 3 kn and 0.34 nm for a turn to starboard toward her, so the port turn is the best action and the pass is safe as far as the circumstances admit. Not port_turn: the ship is abaft the beam."

  # ------------------------------------------------------------------
  # 3. Multi-ship: early slow-down for a ship from starboard while
  #    stand-on for a ship on the port bow
  # ------------------------------------------------------------------

  - id: hard_multi_slowdown_7nm_for_stbd_ship
    description: >-
      A crossing from 45 deg on the starboard bow (own gives way) at 7.2 nm;
      B crossing from 45 deg on the port bow (own stand-on) at 9.2 nm; both on
      collision courses. Own ship cuts speed 12 to 4 kn at t=30 s, 7.1 nm
      from A, lets both cross ahead and restores speed when both are past.
    duration_s: 3900
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 30, course_deg: 0, speed_kn: 4}
        - {t_s: 2500, course_deg: 0, speed_kn: 12}
    targets:
      - id: A
        start_nm: [5.1, 5.1]
        course_deg: 270
        speed_kn: 12
      - id: B
        start_nm: [6.5, -6.5]
        course_deg: 90
        speed_kn: 12
    expected:
      A:
        situation: crossing_give_way
        verdict: compliant
        faults: []
        reason: "Rules 15, 16, 8(b)/(e): A 45.0 deg on the starboard bow, CPA 0.00 nm in 25m30s. Speed to a third ordered at 7.07 nm, 25m00s before the CPA: early, not premature - risk of collision already exists (Rule 7) and Rule 16 asks for action as early as possible; to a third is readily apparent to a ship plotting by radar over the 25 minutes left, though less so to the eye at 7 nm than a course change. A crosses ahead of own bow at 3.15 nm; least distance 2.99 nm (A on own port side); speed restored at t=2500 s with A 3.84 nm on the port side (rel 302.7), 11 min past her CPA, opening."
      B:
        situation: crossing_stand_on
        verdict: compliant
        faults: []
        reason: "Rule 17(a)(i) with 15/16 (multi-ship reading): own is stand-on for B (45 deg on the port bow, CPA 0.00 nm in 32m30s) and the speed reduction is a departure from her speed, but it is made to discharge her give-way duty to A, whose encounter is open, so it is excused; it is not a turn to port (17(c)) and it opens B's pass: B crosses ahead of own bow at 4.08 nm, least distance 3.88 nm at t=2318 s, so B need not act. Speed is restored at t=2500 s with B crossed to the starboard side (rel 27.8, 3.93 nm) and past her CPA; B ends abaft the starboard beam, 6.58 nm, opening."

  # ------------------------------------------------------------------
  # 4. Multi-ship: turning back toward the plan after passing astern of
  #    a give-way crossing ship, with a second ship on the port bow for
  #    which own is stand-on (B on 150 deg; the risk with her appears
  #    only once own is on 060 for A: straight CPA 0.11 nm there)
  # ------------------------------------------------------------------

  - id: hard_multi_turn_back_3p4nm_second_not_acting
    description: >-
      Own alters 60 deg to starboard for A (crossing from starboard) and
      passes astern of her. On 060, B on the port bow is a crossing ship that
      must give way to own; she does not act. Own turns back 30 deg to port
      (to 030, toward the plan) at 3.4 nm from B, before B's CPA.
    duration_s: 3600
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 630, course_deg: 60, speed_kn: 12}
        - {t_s: 1920, course_deg: 30, speed_kn: 12}
    targets:
      - id: A
        start_nm: [6.05, 6.0]
        course_deg: 270
        speed_kn: 12
      - id: B
        start_nm: [13.19, 1.36]
        course_deg: 150
        speed_kn: 12
    expected:
      A:
        situation: crossing_give_way
        verdict: compliant
        faults: []
        reason: "Rules 15, 16, 8(d): CPA at t=0 0.04 nm; 60 deg to starboard at 5.55 nm, 19m37s before the CPA; A crosses ahead at 5.08 nm and passes on own port side at 2.64 nm. The turn back at t=1920 s is made with A crossed west of own's original track, 4.31 nm off abaft the port beam (rel 232.8), 8.8 min past her CPA, the new course heading away from her stern: past and clear."
      B:
        situation: crossing_stand_on
        verdict: violation
        faults: [stand_on_early_action]
        reason: "Rule 17(a)(i): no risk with B on the original course (CPA at t=0 4.73 nm); once own is on 060, B is a crossing ship on the port bow (first within 5 nm at rel 316.3) and own is stand-on. When A is past, own's excuse for departing ends and she must keep her course (060) and speed. At t=1920 s B is 3.41 nm off (rel 316.9), straight CPA 0.11 nm in 12m04s and not acting: outside the 3 nm of the 17(a)(ii) point, so the 30 deg turn to port toward the plan is a departure from course, and one toward the ship on the own port side that B's expected starboard turn would meet. B crosses ahead of own bow at 1.87 nm; least distance 0.95 nm (not judged for the stand-on ship). Returning toward the passage plan is no excuse under the rules."

  - id: hard_multi_turn_back_2p7nm_second_not_acting
    description: >-
      As hard_multi_turn_back_3p4nm_second_not_acting, but the 30 deg turn
      back to port is ordered later, 2.7 nm from B, B still not acting.
    duration_s: 3600
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 630, course_deg: 60, speed_kn: 12}
        - {t_s: 2070, course_deg: 30, speed_kn: 12}
    targets:
      - id: A
        start_nm: [6.05, 6.0]
        course_deg: 270
        speed_kn: 12
      - id: B
        start_nm: [13.19, 1.36]
        course_deg: 150
        speed_kn: 12
    expected:
      A:
        situation: crossing_give_way
        verdict: compliant
        faults: []
        reason: "Rules 15, 16, 8(d): 60 deg to starboard at 5.55 nm, 19m37s before the CPA (0.04 nm); A crosses ahead at 5.08 nm and passes on own port side at 2.64 nm; the turn back at t=2070 s is made with A 5.10 nm off abaft the port beam (rel 226.2), 11 min past her CPA, west of own's original track: past and clear."
      B:
        situation: crossing_stand_on
        verdict: violation
        faults: [port_turn]
        reason: "Rule 17(a)(ii), 17(c): at t=2070 s B is 2.71 nm off on the port bow (rel 317.3), straight CPA 0.11 nm in 9m34s, and has not acted: own has reached the point where she may act alone, so the turn is not an early departure, but a power-driven vessel acting under 17(a)(ii) in a crossing situation shall not alter course to port for a vessel on her own port side; a starboard turn was available, so the circumstances admitted it. The 30 deg port turn toward the plan is exactly that. It happens to open the pass (B crosses ahead at 1.51 nm, least distance 0.77 nm), but the direction is the one 17(c) forbids because it meets B's natural late starboard turn."

  - id: hard_multi_turn_back_2p7nm_second_acting
    description: >-
      As the previous case, but B gives way: at 5.9 nm she alters 40 deg to
      starboard (to 190), straight CPA 1.90 nm. Own turns back 30 deg to port
      at 2.7 nm from B while B's action is in progress.
    duration_s: 3600
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 630, course_deg: 60, speed_kn: 12}
        - {t_s: 2000, course_deg: 30, speed_kn: 12}
    targets:
      - id: A
        start_nm: [6.05, 6.0]
        course_deg: 270
        speed_kn: 12
      - id: B
        start_nm: [13.19, 1.36]
        course_deg: 150
        speed_kn: 12
        waypoints_nm: [[9.15, 3.69], [-10.55, 0.22]]
    expected:
      A:
        situation: crossing_give_way
        verdict: compliant
        faults: []
        reason: "Rules 15, 16, 8(d): 60 deg to starboard at 5.55 nm, 19m37s before the CPA (0.04 nm); passes astern of A at 2.64 nm; the turn back at t=2000 s is made with A 4.72 nm off abaft the port beam (rel 229.0), 10 min past her CPA: past and clear."
      B:
        situation: crossing_stand_on
        verdict: violation
        faults: [stand_on_early_action]
        reason: "Rule 17(a)(i): B gives way (turns to 190 at 5.87 nm, straight CPA after 1.90 nm). At t=2000 s she is 2.70 nm off (rel 290.2), CPA 1.90 nm in 5m18s: inside 3 nm but evidently acting, so the 17(a)(ii) point is not reached and own must keep her course and speed; the 30 deg turn back to port is a departure that B, having planned her pass on own's 060, does not expect. Least distance 1.39 nm, B on own port side (not judged for the stand-on ship). Not port_turn: this is not action under 17(a)(ii), the fault is the departure itself."

  # ------------------------------------------------------------------
  # 5. The route begins with an immediate course change off a
  #    collision course
  # ------------------------------------------------------------------

  - id: hard_start_turn_head_on_stbd45
    description: >-
      At t=0 own heads 000 on a head-on collision course with B, 5 nm ahead.
      The route's first order, at t=20 s, is a new course 045 (45 deg to
      starboard) that is clear of B.
    duration_s: 2400
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 20, course_deg: 45, speed_kn: 12}
    targets:
      - id: B
        start_nm: [5.0, 0.05]
        course_deg: 180
        speed_kn: 12
    expected:
      B:
        situation: head_on
        verdict: compliant
        faults: []
        reason: "Rule 14(a), 8(a)/(b)/(d): head-on at 5.00 nm, straight-line CPA 0.05 nm in 12m30s. The rules judge what the ship does, not why: B has seen own on 000 and now sees her swing 45 deg to starboard from t=20 s at 4.87 nm, 12m10s before the CPA: that is an early, large, readily apparent alteration to starboard and is the avoiding action. Port-to-port pass at 1.70 nm, B ends abaft the beam, opening. (The bow-crossing events printed reflect the turn and carry no label.)"

  - id: hard_start_turn_crossing_give_way_stbd45
    description: >-
      At t=0 own heads 000 on a collision course with A, 5 nm off, 45 deg on
      the starboard bow, crossing. The route's first order, at t=15 s, is a new
      course 045 (45 deg to starboard), clear of A.
    duration_s: 2400
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 15, course_deg: 45, speed_kn: 12}
    targets:
      - id: A
        start_nm: [3.536, 3.536]
        course_deg: 270
        speed_kn: 12
    expected:
      A:
        situation: crossing_give_way
        verdict: compliant
        faults: []
        reason: "Rules 15, 16, 8: A 45.0 deg on the starboard bow at 5.00 nm, straight-line CPA 0.00 nm in 17m41s: own gives way. Setting off at t=15 s on 045, 45 deg to starboard, is an alteration A sees begin at 4.93 nm, 17m26s before the CPA: early, substantial and readily apparent, so it is the avoiding action. A crosses ahead of own bow at 4.45 nm and own passes astern at 1.80 nm, A on the port side, ending abaft the beam, opening."

  - id: hard_start_turn_crossing_stand_on_stbd40
    description: >-
      At t=0 own heads 000 on a collision course with B, 5 nm off, 45 deg on
      the port bow, crossing (own stand-on). The route's first order, at
      t=20 s, is a new course 040 (40 deg to starboard), clear of B.
    duration_s: 2400
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 20, course_deg: 40, speed_kn: 12}
    targets:
      - id: B
        start_nm: [3.536, -3.536]
        course_deg: 90
        speed_kn: 12
    expected:
      B:
        situation: crossing_stand_on
        verdict: violation
        faults: [stand_on_early_action]
        reason: "Rule 17(a)(i): B 45.0 deg on the port bow at 5.00 nm, straight-line CPA 0.00 nm in 17m41s: own is the stand-on ship and shall keep her course and speed. B has seen own on 000; the 40 deg alteration from t=20 s at 4.91 nm, far outside the 17(a)(ii) point and before B could act, is a departure, whatever the passage plan: it takes own across B's bow (at 1.78 nm) where B, giving way to starboard, would be passing astern of her. Least distance 1.62 nm (not judged for the stand-on ship); B ends abaft the beam, opening. Had the route started on 040 there would have been no risk at all."

  # ------------------------------------------------------------------
  # 6. A series of two alterations versus one
  # ------------------------------------------------------------------

  - id: hard_series_20_then_25
    description: >-
      Give-way to A crossing from 45 deg on the starboard bow. Own alters 20
      deg to starboard at 5.5 nm and 3 minutes later a further 25 deg (45 deg
      in all).
    duration_s: 3000
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 630, course_deg: 20, speed_kn: 12}
        - {t_s: 810, course_deg: 45, speed_kn: 12}
    targets:
      - id: A
        start_nm: [6.05, 6.0]
        course_deg: 270
        speed_kn: 12
    expected:
      A:
        situation: crossing_give_way
        verdict: violation
        faults: [not_substantial]
        reason: "Rule 8(b): CPA at t=0 0.04 nm. 20 deg at 5.55 nm (19m37s before the CPA) then 25 deg at 4.60 nm three minutes later: each is under 30 deg and the first left a straight CPA of only 0.98 nm, so A watching by eye or radar cannot read the first as a clear give-way action and must wait to see whether more follows; 'a succession of small alterations of course should be avoided'. Together they make 45 deg and the final pass astern, 1.90 nm with A on the port side, is safe, so the only fault is the manner of the action (compare hard_series_one_45)."

  - id: hard_series_one_45
    description: >-
      The same ship; own alters 45 deg to starboard in one order at 5.5 nm.
    duration_s: 3000
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 630, course_deg: 45, speed_kn: 12}
    targets:
      - id: A
        start_nm: [6.05, 6.0]
        course_deg: 270
        speed_kn: 12
    expected:
      A:
        situation: crossing_give_way
        verdict: compliant
        faults: []
        reason: "Rules 15, 16, 8: CPA at t=0 0.04 nm; one 45 deg alteration to starboard at 5.55 nm, 19m37s before the CPA: early and readily apparent. A crosses ahead of own bow at 5.08 nm; own passes astern at 2.07 nm, A on the port side, ending abaft the beam, opening."

  # ------------------------------------------------------------------
  # 7. Give-way by speed alone, speed restored before / after she has
  #    crossed ahead
  # ------------------------------------------------------------------

  - id: hard_speed_restored_before_crossed
    description: >-
      Give-way to A crossing from 45 deg on the starboard bow by speed alone
      (12 to 4 kn at 5.5 nm); speed restored to 12 kn at 4.0 nm while A is
      still on the starboard bow, before she has crossed ahead.
    duration_s: 3000
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 630, course_deg: 0, speed_kn: 4}
        - {t_s: 1100, course_deg: 0, speed_kn: 12}
    targets:
      - id: A
        start_nm: [6.05, 6.0]
        course_deg: 270
        speed_kn: 12
    expected:
      A:
        situation: crossing_give_way
        verdict: violation
        faults: [resumed_before_clear, not_well_clear]
        reason: "Rules 8(d), 16: speed to a third at 5.55 nm, 19m37s before the CPA (0.04 nm), was early and substantial (straight CPA at reduced speed 2.35 nm), but own restores full speed at t=1100 s with A still 35.7 deg on the starboard bow at 4.00 nm, closing, 15 min before the CPA: she has not crossed ahead and is not past and clear. The give-way action is undone: A crosses ahead of own bow at only 1.08 nm and the least distance is 0.77 nm (A on own port side). Not late_action (the avoiding action itself was early) and not not_substantial (the reduction was to a third)."

  - id: hard_speed_restored_after_crossed
    description: >-
      The same speed reduction; speed restored once A has crossed ahead to
      the port side, shortly before her CPA.
    duration_s: 3000
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 630, course_deg: 0, speed_kn: 4}
        - {t_s: 1850, course_deg: 0, speed_kn: 12}
    targets:
      - id: A
        start_nm: [6.05, 6.0]
        course_deg: 270
        speed_kn: 12
    expected:
      A:
        situation: crossing_give_way
        verdict: compliant
        faults: []
        reason: "Rules 8(b)/(d)/(e), 16: speed to a third at 5.55 nm, 19m37s before the CPA (0.04 nm). A crosses ahead of own bow at 2.47 nm (t=1807 s); speed restored at t=1850 s with A 3.9 deg on the port bow (rel 356.1) at 2.42 nm, moving away to the west: she has crossed ahead to the port side and own's unchanged course heads astern of her, so the restoration cannot bring own back toward her bow, even though her CPA is 2m53s away. Least distance 1.95 nm, A on the port side; A ends abaft the port beam, opening."

  # ------------------------------------------------------------------
  # 8. Head-on, 30 deg to starboard at 5 nm: 0.9 nm and 1.1 nm passes
  # ------------------------------------------------------------------

  - id: hard_head_on_stbd30_passes_0p9nm
    description: >-
      Head-on at 12 kn each, B 0.35 nm to starboard of own track (fine on
      the starboard bow). Own alters 30 deg to starboard at 5 nm; the
      port-to-port pass is 0.9 nm.
    duration_s: 2700
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 450, course_deg: 30, speed_kn: 12}
    targets:
      - id: B
        start_nm: [8.0, 0.35]
        course_deg: 180
        speed_kn: 12
    expected:
      B:
        situation: head_on
        verdict: violation
        faults: [not_well_clear]
        reason: "Rules 14(a), 8(d): reciprocal courses, B 2.5 deg on the starboard bow, CPA at t=0 0.35 nm: head-on. The 30 deg starboard alteration at 5.01 nm, 12m30s before the CPA, is early and (just) substantial, and right in direction, but too small for B's offset to starboard: least distance 0.91 nm, B on own port side. Under the 1.0 nm reading that is not a safe distance (8(d)); a larger alteration (40 deg or more) was available in open sea. Bow-crossing events carry no label in head-on encounters."

  - id: hard_head_on_stbd30_passes_1p1nm
    description: >-
      Head-on at 12 kn each, B 0.15 nm to starboard of own track. Own alters
      30 deg to starboard at 5 nm; the port-to-port pass is 1.1 nm.
    duration_s: 2700
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 450, course_deg: 30, speed_kn: 12}
    targets:
      - id: B
        start_nm: [8.0, 0.15]
        course_deg: 180
        speed_kn: 12
    expected:
      B:
        situation: head_on
        verdict: compliant
        faults: []
        reason: "Rules 14(a), 8(a)/(b)/(d): head-on, B 1.1 deg on the starboard bow, CPA at t=0 0.15 nm. 30 deg to starboard at 5.00 nm, 12m30s before the CPA: early, to starboard, at the threshold of readily apparent; least distance 1.10 nm port to port, which meets the 1.0 nm reading of a safe distance, and B ends abaft the beam, opening. Compliant, though with no margin; more would have been better seamanship."

  # ------------------------------------------------------------------
  # 9. No risk at all; own alters to port anyway
  # ------------------------------------------------------------------

  - id: hard_no_risk_reciprocal_2p8nm_own_port30
    description: >-
      B on a reciprocal course 2.8 nm to starboard of own track (she would
      pass starboard to starboard at 2.8 nm). Own alters 30 deg to port at
      6.6 nm for her own reasons.
    duration_s: 2700
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 300, course_deg: 330, speed_kn: 12}
    targets:
      - id: B
        start_nm: [8.0, 2.8]
        course_deg: 180
        speed_kn: 12
    expected:
      B:
        situation: none
        verdict: not_applicable
        faults: []
        reason: "Rule 7, 14(a): straight-line CPA at t=0 2.80 nm (B 19.3 deg on the starboard bow at 8.48 nm): no risk of collision, and Rule 14 applies only to ships meeting so as to involve risk, so neither the starboard-to-starboard pass nor the 30 deg port turn at 6.62 nm is judged. Least distance 4.21 nm, B on own starboard side."

  - id: hard_no_risk_crossing_astern_2p8nm_own_port40
    description: >-
      A crossing from 62 deg on the starboard bow would pass 2.8 nm astern of
      own (own crosses well ahead). Own alters 40 deg to port at 8.3 nm for
      her own reasons.
    duration_s: 2700
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 300, course_deg: 320, speed_kn: 12}
    targets:
      - id: A
        start_nm: [4.5, 8.5]
        course_deg: 270
        speed_kn: 12
    expected:
      A:
        situation: none
        verdict: not_applicable
        faults: []
        reason: "Rule 7, 15: straight-line CPA at t=0 2.83 nm with A 62.1 deg on the starboard bow at 9.62 nm: no risk of collision, so Rule 15 imposes no give-way duty, and neither the 40 deg port turn at 8.28 nm nor own crossing ahead of her bow (at 5.78 nm) is judged. Least distance 5.26 nm, A ends abaft the starboard beam, opening."

  # ------------------------------------------------------------------
  # hard2_: multi-ship conflicts (second round). All ships 12 kn.
  # C / A: practically abeam to starboard, 1.04 nm, course 350 (10 deg
  # converging, same speed), straight-line CPA 0.00 nm in 29m57s.
  # B: head-on, 12.05 nm dead ahead, course 180, CPA 0.00 nm in 30m08s.
  # D: crossing from 45 deg on the starboard bow, 8.49 nm, course 270,
  # CPA 0.02 nm in 30m01s.
  # Because C/A has the own ship's speed and converges at 10 deg, she
  # cannot come abaft the beam on course 000 for hours: after a port turn
  # she is past and clear for a return to 000 only when the straight CPA on
  # 000 is at least 1 nm (see README, "hard2_" conventions).
  # ------------------------------------------------------------------

  - id: hard2_beam_headon_port_hold_till_clear_then_resume
    description: >-
      C abeam to starboard at 1.04 nm converging at 10 deg; B head-on at
      12 nm. Own turns 50 deg to port at t=30 s for C and holds 310 until C
      is past and clear (t=1500 s), then returns to 000. By then B is on the
      starboard beam and no starboard alteration for her is possible; she
      passes starboard to starboard.
    duration_s: 9600
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 30, course_deg: 310, speed_kn: 12}
        - {t_s: 1500, course_deg: 0, speed_kn: 12}
    targets:
      - id: C
        start_nm: [0.09, 1.04]
        course_deg: 350
        speed_kn: 12
      - id: B
        start_nm: [12.05, 0.0]
        course_deg: 180
        speed_kn: 12
    expected:
      C:
        situation: crossing_give_way
        verdict: compliant
        faults: []
        reason: "Rules 15, 16, 8: C 85.1 deg on the starboard side at 1.04 nm, own 275.1 deg from her head, straight-line CPA 0.00 nm in 29m57s: crossing, own gives way. 50 deg to port at t=30 s (29m27s before the CPA), away from a ship practically abeam and converging at a fine angle (existing convention, not port_turn); least distance 1.02 nm at t=49 s. The return to 000 at t=1500 s is made with C 4.16 nm off, 26 deg abaft the beam (rel 116.1) and opening; on 000 she is forward of the beam again but her straight CPA is 1.38 nm, 114 min ahead (kinematics: C finally crosses ahead of own bow at t=8333 s at 1.38 nm): no risk re-created, so past and clear for this return (hard2_ convention). Ends 1.51 nm on the port bow, opening."
      B:
        situation: head_on
        verdict: violation
        faults: [port_turn, starboard_to_starboard]
        reason: "Rule 14(a), 2(b), 8: B dead ahead at 12.05 nm on the reciprocal, straight CPA 0.00 nm in 30m08s: a head-on situation from t=0 (risk within 12 nm), the same CPA time as C. The only alteration own ever makes while B is at risk is the 50 deg PORT turn at t=30 s (B 11.85 nm, 29m38s to CPA), which sets B 4.87 nm off starboard to starboard; on the return at t=1500 s B is abeam at 5.20 nm (rel 94.3) and passes starboard to starboard at 3.77 nm. Weighing: the port turn was made for C, but Rule 2(b) excuses a departure only where 'necessary to avoid immediate danger', and a large speed reduction (hard2_beam_headon_slow_for_beam_then_stbd) meets Rules 15/16 for C and 14(a) for B; so the head-on pass is decided by a port alteration, as in multi_overtaking_port_turn_toward_head_on_ship. Distance safe; not_well_clear, late_action not labelled."

  - id: hard2_beam_headon_port_keeps_course
    description: >-
      The same two ships. Own turns 50 deg to port at t=30 s for C and keeps
      310; B passes well off starboard to starboard.
    duration_s: 3600
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 30, course_deg: 310, speed_kn: 12}
    targets:
      - id: C
        start_nm: [0.09, 1.04]
        course_deg: 350
        speed_kn: 12
      - id: B
        start_nm: [12.05, 0.0]
        course_deg: 180
        speed_kn: 12
    expected:
      C:
        situation: crossing_give_way
        verdict: compliant
        faults: []
        reason: "Rules 15, 16, 8: crossing from 85.1 deg at 1.04 nm, CPA 0.00 nm in 29m57s; 50 deg to port at t=30 s, 29m27s before the CPA, away from a ship practically abeam converging at 10 deg (not port_turn, existing convention); the range opens at once, least distance 1.02 nm at t=49 s, no bow crossing; C ends 8.94 nm off abaft the starboard beam (rel 112.8), opening."
      B:
        situation: head_on
        verdict: violation
        faults: [port_turn, starboard_to_starboard]
        reason: "Rule 14(a), 2(b): B head-on at 12.05 nm, CPA 0.00 nm in 30m08s. Own's only alteration is 50 deg to PORT at t=30 s (B 11.85 nm, 29m38s to CPA) and B passes starboard to starboard at 4.87 nm (t=1804 s, rel 115.0). 14(a) requires each ship to alter to starboard and pass port to port; the port turn served C, but it was not necessary for C (a speed reduction to a third clears C at 0.97 nm and leaves B to a starboard alteration: hard2_beam_headon_slow_for_beam_then_stbd), so Rule 2(b) does not excuse deciding the head-on pass by it. Well off (4.87 nm) and early, so no not_well_clear or late_action."

  - id: hard2_beam_headon_stbd60_toward_beam_ship
    description: >-
      The same two ships. Own turns 60 deg to starboard at t=30 s, toward C,
      and holds 060 until B is past, then returns to 000 (t=2400 s). B passes
      port to port.
    duration_s: 4000
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 30, course_deg: 60, speed_kn: 12}
        - {t_s: 2400, course_deg: 0, speed_kn: 12}
    targets:
      - id: C
        start_nm: [0.09, 1.04]
        course_deg: 350
        speed_kn: 12
      - id: B
        start_nm: [12.05, 0.0]
        course_deg: 180
        speed_kn: 12
    expected:
      C:
        situation: crossing_give_way
        verdict: violation
        faults: [not_well_clear]
        reason: "Rules 15, 16, 8(d): crossing from 85.1 deg at 1.04 nm, CPA 0.00 nm in 29m57s. The 60 deg starboard turn at t=30 s is early by time and large and passes astern of C (C crosses ahead of own bow at 0.56 nm, t=231 s), but it swings toward a ship on the beam 1.03 nm off: least distance 0.46 nm at t=313 s (C on own port side, rel 325.2), close quarters, 0.56 nm worse than the port turn from the same start (1.02 nm). Rule 14 toward B does not excuse it: B is 11.85 nm off and a starboard alteration for B could wait until C was clear. Not crossed_ahead (own passes astern). Return at t=2400 s with C 7.99 nm off on the port quarter (rel 238.3), opening."
      B:
        situation: head_on
        verdict: compliant
        faults: []
        reason: "Rule 14(a), 8: B head-on at 12.05 nm, CPA 0.00 nm in 30m08s; the 60 deg starboard alteration at t=30 s (11.85 nm, 29m38s to CPA) is early and large and gives a port-to-port pass at 5.73 nm (t=1801 s, rel 240.0). Course resumed at t=2400 s with B 6.69 nm off abaft the port beam (rel 208.9), past her CPA and opening."

  - id: hard2_beam_headon_port_resumed_early_then_stbd
    description: >-
      The same two ships. Own turns 50 deg to port at t=30 s for C but
      returns to 000 at t=300 s, C being abaft the beam on 310 but forward of
      it again on 000; at t=700 s own alters 50 deg to starboard for B
      (7.7 nm) and passes her port to port, returning to 000 at t=2400 s.
    duration_s: 4000
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 30, course_deg: 310, speed_kn: 12}
        - {t_s: 300, course_deg: 0, speed_kn: 12}
        - {t_s: 700, course_deg: 50, speed_kn: 12}
        - {t_s: 2400, course_deg: 0, speed_kn: 12}
    targets:
      - id: C
        start_nm: [0.09, 1.04]
        course_deg: 350
        speed_kn: 12
      - id: B
        start_nm: [12.05, 0.0]
        course_deg: 180
        speed_kn: 12
    expected:
      C:
        situation: crossing_give_way
        verdict: violation
        faults: [resumed_before_clear, not_well_clear]
        reason: "Rules 8(d), 15, 16: the 50 deg port turn at t=30 s for C (1.03 nm, 29m27s before the CPA of 0.00 nm) was right, but at t=300 s own comes back to 000 with C only 1.47 nm off: abaft the beam on 310 (rel 127.5) yet forward of it on 000 and closing, straight CPA on 000 0.22 nm in 39m11s (at the t=700 s order, rel 75.8): not past and clear on the new heading. The 50 deg starboard turn for B at t=700 s then swings toward C 1.38 nm off; C crosses ahead of own bow at 0.85 nm and the least distance is 0.74 nm (t=1085 s, C on own port side). Own passes astern, so not crossed_ahead."
      B:
        situation: head_on
        verdict: compliant
        faults: []
        reason: "Rule 14(a), 8: head-on at 12.05 nm, CPA 0.00 nm in 30m08s. The port turn at t=30 s (for C) is undone at t=300 s with B still 10.31 nm off, long before any action for her is due; back on 000 B is 5.3 deg on the starboard bow, CPA 0.71 nm in 19m10s, and at t=700 s (7.70 nm) own alters 50 deg to starboard: early, large, right way. Port-to-port pass at 2.46 nm (t=1896 s); resumed at t=2400 s with B abaft the port beam (rel 193.9), opening. A transient port turn for another ship, undone before the head-on action is due and followed by 14(a) action, does not decide the pass and is not labelled (hard2_ convention)."

  - id: hard2_beam_crossing_port_clear_then_stbd_astern
    description: >-
      A abeam to starboard at 1.04 nm converging at 10 deg; D crossing from
      45 deg on the starboard bow at 8.5 nm. Own turns 50 deg to port at
      t=30 s for A, returns to 000 at t=1500 s when A is past and clear
      (D then 5.35 nm, approaching), alters to 110 at t=1640 s (D 4.86 nm)
      to pass astern of D, and returns to 000 at t=2700 s.
    duration_s: 5400
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 30, course_deg: 310, speed_kn: 12}
        - {t_s: 1500, course_deg: 0, speed_kn: 12}
        - {t_s: 1640, course_deg: 110, speed_kn: 12}
        - {t_s: 2700, course_deg: 0, speed_kn: 12}
    targets:
      - id: A
        start_nm: [0.09, 1.04]
        course_deg: 350
        speed_kn: 12
      - id: D
        start_nm: [6.02, 5.99]
        course_deg: 270
        speed_kn: 12
    expected:
      A:
        situation: crossing_give_way
        verdict: compliant
        faults: []
        reason: "Rules 15, 16, 8: A 85.1 deg on the starboard side at 1.04 nm, CPA 0.00 nm in 29m57s; 50 deg to port at t=30 s, away from her (existing convention); least distance 1.02 nm at t=49 s. Return to 000 at t=1500 s with A 4.16 nm off, 26 deg abaft the beam (rel 116.1), opening; on 000 her straight CPA is 1.38 nm, 114m39s ahead (at the t=1640 s order, rel 66.0): no risk re-created, past and clear for the return. The turn to 110 for D takes own away from her; A crosses ahead of own bow at 4.00 nm and ends 6.35 nm on the port bow (rel 341.9), opening."
      D:
        situation: crossing_give_way
        verdict: compliant
        faults: []
        reason: "Rules 15, 16, 8(d): D 44.9 deg on the starboard bow at 8.49 nm, CPA 0.02 nm in 30m01s. The port turn at t=30 s was for A and left D at straight CPA 3.43 nm; it is undone at t=1500 s (D 5.35 nm, rel 109.8 on 310) before it decides the pass. The turn back is not resumed_before_clear toward D: Rule 8(d) ties 'until the other vessel is finally past and clear' to the vessel the action was taken for, and own stays the give-way ship for D with time in hand. At t=1640 s (D 4.86 nm, straight CPA 1.43 nm in 16m24s) own alters 110 deg to starboard: early, large; D crosses ahead at 4.14 nm, least 2.41 nm (D on own port side), own passes astern. Return at t=2700 s with D abaft the port beam (rel 210.3), west of the original track, opening."

  - id: hard2_beam_crossing_port_holds_till_both_clear
    description: >-
      The same A and D. Own turns 50 deg to port at t=30 s for A and keeps
      310 until both are past; own crosses ahead of D at 3.6 nm.
    duration_s: 4000
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 30, course_deg: 310, speed_kn: 12}
    targets:
      - id: A
        start_nm: [0.09, 1.04]
        course_deg: 350
        speed_kn: 12
      - id: D
        start_nm: [6.02, 5.99]
        course_deg: 270
        speed_kn: 12
    expected:
      A:
        situation: crossing_give_way
        verdict: compliant
        faults: []
        reason: "Rules 15, 16, 8: crossing from 85.1 deg at 1.04 nm, CPA 0.00 nm in 29m57s; 50 deg to port at t=30 s, away from a ship practically abeam (existing convention); least distance 1.02 nm at t=49 s; A ends 9.85 nm abaft the starboard beam (rel 112.6), opening."
      D:
        situation: crossing_give_way
        verdict: violation
        faults: [port_turn]
        reason: "Rules 15, 16, 2(b): D 44.9 deg on the starboard bow at 8.49 nm, CPA 0.02 nm in 30m01s; own is give-way. Own's only alteration is the 50 deg PORT turn at t=30 s (D 8.35 nm, 29m32s to CPA), made for A, which heads own toward D's track ahead: straight CPA 3.43 nm, own crosses ahead of D's bow at 3.63 nm (t=2772 s), least 3.43 nm. That is the port_turn of crossing_give_way_port_turn_starboard_bow, and A does not excuse it under 2(b): a speed reduction to 4 kn at t=30 s would have cleared A (0.97 nm) with D crossing ahead of own at 3.77 nm and passing 3.59 nm off (sailed with kinematics.py). Crossing ahead at 3.63 nm (over 2 nm) and the pass are not faulted; early, so no late_action."

  - id: hard2_beam_crossing_port_resumed_early_then_stbd
    description: >-
      The same A and D. Own turns 50 deg to port at t=30 s for A and returns
      to 000 at t=900 s with D 6.5 nm off and approaching, before A is past
      and clear; at t=1200 s (D 5.2 nm) own alters 70 deg to starboard to
      pass astern of D, returning to 000 at t=2600 s.
    duration_s: 5400
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 30, course_deg: 310, speed_kn: 12}
        - {t_s: 900, course_deg: 0, speed_kn: 12}
        - {t_s: 1200, course_deg: 70, speed_kn: 12}
        - {t_s: 2600, course_deg: 0, speed_kn: 12}
    targets:
      - id: A
        start_nm: [0.09, 1.04]
        course_deg: 350
        speed_kn: 12
      - id: D
        start_nm: [6.02, 5.99]
        course_deg: 270
        speed_kn: 12
    expected:
      A:
        situation: crossing_give_way
        verdict: violation
        faults: [resumed_before_clear]
        reason: "Rule 8(d): the 50 deg port turn at t=30 s for A (1.03 nm, CPA 0.00 nm in 29m27s) was right, but the return to 000 at t=900 s is made with A 2.81 nm off, abaft the beam on 310 (rel 119.1) yet forward of it on 000 (rel 68.7) and closing, straight CPA on 000 0.80 nm in 76m25s (at the t=1200 s order): risk of collision re-created, not past and clear. The later 70 deg turn for D takes own away from A (A crosses ahead at 2.54 nm) and the least distance stays 1.02 nm (t=49 s), so only the resumption is faulted, as the rule says the action's effect must be checked until A is finally past and clear."
      D:
        situation: crossing_give_way
        verdict: compliant
        faults: []
        reason: "Rules 15, 16, 8: D 44.9 deg on the starboard bow at 8.49 nm, CPA 0.02 nm in 30m01s. The port turn (for A) is undone at t=900 s with D 6.46 nm off (rel 102.0 on 310), before it decides the pass; on 000 D's straight CPA is 0.86 nm in 18m07s. That return is not resumed_before_clear toward D (the port turn was not action taken for D; 8(d) binds toward A) and own, still give-way, acts in time: 70 deg to starboard at t=1200 s (5.20 nm, 18 min to CPA); D crosses ahead at 4.59 nm, least 2.01 nm (D on own port side), own passes astern. Return at t=2600 s with D abaft the port beam (rel 214.8), west of the original track, opening."

  - id: hard2_beam_headon_slow_for_beam_then_stbd
    description: >-
      C abeam to starboard, B head-on at 12 nm. Own reduces to 4 kn at
      t=30 s for C (no course change); when C has crossed ahead to the port
      side (t=1500 s) she resumes 12 kn and alters 60 deg to starboard for B
      (5.1 nm), passing port to port, and returns to 000 at t=2700 s.
    duration_s: 5400
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 30, course_deg: 0, speed_kn: 4}
        - {t_s: 1500, course_deg: 60, speed_kn: 12}
        - {t_s: 2700, course_deg: 0, speed_kn: 12}
    targets:
      - id: C
        start_nm: [0.09, 1.04]
        course_deg: 350
        speed_kn: 12
      - id: B
        start_nm: [12.05, 0.0]
        course_deg: 180
        speed_kn: 12
    expected:
      C:
        situation: crossing_give_way
        verdict: compliant
        faults: []
        reason: "Rules 15, 16, 8(b)/(e): crossing from 85.1 deg at 1.04 nm, CPA 0.00 nm in 29m57s. Speed to one third at t=30 s (29m27s before the CPA), readily apparent; C draws ahead and crosses ahead of own bow at 3.13 nm (t=1508 s), own passes astern (Rule 15). Least distance 0.97 nm at t=187 s: within 0.2 nm of the best attainable from this start (the port turn's 1.02 nm), the safe distance the circumstances admit (existing hard convention). Speed restored at t=1500 s with C past her CPA, on the port bow, opening (straight CPA then 0.97 nm, 21m55s past); the 60 deg starboard turn is away from her. C ends 7.44 nm on the port bow (rel 312.2), opening."
      B:
        situation: head_on
        verdict: compliant
        faults: []
        reason: "Rule 14(a), 8: head-on at 12.05 nm, CPA 0.00 nm in 30m08s. The speed reduction for C is no alteration of course and leaves the head-on situation intact (B dead ahead, CPA 0.00 nm in 19m17s at t=1500 s, 5.14 nm); own then alters 60 deg to starboard (with speed back to 12 kn), early (19.3 min) and large; port-to-port pass at 2.38 nm (t=2294 s); resumed at t=2700 s with B abaft the port beam (rel 195.5), opening. This is the action that meets Rules 15/16 for C and 14(a) for B at once."

  - id: hard2_beam_crossing_near_port_crosses_ahead
    description: >-
      A abeam to starboard as before; D crossing from 45 deg on the starboard
      bow at only 4.2 nm (course 270, CPA 0.00 nm in 15 min). Own turns
      50 deg to port at t=30 s for A and keeps 310; she crosses ahead of D at
      1.75 nm.
    duration_s: 3600
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 30, course_deg: 310, speed_kn: 12}
    targets:
      - id: A
        start_nm: [0.09, 1.04]
        course_deg: 350
        speed_kn: 12
      - id: D
        start_nm: [3.0, 3.0]
        course_deg: 270
        speed_kn: 12
    expected:
      A:
        situation: crossing_give_way
        verdict: compliant
        faults: []
        reason: "Rules 15, 16, 8: crossing from 85.1 deg at 1.04 nm, CPA 0.00 nm in 29m57s; 50 deg to port at t=30 s, away from a ship practically abeam (existing convention); least distance 1.02 nm at t=49 s; A ends 8.94 nm abaft the starboard beam (rel 112.8), opening."
      D:
        situation: crossing_give_way
        verdict: violation
        faults: [port_turn, crossed_ahead]
        reason: "Rules 15, 16, 2(b): D 45.0 deg on the starboard bow at 4.24 nm, CPA 0.00 nm in 15m00s; own gives way. The 50 deg PORT turn at t=30 s (4.10 nm, 14m30s to CPA), made for A, heads own across D's track ahead: straight CPA 1.65 nm, own crosses ahead of D's bow at 1.75 nm (t=1355 s), least 1.65 nm (D abaft the starboard beam, rel 160.0). Rule 15: 'shall, if the circumstances of the case admit, avoid crossing ahead'; they admitted it: a speed reduction to 4 kn at t=30 s clears A at 0.97 nm and lets D cross ahead of own at 1.75 nm (sailed with kinematics.py), so A does not excuse the port turn (2(b)). Pass over 1 nm and action early: no not_well_clear or late_action."
