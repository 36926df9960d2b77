# COLREGs restricted-visibility label corpus (see README.md in this folder).
# Written from the text of COLREGs 1972 (as amended), Rule 19 with Rules 8
# and 6, independently of the route-evaluation program it is meant to test.
# Every case is in fog: each ship detects the other by radar alone, none in
# sight of another. Coordinates [north_nm, east_nm]; courses deg true; times
# s from t = 0. Numbers in the reasons come from
#   python3 kinematics.py --file restricted_visibility.yaml

cases:

  # ------------------------------------------------------------------
  # Contact forward of the beam (19(d)(i))
  # ------------------------------------------------------------------

  - id: rv_fine_stbd_bow_stbd40
    description: >-
      Fog. A radar contact fine on the starboard bow on a nearly reciprocal
      course, 12 kn each, CPA 0.5 nm. Own ship alters 40 deg to starboard at
      6.4 nm and holds the new course; the contact passes down her port side.
    visibility: restricted
    duration_s: 2700
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 540, course_deg: 40, speed_kn: 12}
    targets:
      - id: B
        start_nm: [10.0, 0.5]
        course_deg: 180
        speed_kn: 12
    expected:
      B:
        situation: restricted_visibility
        verdict: compliant
        faults: []
        reason: "Rule 19(d), 8(a)-(d): CPA at t=0 0.50 nm, risk of collision. At 6.42 nm, 16.0 min before the CPA, with B 4.5 deg on the starboard bow (forward of the beam), own alters 40 deg to STARBOARD: early, large, not to port, so 19(d)(i) is kept even though the turn is to the side B bears on. Straight CPA after the turn 1.63 nm; least distance 1.63 nm, B on own port side; when the range first closes to 2 nm the CPA is already 1.63 nm."

  - id: rv_fine_stbd_bow_port40
    description: >-
      The same encounter; own ship alters 40 deg to PORT at 6.4 nm and holds
      the new course; the contact passes down her starboard side at a good
      distance.
    visibility: restricted
    duration_s: 2700
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 540, course_deg: 320, speed_kn: 12}
    targets:
      - id: B
        start_nm: [10.0, 0.5]
        course_deg: 180
        speed_kn: 12
    expected:
      B:
        situation: restricted_visibility
        verdict: violation
        faults: [port_turn]
        reason: "Rule 19(d)(i): at 6.42 nm, 16.0 min before the CPA (0.50 nm), own alters 40 deg to PORT for B 4.5 deg on the starboard bow, forward of the beam and not a vessel being overtaken. Early and large, and the least distance is 2.57 nm (B on own starboard side), so only the direction is wrong."

  - id: rv_port_bow_crossing_stbd60
    description: >-
      Fog. A contact 45 deg on the port bow crossing from port on a steady
      bearing (collision course), 12 kn each. In sight of one another own ship
      would be the stand-on ship; in fog there is none, and she alters 60 deg
      to starboard at 5.7 nm and holds it.
    visibility: restricted
    duration_s: 4200
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 600, course_deg: 60, speed_kn: 12}
    targets:
      - id: B
        start_nm: [6.0, -6.0]
        course_deg: 90
        speed_kn: 12
    expected:
      B:
        situation: restricted_visibility
        verdict: compliant
        faults: []
        reason: "Rule 19(d)(i), 19(a): Rules 15 and 17 do not apply in restricted visibility, so own must act although B is on her port side. At 5.66 nm, 20.0 min before the CPA (0.00 nm), with B 45.0 deg on the port bow, own alters 60 deg to starboard, away from B and not to port. Straight CPA after the turn 2.71 nm; least distance 2.71 nm, B on own port quarter (rel 195); own ends up crossing 2.80 nm ahead of B's bow; never within 2 nm."

  - id: rv_port_bow_crossing_port40
    description: >-
      The same crossing from port; own ship alters 40 deg to PORT at 5.7 nm
      (toward the contact's side, as if to pass under her stern) and holds it.
    visibility: restricted
    duration_s: 3000
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 600, course_deg: 320, speed_kn: 12}
    targets:
      - id: B
        start_nm: [6.0, -6.0]
        course_deg: 90
        speed_kn: 12
    expected:
      B:
        situation: restricted_visibility
        verdict: violation
        faults: [port_turn]
        reason: "Rule 19(d)(i): at 5.66 nm, 20.0 min before the CPA (0.00 nm), own alters 40 deg to PORT for B 45.0 deg on the port bow, forward of the beam, not a vessel being overtaken. B crosses ahead of own at 4.33 nm and the least distance is 1.86 nm (B on own starboard side): early, large and safe in distance, but the forbidden direction."

  # ------------------------------------------------------------------
  # Contact abeam or abaft the beam (19(d)(ii))
  # ------------------------------------------------------------------

  - id: rv_stbd_quarter_turns_toward
    description: >-
      Fog. Own ship at 10 kn is being overtaken by a contact at 18 kn closing
      from 48 deg abaft the starboard beam on a steady bearing. Own alters 60
      deg to starboard, toward her, at 4.2 nm and holds it.
    visibility: restricted
    duration_s: 3600
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 10}
        - {t_s: 300, course_deg: 60, speed_kn: 10}
    targets:
      - id: B
        start_nm: [-3.73, 3.33]
        course_deg: 340
        speed_kn: 18
    expected:
      B:
        situation: restricted_visibility
        verdict: violation
        faults: [turned_toward, not_well_clear]
        reason: "Rule 19(d)(ii), 8(d): CPA at t=0 0.01 nm. At 4.23 nm, 27.4 min before the CPA, B bears 138.2 deg on the starboard side (48 deg abaft the beam) and own alters 60 deg to STARBOARD, toward her. Early and large, but straight CPA after the turn 0.70 nm; own crosses ahead of B's bow at 1.32 nm and the least distance is 0.70 nm, under 1 nm."

  - id: rv_stbd_quarter_turns_away
    description: >-
      The same overtaking contact on the starboard quarter; own ship alters 40
      deg to port, away from her, at 4.2 nm and holds it.
    visibility: restricted
    duration_s: 3600
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 10}
        - {t_s: 300, course_deg: 320, speed_kn: 10}
    targets:
      - id: B
        start_nm: [-3.73, 3.33]
        course_deg: 340
        speed_kn: 18
    expected:
      B:
        situation: restricted_visibility
        verdict: compliant
        faults: []
        reason: "Rule 19(d)(ii), 8: at 4.23 nm, 27.4 min before the CPA (0.01 nm), B bears 138.2 deg on the starboard side (abaft the beam); own alters 40 deg to port, away from her (19(d)(i) concerns vessels forward of the beam only). Straight CPA after the turn 2.84 nm; least distance 2.84 nm; B draws ahead on own starboard side, opening."

  - id: rv_port_quarter_turns_toward
    description: >-
      Fog. Own ship at 10 kn is being overtaken by a contact at 18 kn closing
      from 48 deg abaft the port beam on a steady bearing. Own alters 60 deg
      to port, toward her, at 4.2 nm and holds it.
    visibility: restricted
    duration_s: 3600
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 10}
        - {t_s: 300, course_deg: 300, speed_kn: 10}
    targets:
      - id: B
        start_nm: [-3.73, -3.33]
        course_deg: 20
        speed_kn: 18
    expected:
      B:
        situation: restricted_visibility
        verdict: violation
        faults: [turned_toward, not_well_clear]
        reason: "Rule 19(d)(ii), 8(d): CPA at t=0 0.01 nm. At 4.23 nm, 27.4 min before the CPA, B bears 221.8 (138.2 deg on the port side, 48 deg abaft the beam) and own alters 60 deg to port, toward her: 19(d)(ii), not 19(d)(i), since B is abaft the beam. Straight CPA after the turn 0.70 nm; own crosses ahead of B's bow at 1.32 nm; least distance 0.70 nm."

  - id: rv_port_quarter_turns_away
    description: >-
      The same overtaking contact on the port quarter; own ship alters 40 deg
      to starboard, away from her, at 4.2 nm and holds it.
    visibility: restricted
    duration_s: 3600
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 10}
        - {t_s: 300, course_deg: 40, speed_kn: 10}
    targets:
      - id: B
        start_nm: [-3.73, -3.33]
        course_deg: 20
        speed_kn: 18
    expected:
      B:
        situation: restricted_visibility
        verdict: compliant
        faults: []
        reason: "Rule 19(d)(ii), 8: at 4.23 nm, 27.4 min before the CPA (0.01 nm), B bears 221.8 (138.2 deg on the port side, abaft the beam); own alters 40 deg to starboard, away from her. Straight CPA after the turn 2.84 nm; least distance 2.84 nm; B draws ahead on own port side, opening."

  # ------------------------------------------------------------------
  # Own ship overtaking (the 19(d)(i) exception)
  # ------------------------------------------------------------------

  - id: rv_overtaking_port_alter
    description: >-
      Fog. Own ship at 16 kn comes up from right astern on a slower contact (8
      kn, same course) 4 nm ahead, CPA 0.2 nm. Own alters 40 deg to port at
      3.3 nm to pass her and holds the new course.
    visibility: restricted
    duration_s: 3600
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 16}
        - {t_s: 300, course_deg: 320, speed_kn: 16}
    targets:
      - id: B
        start_nm: [4.0, 0.2]
        course_deg: 0
        speed_kn: 8
    expected:
      B:
        situation: restricted_visibility
        verdict: compliant
        faults: []
        reason: "Rule 19(d)(i) exception: at 3.34 nm, 25.0 min before the CPA (0.20 nm), B is 3.4 deg on the starboard bow and own bears 183.4 deg from B's heading, i.e. own is coming up on her from far more than 22.5 deg abaft her beam: B is a vessel being overtaken, so the 40 deg PORT alteration is not a 19(d)(i) fault. Straight CPA after the turn 3.06 nm; least distance 3.06 nm; B ends abaft own starboard beam, opening."

  - id: rv_overtaking_resumed_before_clear
    description: >-
      The same overtaking; own alters 40 deg to port at 3.3 nm but comes
      straight back to her original course 2.5 minutes later, with the slower
      contact still on her starboard bow, and overtakes her close aboard.
    visibility: restricted
    duration_s: 3600
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 16}
        - {t_s: 300, course_deg: 320, speed_kn: 16}
        - {t_s: 450, course_deg: 0, speed_kn: 16}
    targets:
      - id: B
        start_nm: [4.0, 0.2]
        course_deg: 0
        speed_kn: 8
    expected:
      B:
        situation: restricted_visibility
        verdict: violation
        faults: [resumed_before_clear, not_well_clear]
        reason: "Rule 8(d), 19(d): the 40 deg port alteration at 3.34 nm (25.0 min to CPA, B being overtaken) gave a CPA of 3.06 nm, but at t=450 s own comes back to 000, her original course, with B 49.5 deg on the starboard bow at 3.14 nm: forward of the beam, closing, not past and clear. Straight CPA after the turn back 0.64 nm; least distance 0.64 nm (B abeam to starboard). The turn back is to starboard for a vessel forward of the beam, so not 19(d)(i) or (ii)."

  # ------------------------------------------------------------------
  # No action, late action, small action
  # ------------------------------------------------------------------

  - id: rv_head_on_no_action
    description: >-
      Fog. A contact nearly ahead on a reciprocal course, CPA 0.3 nm, 12 kn
      each. Own ship holds her course and speed throughout.
    visibility: restricted
    duration_s: 2400
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
    targets:
      - id: B
        start_nm: [10.0, 0.3]
        course_deg: 180
        speed_kn: 12
    expected:
      B:
        situation: restricted_visibility
        verdict: violation
        faults: [not_substantial, not_well_clear]
        reason: "Rule 19(d), 8: CPA at t=0 0.30 nm, 25.0 min ahead; own takes no avoiding action at all (no course change, no speed reduction); when the range closes to 2 nm the CPA is still 0.30 nm; least distance 0.30 nm, B on own starboard side. No action is not readily apparent (not_substantial) and the pass is under 1 nm; there is no action to be late."

  - id: rv_late_alteration_1p5nm
    description: >-
      Fog. A contact nearly ahead on a reciprocal course, 12 kn each. Own ship
      holds on until 1.5 nm, then alters 60 deg to starboard.
    visibility: restricted
    duration_s: 2400
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 1275, course_deg: 60, speed_kn: 12}
    targets:
      - id: B
        start_nm: [10.0, -0.1]
        course_deg: 180
        speed_kn: 12
    expected:
      B:
        situation: restricted_visibility
        verdict: violation
        faults: [late_action, not_well_clear]
        reason: "Rule 19(d) (ample time), 8(a), 8(d): the alteration is ordered at 1.50 nm with B 3.8 deg on the port bow and the CPA (0.10 nm) only 3.7 min away, far under 8 min. 60 deg is large and to starboard, but the turn is still under way as the ships close: least distance 0.64 nm, B on own port side."

  - id: rv_alteration_15deg
    description: >-
      Fog. A contact dead ahead on a reciprocal course, 12 kn each. Own ship
      alters only 15 deg to starboard at 6 nm and holds it.
    visibility: restricted
    duration_s: 2400
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 600, course_deg: 15, speed_kn: 12}
    targets:
      - id: B
        start_nm: [10.0, 0.05]
        course_deg: 180
        speed_kn: 12
    expected:
      B:
        situation: restricted_visibility
        verdict: violation
        faults: [not_substantial, not_well_clear]
        reason: "Rule 8(b), 8(d), 19(d): at 6.00 nm, 15.0 min before the CPA (0.05 nm), B 0.5 deg on the starboard bow, own alters 15 deg to starboard: early and not to port, but under 30 deg and not readily apparent on the other ship's radar. Straight CPA after the turn 0.72 nm; least distance 0.72 nm, B on own port side."

  - id: rv_three_10deg_turns
    description: >-
      Fog. A contact dead ahead on a reciprocal course, 12 kn each. Own ship
      alters 10 deg to starboard three times, at 8.0, 6.8 and 5.7 nm, and
      holds 030.
    visibility: restricted
    duration_s: 2700
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 300, course_deg: 10, speed_kn: 12}
        - {t_s: 480, course_deg: 20, speed_kn: 12}
        - {t_s: 660, course_deg: 30, speed_kn: 12}
    targets:
      - id: B
        start_nm: [10.0, 0.05]
        course_deg: 180
        speed_kn: 12
    expected:
      B:
        situation: restricted_visibility
        verdict: violation
        faults: [not_substantial]
        reason: "Rule 8(b): a succession of small alterations (10 deg each at 8.00, 6.81 and 5.65 nm; straight CPA 0.05, then 0.64, 1.22 and finally 1.70 nm) is to be avoided: no single alteration is readily apparent to a ship observing by radar, although together they make 30 deg. Early (20.0 min before the CPA at the first), all to starboard; the final pass, 1.70 nm with B on own port side, is safe."

  # ------------------------------------------------------------------
  # Speed reductions
  # ------------------------------------------------------------------

  - id: rv_speed_to_third
    description: >-
      Fog. A contact 45 deg on the starboard bow crossing from starboard on a
      steady bearing, 12 kn each. Own ship reduces from 12 to 4 kn at 5.7 nm,
      holds her course, and lets her cross ahead.
    visibility: restricted
    duration_s: 4200
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 600, course_deg: 0, speed_kn: 4}
    targets:
      - id: B
        start_nm: [6.0, 6.0]
        course_deg: 270
        speed_kn: 12
    expected:
      B:
        situation: restricted_visibility
        verdict: compliant
        faults: []
        reason: "Rule 19(d), 8(b), 8(e): at 5.66 nm, 20.0 min before the CPA (0.00 nm), with B 45.0 deg on the starboard bow, own reduces speed to one third (12 to 4 kn), early and readily apparent; no course change. Straight CPA after the reduction 2.36 nm; B crosses ahead at 2.48 nm; least distance 2.36 nm; never within 2 nm."

  - id: rv_speed_to_10kn
    description: >-
      The same crossing from starboard; own ship only eases from 12 to 10 kn
      at 5.7 nm and holds her course.
    visibility: restricted
    duration_s: 4200
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 600, course_deg: 0, speed_kn: 10}
    targets:
      - id: B
        start_nm: [6.0, 6.0]
        course_deg: 270
        speed_kn: 12
    expected:
      B:
        situation: restricted_visibility
        verdict: violation
        faults: [not_substantial, not_well_clear]
        reason: "Rule 8(b), 8(d), 19(d): at 5.66 nm, 20.0 min before the CPA (0.00 nm), own reduces speed to 0.83 of her speed (12 to 10 kn), not to half or less, with no course change: not readily apparent. Straight CPA after it 0.50 nm; B crosses ahead at 0.65 nm; least distance 0.50 nm."

  # ------------------------------------------------------------------
  # Resuming course
  # ------------------------------------------------------------------

  - id: rv_head_on_resumed_port_turn
    description: >-
      Fog. A contact dead ahead on a reciprocal course, 12 kn each. Own ship
      alters 40 deg to starboard at 6.4 nm, then at 4.5 nm, with the contact
      still well forward of the beam on her port bow, comes back to port to
      her original course.
    visibility: restricted
    duration_s: 2700
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 540, course_deg: 40, speed_kn: 12}
        - {t_s: 870, course_deg: 0, speed_kn: 12}
    targets:
      - id: B
        start_nm: [10.0, 0.05]
        course_deg: 180
        speed_kn: 12
    expected:
      B:
        situation: restricted_visibility
        verdict: violation
        faults: [port_turn, resumed_before_clear, not_well_clear]
        reason: "Rule 8(d), 19(d)(i): the 40 deg starboard alteration at 6.40 nm (16.0 min before the CPA of 0.05 nm) was right and gave a CPA of 2.05 nm, but at t=870 s own turns 40 deg to PORT back onto 000 with B 47.4 deg on the port bow at 4.45 nm (forward of the beam, closing, not past and clear). That is an alteration to port for a vessel forward of the beam and a resumption before clear: straight CPA after it 0.66 nm; least distance 0.66 nm, B on own port side."

  # ------------------------------------------------------------------
  # No risk
  # ------------------------------------------------------------------

  - id: rv_no_risk_3nm
    description: >-
      Fog. A contact on a reciprocal course passing 3 nm to starboard. Own
      ship makes a 20 deg alteration to port for her own reasons and comes
      back.
    visibility: restricted
    duration_s: 2700
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 300, course_deg: 340, speed_kn: 12}
        - {t_s: 900, course_deg: 0, speed_kn: 12}
    targets:
      - id: B
        start_nm: [10.0, 3.0]
        course_deg: 180
        speed_kn: 12
    expected:
      B:
        situation: none
        verdict: not_applicable
        faults: []
        reason: "Rule 19(d), 7: straight-line CPA at t=0 3.00 nm, so no close-quarters situation and no risk of collision; 19(d) does not call for avoiding action and its restrictions on turns do not arise (the 20 deg port turn is at 8.54 nm with CPA 3.00 nm; after the return the CPA is 3.68 nm). Least distance 3.68 nm."

  # ------------------------------------------------------------------
  # Two contacts
  # ------------------------------------------------------------------

  - id: rv_two_ships_stbd50
    description: >-
      Fog, two contacts. A: nearly ahead (fine on the port bow) on a
      reciprocal course at 12 kn. B: overtaking at 18 kn from abaft the port
      beam on a steady bearing. Own ship (10 kn) alters 50 deg to starboard at
      6.3 nm from A, away from both, and holds it.
    visibility: restricted
    duration_s: 3600
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 10}
        - {t_s: 600, course_deg: 50, speed_kn: 10}
    targets:
      - id: A
        start_nm: [10.0, -0.3]
        course_deg: 180
        speed_kn: 12
      - id: B
        start_nm: [-3.73, -3.33]
        course_deg: 20
        speed_kn: 18
    expected:
      A:
        situation: restricted_visibility
        verdict: compliant
        faults: []
        reason: "Rule 19(d)(i), 8: at 6.34 nm, 17.3 min before the CPA (0.30 nm), A 2.7 deg on the port bow; a 50 deg alteration to starboard, early and large. Straight CPA after it 2.59 nm; least distance 2.59 nm, A on own port side; never within 2 nm."
      B:
        situation: restricted_visibility
        verdict: compliant
        faults: []
        reason: "Rule 19(d)(ii), 8: at the same order B is at 3.46 nm bearing 221.8 (138.2 deg on the port side, abaft the beam), CPA 0.01 nm in 22.4 min; the starboard alteration is away from her. Straight CPA after it 2.56 nm; least distance 2.56 nm; never within 2 nm."

  - id: rv_two_ships_port50
    description: >-
      The same two contacts; own ship alters 50 deg to port at 6.3 nm from A
      (toward the side of both) and holds it.
    visibility: restricted
    duration_s: 3600
    own:
      start_nm: [0.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 10}
        - {t_s: 600, course_deg: 310, speed_kn: 10}
    targets:
      - id: A
        start_nm: [10.0, -0.3]
        course_deg: 180
        speed_kn: 12
      - id: B
        start_nm: [-3.73, -3.33]
        course_deg: 20
        speed_kn: 18
    expected:
      A:
        situation: restricted_visibility
        verdict: violation
        faults: [port_turn]
        reason: "Rule 19(d)(i): at 6.34 nm, 17.3 min before the CPA (0.30 nm), own alters 50 deg to PORT for A 2.7 deg on the port bow, forward of the beam, not being overtaken. Early and large; straight CPA after it 2.04 nm; least distance 2.04 nm, A on own starboard side."
      B:
        situation: restricted_visibility
        verdict: violation
        faults: [turned_toward, not_well_clear]
        reason: "Rule 19(d)(ii), 8(d): the same 50 deg port alteration is toward B at 3.46 nm bearing 221.8 (138.2 deg on the port side, abaft the beam; CPA 0.01 nm in 22.4 min). Straight CPA after it 0.65 nm; own crosses ahead of B's bow at 1.19 nm; least distance 0.65 nm."
