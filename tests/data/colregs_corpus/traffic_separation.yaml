# COLREGs traffic-separation-scheme label corpus (Rule 10, with Rules 8 and
# 13-17 per target): see the traffic_separation.yaml section of README.md.
# Written from the text of COLREGs 1972 (as amended) Rule 10 and the
# project's readings of its vague terms alone, independently of the
# route-evaluation program it is meant to test. Good visibility. Each case
# has a chart with traffic lanes (convex quadrilaterals [north_nm, east_nm],
# direction_deg = general direction of traffic flow), separation zones and
# optional inshore traffic zones; expected.route is the own ship's conduct
# under Rule 10, the other expected entries are per target as in cases.yaml.
# Numbers in the reasons come from
#   python3 kinematics.py --file traffic_separation.yaml

cases:

  - id: tss_follow_lane_end_to_end
    description: >-
      Own ship joins the northbound lane L_east at its southern
      termination, proceeds along it on 000 at 12 kn, and leaves at its
      northern termination.
    duration_s: 6600
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-1.0, 2.5]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
    targets: []
    expected:
      route:
        verdict: compliant
        faults: []
        reason: "Rule 10(b)(i)/(iii): joins and leaves at the terminations, in the appropriate lane, heading with the flow throughout. Kinematics: L_east t=300-6299 s, in via end, out via end (uses the lane), theta 0.0-0.0, not-along longest run 0.0 min."

  - id: tss_follow_southbound_lane_end_to_end
    description: >-
      Own ship southbound in L_west on 180 at 13 kn from its northern
      termination to its southern one.
    duration_s: 6300
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [21.0, -2.5]
      orders:
        - {t_s: 0, course_deg: 180, speed_kn: 13}
    targets: []
    expected:
      route:
        verdict: compliant
        faults: []
        reason: "Rule 10(b)(i)/(iii): the appropriate lane for a southbound ship, joined and left at its terminations, heading with the flow throughout. Kinematics: L_west t=277-5815 s, in via end, out via end (uses the lane), theta 0.0-0.0, not-along longest run 0.0 min."

  - id: tss_side_join_20deg_near_termination
    description: >-
      Own ship comes up from the south-east outside the scheme on 340
      and joins L_east through its eastern side just north of the
      southern termination, at 20 deg to the flow, then turns to 000 and
      leaves at the northern termination.
    duration_s: 6600
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-1.15, 5.0]
      orders:
        - {t_s: 0, course_deg: 340, speed_kn: 12}
        - {t_s: 660, course_deg: 0, speed_kn: 12}
    targets: []
    expected:
      route:
        verdict: compliant
        faults: []
        reason: "Rule 10(b)(iii): joining from the side at a small angle to the flow is what the rule allows when not at the termination; the approach is south of the scheme's end line for all but about a minute, so it is not a run beside the scheme (10(h) reading). Kinematics: L_east t=439-6385 s, in via side, out via end (uses the lane), theta 0.0-20.0, 20.0 at the side entry, not-along longest run 0.0 min; beside L_east (near_scheme reading) 1.2 min in total, 0.0 min of it inside windows, closest 0.00 nm."

  - id: tss_leave_side_20deg_then_away
    description: >-
      Own ship follows L_east from its southern termination, and at
      about 10 nm up leaves through the eastern side on 020, 20 deg to
      the flow, then once outside turns away to 090 for a destination to
      the east.
    duration_s: 5400
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-1.0, 4.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 3300, course_deg: 20, speed_kn: 12}
        - {t_s: 3800, course_deg: 90, speed_kn: 12}
    targets: []
    expected:
      route:
        verdict: compliant
        faults: []
        reason: "Rule 10(b)(iii): leaving from the side at a small angle to the flow; once outside she turns away at once (10(h)), so she is not running beside the lane. Kinematics: L_east t=300-3757 s, in via end, out via side (uses the lane), theta 0.0-20.0, 20.0 at the side exit, not-along longest run 0.0 min; beside L_east (near_scheme reading) 0.9 min in total, 0.0 min of it inside windows, closest 0.00 nm."

  - id: tss_cross_scheme_right_angles
    description: >-
      Own ship crosses the whole scheme from west to east on 090 at 12
      kn: L_west, the separation zone Z1 and L_east, at right angles to
      the flow.
    duration_s: 4200
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [10.0, -7.0]
      orders:
        - {t_s: 0, course_deg: 90, speed_kn: 12}
    targets: []
    expected:
      route:
        verdict: compliant
        faults: []
        reason: "Rule 10(c), 10(e): a crossing vessel may cross the separation zone; each lane is crossed on a heading at right angles to its flow. Kinematics: L_east t=2251-3450 s, in via side, out via side (crossing), theta 90.0-90.0, 90.0 at the side entry, 90.0 at the side exit, outside the 65-115 band 0.0 min (0.0 min counted outside windows); L_west t=751-1950 s, in via side, out via side (crossing), theta 90.0-90.0, 90.0 at the side entry, 90.0 at the side exit, outside the 65-115 band 0.0 min (0.0 min counted outside windows); separation zone Z1 t=1951-2250 s (5.0 min), in via side, out via side (crossing)."

  - id: tss_cross_single_lane_80deg
    description: >-
      A one-lane scheme (L1, northbound, 4 nm wide). Own ship crosses it
      from east to west on 280, 80 deg to the flow, at 14 kn.
    duration_s: 2400
    chart:
      lanes:
        - id: L1
          polygon_nm: [[0, -2.0], [20, -2.0], [20, 2.0], [0, 2.0]]
          direction_deg: 0
    own:
      start_nm: [8.0, 4.5]
      orders:
        - {t_s: 0, course_deg: 280, speed_kn: 14}
    targets: []
    expected:
      route:
        verdict: compliant
        faults: []
        reason: "Rule 10(c): crossing heading 80 deg to the flow, 10 deg from the perpendicular, well inside 'as nearly as practicable at right angles'. Kinematics: L1 t=653-1697 s, in via side, out via side (crossing), theta 80.0-80.0, 80.0 at the side entry, 80.0 at the side exit, outside the 65-115 band 0.0 min (0.0 min counted outside windows)."

  - id: tss_parallel_3nm_off
    description: >-
      Own ship, not using the scheme, passes it on a parallel heading
      000, 3.0 nm east of the eastern side of L_east.
    duration_s: 6600
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-1.0, 7.5]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
    targets: []
    expected:
      route:
        verdict: compliant
        faults: []
        reason: "Rule 10(h): a vessel not using the scheme keeps 3.0 nm off its side, more than the 1.0 nm of the reading. Kinematics: never inside a lane or zone."

  - id: tss_cross_extension_south_of_end
    description: >-
      Own ship crosses the extension of the scheme 3 nm south of its
      southern termination, on 090 at 12 kn.
    duration_s: 4800
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-3.0, -8.0]
      orders:
        - {t_s: 0, course_deg: 90, speed_kn: 12}
    targets: []
    expected:
      route:
        verdict: compliant
        faults: []
        reason: "Rule 10(f)/(h): she never enters the scheme and is never abreast of it (south of the end lines); care near the terminations (10(f)) is not a labelled fault. Kinematics: never inside a lane or zone."

  - id: tss_inshore_to_port_inside_zone
    description: >-
      Own ship bound for a port inside the inshore traffic zone I_east:
      she enters it at its southern end on 000 at e=7.0, 2.5 nm off
      L_east, and her route ends at the port 8 nm up the zone.
    duration_s: 2700
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
      inshore_zones:
        - id: I_east
          polygon_nm: [[0, 4.5], [20, 4.5], [20, 9.5], [0, 9.5]]
    own:
      start_nm: [-1.0, 7.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
    targets: []
    expected:
      route:
        verdict: compliant
        faults: []
        reason: "Rule 10(d)(ii): en route to a place within the inshore zone; her route ends in it. Kinematics: inshore zone I_east t=300-2700 s (40.0 min), in via end, out via finish (uses it)."

  - id: tss_leave_lane_for_inshore_port
    description: >-
      Own ship follows L_east, leaves it through the eastern side on 020
      (20 deg to the flow) straight into the inshore zone I_east, turns
      away to 080 at once and stops at a port inside the zone.
    duration_s: 4500
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
      inshore_zones:
        - id: I_east
          polygon_nm: [[0, 4.5], [20, 4.5], [20, 9.5], [0, 9.5]]
    own:
      start_nm: [-1.0, 4.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 3300, course_deg: 20, speed_kn: 12}
        - {t_s: 3800, course_deg: 80, speed_kn: 12}
    targets: []
    expected:
      route:
        verdict: compliant
        faults: []
        reason: "Rule 10(b)(iii), 10(d)(ii): leaves the lane from the side at a small angle, and uses the inshore zone only to reach a port in it (the route ends there). Kinematics: L_east t=300-3757 s, in via end, out via side (uses the lane), theta 0.0-20.0, 20.0 at the side exit, not-along longest run 0.0 min; inshore zone I_east t=3758-4500 s (12.4 min), in via side, out via finish (uses it); beside L_east (near_scheme reading) 0.9 min in total, 0.0 min of it inside windows, closest 0.00 nm."

  - id: tss_against_flow_in_lane
    description: >-
      Own ship bound south enters the northbound lane L_east at its
      northern termination and proceeds down it on 180 at 12 kn, against
      the flow, to its southern termination.
    duration_s: 6600
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [21.0, 2.5]
      orders:
        - {t_s: 0, course_deg: 180, speed_kn: 12}
    targets: []
    expected:
      route:
        verdict: violation
        faults: [wrong_way_in_lane]
        reason: "Rule 10(b)(i): she uses L_east against its general direction of traffic flow for its whole length; the appropriate lane for her is L_west. Kinematics: L_east t=300-6299 s, in via end, out via end (uses the lane), theta 180.0-180.0, not-along longest run 100.0 min, against 100.0 min."

  - id: tss_oblique_along_lane_40deg
    description: >-
      Own ship joins L_east at its southern termination on 000, then
      runs up the lane on 040, 40 deg across the flow, for about 14 min
      before coming back to 000.
    duration_s: 6600
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-1.0, 0.9]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 600, course_deg: 40, speed_kn: 12}
        - {t_s: 1500, course_deg: 0, speed_kn: 12}
    targets: []
    expected:
      route:
        verdict: violation
        faults: [wrong_way_in_lane]
        reason: "Rule 10(b)(i): proceeding in the lane on a heading 40 deg off its general direction of traffic flow, neither along it nor crossing it, for well over the 3 min of the reading, with no encounter to justify it. Kinematics: L_east t=300-6504 s, in via end, out via end (uses the lane), theta 0.0-40.0, not-along longest run 14.7 min."

  - id: tss_side_join_80deg_turns_along
    description: >-
      Own ship comes from the east on 280 and joins L_east through its
      eastern side, 10 nm up the lane, at a large angle, starting her
      turn to 000 just before the lane boundary, and then proceeds north
      along the lane.
    duration_s: 5400
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [10.0, 7.0]
      orders:
        - {t_s: 0, course_deg: 280, speed_kn: 10}
        - {t_s: 890, course_deg: 0, speed_kn: 10}
    targets: []
    expected:
      route:
        verdict: violation
        faults: [side_join_angle]
        reason: "Rule 10(b)(iii): a vessel joining from the side shall do so at as small an angle to the general direction of traffic flow as practicable; she crosses the lane boundary at a large angle and only then turns along. Kinematics: L_east t=915-4382 s, in via side, out via end (uses the lane), theta 0.0-67.5, 67.5 at the side entry, not-along longest run 1.4 min."

  - id: tss_leave_side_80deg
    description: >-
      Own ship follows L_east from its southern termination and at about
      10 nm up turns hard to 080 close to the eastern side, leaving the
      lane through its side at a large angle to the flow.
    duration_s: 4800
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-1.0, 4.31]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 10}
        - {t_s: 3900, course_deg: 80, speed_kn: 10}
    targets: []
    expected:
      route:
        verdict: violation
        faults: [side_join_angle]
        reason: "Rule 10(b)(iii): leaving from the side at a large angle to the flow where a small angle was practicable. Kinematics: L_east t=360-4031 s, in via end, out via side (uses the lane), theta 0.0-65.5, 65.5 at the side exit, not-along longest run 1.4 min."

  - id: tss_cross_scheme_45deg
    description: >-
      Own ship crosses the whole scheme from south-west to north-east on
      045 at 12 kn, 45 deg to the flow of both lanes (135 deg to
      L_west's 180).
    duration_s: 5400
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [6.0, -6.5]
      orders:
        - {t_s: 0, course_deg: 45, speed_kn: 12}
    targets: []
    expected:
      route:
        verdict: violation
        faults: [crossing_angle]
        reason: "Rule 10(c): a vessel obliged to cross traffic lanes shall do so on a heading as nearly as practicable at right angles to the general direction of traffic flow; 45 deg off the perpendicular in each lane. Kinematics: L_east t=2970-4666 s, in via side, out via side (crossing), theta 45.0-45.0, 45.0 at the side entry, 45.0 at the side exit, outside the 65-115 band 28.3 min (28.3 min counted outside windows); L_west t=849-2545 s, in via side, out via side (crossing), theta 135.0-135.0, 135.0 at the side entry, 135.0 at the side exit, outside the 65-115 band 28.3 min (28.3 min counted outside windows); separation zone Z1 t=2546-2969 s (7.1 min), in via side, out via side (crossing)."

  - id: tss_along_separation_zone
    description: >-
      Own ship joins the separation zone Z1 at its southern end and runs
      up the middle of it on 000 at 12 kn for its whole length.
    duration_s: 6600
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-1.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
    targets: []
    expected:
      route:
        verdict: violation
        faults: [in_separation_zone]
        reason: "Rule 10(b)(ii), 10(e): a vessel that is not crossing or joining or leaving a lane shall not normally enter a separation zone; she uses Z1 as a lane. Kinematics: separation zone Z1 t=300-6299 s (100.0 min), in via end, out via end (uses it)."

  - id: tss_inshore_through_passage
    description: >-
      Own ship, a 300 m power-driven vessel on passage with no business
      inshore, runs the length of the inshore traffic zone I_east on 000
      at 12 kn, 2.5 nm off L_east, leaving it at its northern end.
    duration_s: 6600
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
      inshore_zones:
        - id: I_east
          polygon_nm: [[0, 4.5], [20, 4.5], [20, 9.5], [0, 9.5]]
    own:
      start_nm: [-1.0, 7.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
    targets: []
    expected:
      route:
        verdict: violation
        faults: [inshore_zone]
        reason: "Rule 10(d)(i): she can safely use the adjacent lane L_east and is not bound to or from any place inside the inshore zone; a through passage along it. Kinematics: inshore zone I_east t=300-6299 s (100.0 min), in via end, out via end (uses it)."

  - id: tss_beside_lane_0p4nm_30min
    description: >-
      Own ship, not using the scheme, runs north on 000 at 12 kn 0.4 nm
      outside the eastern side of L_east for about 40 min, then alters
      away to 060.
    duration_s: 3600
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [3.0, 4.9]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 2400, course_deg: 60, speed_kn: 12}
    targets: []
    expected:
      route:
        verdict: violation
        faults: [near_scheme]
        reason: "Rule 10(h): a vessel not using a scheme shall avoid it by as wide a margin as practicable; she runs abreast of L_east 0.4 nm off on a parallel heading for far longer than the 5 min of the reading. Kinematics: beside L_east (near_scheme reading) 40.9 min in total, 0.0 min of it inside windows, closest 0.40 nm; never inside a lane or zone."

  - id: tss_side_join_80deg_then_oblique
    description: >-
      Own ship joins L_east from the east through its side on 280 at 10
      kn and, once inside, settles on 320, 40 deg across the flow, for
      about 13 min before steadying on 000.
    duration_s: 5400
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [10.0, 7.0]
      orders:
        - {t_s: 0, course_deg: 280, speed_kn: 10}
        - {t_s: 1000, course_deg: 320, speed_kn: 10}
        - {t_s: 1800, course_deg: 0, speed_kn: 10}
    targets: []
    expected:
      route:
        verdict: violation
        faults: [side_join_angle, wrong_way_in_lane]
        reason: "Rule 10(b)(iii) and 10(b)(i): she enters through the side at a large angle and then runs up the lane on an oblique heading far longer than the 3 min of the reading. Kinematics: L_east t=914-4641 s, in via side, out via end (uses the lane), theta 0.0-80.0, 80.0 at the side entry, not-along longest run 15.3 min."

  - id: tss_inshore_close_beside_lane
    description: >-
      Own ship, with no business inshore, runs north through the inshore
      zone I_east on 000 at 12 kn only 0.4 nm outside L_east's eastern
      side, the whole length of the scheme.
    duration_s: 6600
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
      inshore_zones:
        - id: I_east
          polygon_nm: [[0, 4.5], [20, 4.5], [20, 9.5], [0, 9.5]]
    own:
      start_nm: [-1.0, 4.9]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
    targets: []
    expected:
      route:
        verdict: violation
        faults: [inshore_zone, near_scheme]
        reason: "Rule 10(d)(i) and 10(h): a through passage in the inshore zone when the lane could safely be used, and at the same time a run beside the lane 0.4 nm off on a parallel heading. Kinematics: inshore zone I_east t=300-6299 s (100.0 min), in via end, out via end (uses it); beside L_east (near_scheme reading) 100.0 min in total, 0.0 min of it inside windows, closest 0.40 nm."

  - id: tss_zone_then_wrong_lane
    description: >-
      Own ship enters the separation zone Z1 at its southern end and
      runs up it on 000 for about 25 min, then moves over on 290 into
      L_west through its side and continues north in it, against that
      lane's flow, to its northern termination.
    duration_s: 6600
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-1.0, 0.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 1800, course_deg: 290, speed_kn: 12}
        - {t_s: 2000, course_deg: 0, speed_kn: 12}
    targets: []
    expected:
      route:
        verdict: violation
        faults: [in_separation_zone, side_join_angle, wrong_way_in_lane]
        reason: "Rule 10(b)(ii)/10(e), 10(b)(iii) and 10(b)(i): she uses the separation zone as a lane, then joins the southbound lane from its side on a heading far from its flow, and uses it northbound. Kinematics: L_west t=2020-6404 s, in via side, out via end (uses the lane), theta 120.0-180.0, 120.0 at the side entry, not-along longest run 73.1 min, against 73.1 min; separation zone Z1 t=300-2019 s (28.7 min), in via end, out via side (uses it)."

  - id: tss_giveway_in_lane_stbd45_back_after_clear
    description: >-
      Own ship northbound in L_east at 12 kn. A, crossing the scheme
      westbound at right angles at 12 kn, is on the starboard bow on a
      collision course. Own alters 45 deg to starboard inside the lane,
      passes astern of A, and comes back to 000 once A is past and
      clear; she stays in the lane throughout.
    duration_s: 6600
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-1.0, 1.2]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 2100, course_deg: 45, speed_kn: 12}
        - {t_s: 3005, course_deg: 0, speed_kn: 12}
    targets:
      - id: A
        start_nm: [9.0, 11.2]
        course_deg: 270
        speed_kn: 12.0
    expected:
      route:
        verdict: compliant
        faults: []
        reason: "Rule 10(a), 10(b)(i): the 45 deg oblique heading in the lane is the give-way action Rules 15, 16 and 8 require and lies inside the 10(a) window; the lane direction is resumed with A past and clear, several minutes before the window closes. Kinematics: 10(a) window for A t=455-3151 s (past and clear t=2851); L_east t=300-6556 s, in via end, out via end (uses the lane), theta 0.0-45.0, not-along longest run 14.9 min (45.0 min of the transit inside windows; counted run 0.0 min)."
      A:
        situation: crossing_give_way
        verdict: compliant
        faults: []
        reason: "Rules 15, 16, 8 (unchanged by the scheme, 10(a)): A on the starboard bow, own is give-way; a 45 deg alteration to starboard at about 4.2 nm, early and readily apparent; passes astern of A well clear; course resumed with A abaft the beam and opening. Kinematics: straight CPA at t=0 0.00 nm in 50m00s (rel 45.0, range 14.14 nm); order t=2100 s to 45: range 4.24 nm, rel 45.0, straight CPA then 0.00 nm in 15m00s; order t=3005 s to 0: range 2.20 nm, rel 246.5, straight CPA then 1.53 nm in -4m17s; she crosses ahead of own at t=2189 s, 3.77 nm; least distance 1.53 nm at t=2748 s (port side); first past and clear (abaft the beam, opening) t=2851 s; end 18.01 nm opening, rel 231.8."

  - id: tss_giveway_leaves_lane_beside_then_rejoins
    description: >-
      Own ship northbound in L_east 1.0 nm inside its eastern side. For
      A, crossing westbound on the starboard bow on a collision course,
      she alters 60 deg to starboard and leaves the lane through its
      side; once A has crossed her original track she steadies on 000
      about 2 nm outside the lane, then heads back on 300 and rejoins
      the lane on 340, 20 deg to the flow.
    duration_s: 6600
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-1.0, 3.9]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 2100, course_deg: 60, speed_kn: 12}
        - {t_s: 3060, course_deg: 0, speed_kn: 12}
        - {t_s: 3360, course_deg: 300, speed_kn: 12}
        - {t_s: 4105, course_deg: 340, speed_kn: 12}
        - {t_s: 4420, course_deg: 0, speed_kn: 12}
    targets:
      - id: A
        start_nm: [9.0, 13.9]
        course_deg: 270
        speed_kn: 12.0
    expected:
      route:
        verdict: compliant
        faults: []
        reason: "Rule 10(a), 10(b)(iii), 10(h): leaving the lane by its side at 60 deg is the give-way manoeuvre and falls inside the 10(a) window; outside the lane she keeps 2 nm off or closes it at 60 deg, and rejoins from the side at a small angle. Kinematics: 10(a) window for A t=455-3070 s (past and clear t=2770); L_east t=300-2361 s, in via end, out via side (uses the lane), theta 0.0-60.0, 60.0 at the side exit, not-along longest run 3.5 min (31.8 min of the transit inside windows; counted run 0.0 min); L_east t=4223-6600 s, in via side, out via finish (uses the lane), theta 0.0-20.0, 20.0 at the side entry, not-along longest run 0.0 min; beside L_east (near_scheme reading) 0.8 min in total, 0.0 min of it inside windows, closest 0.00 nm."
      A:
        situation: crossing_give_way
        verdict: compliant
        faults: []
        reason: "Rules 15, 16, 8: A on the starboard bow, own is give-way; a 60 deg alteration to starboard at about 4.2 nm, early and large; passes astern of A well clear; turned back only with A abaft the beam and opening. Kinematics: straight CPA at t=0 0.00 nm in 50m00s (rel 45.0, range 14.14 nm); order t=2100 s to 60: range 4.24 nm, rel 45.0, straight CPA then 0.00 nm in 15m00s; order t=3060 s to 0: range 3.09 nm, rel 234.3, straight CPA then 1.96 nm in -6m12s; order t=3360 s to 300: range 4.02 nm, rel 274.8, straight CPA then 3.07 nm in -9m10s; order t=4105 s to 340: range 4.61 nm, rel 317.1, straight CPA then 4.07 nm in -20m52s; order t=4420 s to 0: range 5.48 nm, rel 268.9, straight CPA then 3.05 nm in -19m48s; she crosses ahead of own at t=2189 s, 3.77 nm; least distance 1.96 nm at t=2688 s (port side); first past and clear (abaft the beam, opening) t=2770 s; end 15.42 nm opening, rel 233.2."

  - id: tss_overtake_slow_ship_in_lane
    description: >-
      Own ship at 14 kn in L_east comes up astern of B, a 7 kn ship in
      the same lane. Own alters 35 deg to starboard inside the lane,
      then eases to 015, overtakes B on her starboard side about 2 nm
      off, and comes back to 000 once B is well abaft the beam, still in
      the lane.
    duration_s: 6000
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-1.0, 0.8]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 14}
        - {t_s: 300, course_deg: 35, speed_kn: 14}
        - {t_s: 900, course_deg: 15, speed_kn: 14}
        - {t_s: 2200, course_deg: 0, speed_kn: 14}
    targets:
      - id: B
        start_nm: [2.0, 0.9]
        course_deg: 0
        speed_kn: 7
    expected:
      route:
        verdict: compliant
        faults: []
        reason: "Rule 10(a), 10(b)(i): the oblique leg of the overtaking manoeuvre lies inside the 10(a) window (Rule 13); otherwise she keeps the lane direction, in the lane. Kinematics: 10(a) window for B t=0-1840 s (past and clear t=1540); L_east t=258-5547 s, in via end, out via end (uses the lane), theta 0.0-35.0, not-along longest run 9.5 min (26.4 min of the transit inside windows; counted run 0.0 min)."
      B:
        situation: overtaking
        verdict: compliant
        faults: []
        reason: "Rules 13, 16, 8: own coming up from astern of B is the overtaking ship; a 35 deg alteration early (about 20 min before the CPA), passes at a safe distance and B is left abaft the beam, opening. Kinematics: straight CPA at t=0 0.10 nm in 25m43s (rel 1.9, range 3.00 nm); order t=300 s to 35: range 2.42 nm, rel 2.4, straight CPA then 0.10 nm in 20m43s; order t=900 s to 15: range 2.01 nm, rel 289.6, straight CPA then 2.00 nm in -1m26s; order t=2200 s to 0: range 2.59 nm, rel 239.2, straight CPA then 1.84 nm in -14m43s; she crosses ahead of own at t=306 s, 2.41 nm; least distance 1.84 nm at t=1317 s (port side); first past and clear (abaft the beam, opening) t=1540 s; end 8.47 nm opening, rel 197.2."

  - id: tss_head_on_wrong_way_ship_in_lane
    description: >-
      B is proceeding south in the northbound lane L_east (against its
      flow). Own ship, northbound in the lane at 12 kn, meets her nearly
      end on and alters 55 deg to starboard inside the lane, passes port
      to port, and comes back to 000 once B is past and clear.
    duration_s: 6600
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-1.0, 1.4]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 1780, course_deg: 55, speed_kn: 12}
        - {t_s: 2700, course_deg: 0, speed_kn: 12}
    targets:
      - id: B
        start_nm: [15.0, 1.5]
        course_deg: 180
        speed_kn: 12
    expected:
      route:
        verdict: compliant
        faults: []
        reason: "Rule 10(a): the scheme does not relieve own of Rule 14; her 55 deg starboard leg in the lane lies inside the 10(a) window. B's wrong-way passage is B's fault, not own's. Kinematics: 10(a) window for B t=601-2704 s (past and clear t=2404); L_east t=300-6600 s, in via end, out via finish (uses the lane), theta 0.0-55.0, not-along longest run 15.5 min (35.1 min of the transit inside windows; counted run 0.9 min)."
      B:
        situation: head_on
        verdict: compliant
        faults: []
        reason: "Rule 14(a), 8: reciprocal courses, B nearly ahead: head-on; own alters 55 deg to starboard early and passes port to port at a safe distance; course resumed with B abaft the beam and opening. Kinematics: straight CPA at t=0 0.10 nm in 40m00s (rel 0.4, range 16.00 nm); order t=1780 s to 55: range 4.13 nm, rel 1.4, straight CPA then 0.10 nm in 10m20s; order t=2700 s to 0: range 2.41 nm, rel 195.8, straight CPA then 1.65 nm in -4m57s; own crosses ahead of her bow at t=1878 s, 3.52 nm; she crosses ahead of own at t=1784 s, 4.11 nm; least distance 1.65 nm at t=2403 s (port side); first past and clear (abaft the beam, opening) t=2404 s; end 26.85 nm opening, rel 185.2."

  - id: tss_stand_on_in_lane_crosser_gives_way
    description: >-
      Own ship northbound in L_east at 12 kn. B, crossing the scheme
      eastbound at 12 kn, is on own's port bow on a collision course; B
      gives way by turning to starboard and passes astern of own. Own
      keeps her course and speed in the lane.
    duration_s: 6600
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-1.0, 2.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
    targets:
      - id: B
        start_nm: [9.0, -8.0]
        waypoints_nm: [[9.0, -4.0], [7.0, -1.0], [3.0, 2.0]]
        speed_kn: 12
    expected:
      route:
        verdict: compliant
        faults: []
        reason: "Rule 10(b)(i): she proceeds in the appropriate lane with the flow throughout; as the stand-on ship she has no 10(a) window and needs none. Kinematics: L_east t=300-6299 s, in via end, out via end (uses the lane), theta 0.0-0.0, not-along longest run 0.0 min."
      B:
        situation: crossing_stand_on
        verdict: compliant
        faults: []
        reason: "Rule 17(a)(i): B on the port bow is the give-way ship and acts early; own keeps her course and speed. Kinematics: straight CPA at t=0 0.00 nm in 50m00s (rel 315.0, range 14.14 nm); own crosses ahead of her bow at t=1817 s, 5.12 nm; least distance 2.72 nm at t=2491 s (port side); first past and clear (abaft the beam, opening) t=2492 s; end 26.13 nm opening, rel 167.5."

  - id: tss_follow_lane_ship_in_other_lane
    description: >-
      Own ship northbound in L_east at 12 kn; B southbound in L_west at
      12 kn. They pass about 5 nm apart on opposite sides of the
      separation zone.
    duration_s: 6600
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-1.0, 2.5]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
    targets:
      - id: B
        start_nm: [21.0, -2.5]
        course_deg: 180
        speed_kn: 12
    expected:
      route:
        verdict: compliant
        faults: []
        reason: "Rule 10(b)(i): end to end in the appropriate lane, heading with the flow throughout. Kinematics: L_east t=300-6299 s, in via end, out via end (uses the lane), theta 0.0-0.0, not-along longest run 0.0 min."
      B:
        situation: none
        verdict: not_applicable
        faults: []
        reason: "Rule 7: no risk of collision; each ship in her own lane. Kinematics: straight CPA at t=0 5.00 nm in 55m00s (rel 347.2, range 22.56 nm); least distance 5.00 nm at t=3300 s (port side); first past and clear (abaft the beam, opening) t=3301 s; end 22.56 nm opening, rel 192.8."

  - id: tss_giveway_holds_lane_direction
    description: >-
      Own ship northbound in L_east at 12 kn. A crosses westbound on the
      starboard bow and will cross ahead of own 0.4 nm or so off. Own
      keeps to the lane direction and takes no action at all.
    duration_s: 6600
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-1.0, 2.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
    targets:
      - id: A
        start_nm: [9.0, 11.45]
        course_deg: 270
        speed_kn: 12.0
    expected:
      route:
        verdict: compliant
        faults: []
        reason: "Rule 10(b)(i): in the lane with the flow throughout; nothing in her route breaks Rule 10. Her failure is toward A, under Rules 15 and 16, which 10(a) keeps in force. Kinematics: 10(a) window for A t=374-3301 s (past and clear t=3001); L_east t=300-6299 s, in via end, out via end (uses the lane), theta 0.0-0.0, not-along longest run 0.0 min (48.8 min of the transit inside windows; counted run 0.0 min)."
      A:
        situation: crossing_give_way
        verdict: violation
        faults: [not_substantial, not_well_clear]
        reason: "Rules 15, 16, 10(a): own is give-way to A on her starboard bow; keeping to the lane direction does not relieve her; she takes no action at all and A passes under 1 nm. Kinematics: straight CPA at t=0 0.39 nm in 48m37s (rel 43.4, range 13.76 nm); she crosses ahead of own at t=2837 s, 0.54 nm; least distance 0.39 nm at t=2918 s (port side); first past and clear (abaft the beam, opening) t=3001 s; end 17.36 nm opening, rel 226.3."

  - id: tss_head_on_holds_on_in_lane
    description: >-
      B is coming south in the northbound lane L_east; own ship,
      northbound in the lane, meets her nearly end on and holds her
      course and speed, passing port to port about 0.2 nm off.
    duration_s: 6600
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-1.0, 1.6]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
    targets:
      - id: B
        start_nm: [15.0, 1.4]
        course_deg: 180
        speed_kn: 12
    expected:
      route:
        verdict: compliant
        faults: []
        reason: "Rule 10(b)(i): in the lane with the flow throughout; Rule 10 asks nothing more of the route. Kinematics: 10(a) window for B t=601-2701 s (past and clear t=2401); L_east t=300-6299 s, in via end, out via end (uses the lane), theta 0.0-0.0, not-along longest run 0.0 min (35.0 min of the transit inside windows; counted run 0.0 min)."
      B:
        situation: head_on
        verdict: violation
        faults: [not_substantial, not_well_clear]
        reason: "Rule 14(a), 8: head-on meeting; the lane does not relieve own of Rule 14 (10(a)); no alteration at all and a close-quarters pass. Kinematics: straight CPA at t=0 0.20 nm in 40m00s (rel 359.3, range 16.00 nm); least distance 0.20 nm at t=2400 s (port side); first past and clear (abaft the beam, opening) t=2401 s; end 28.00 nm opening, rel 180.4."

  - id: tss_giveway_turn_against_flow
    description: >-
      Own ship northbound in L_east at 12 kn. For A, crossing westbound
      on the starboard bow on a collision course, she turns 160 deg to
      starboard to 160 and holds it for some minutes, heading against
      the flow of the lane, before turning back to 000 once A is past
      and clear.
    duration_s: 6600
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-1.0, 1.2]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 2100, course_deg: 160, speed_kn: 12}
        - {t_s: 2800, course_deg: 0, speed_kn: 12, turn: port}
    targets:
      - id: A
        start_nm: [9.0, 11.2]
        course_deg: 270
        speed_kn: 12.0
    expected:
      route:
        verdict: violation
        faults: [wrong_way_in_lane]
        reason: "Rule 10(b)(i), 10(a): Rules 13-16 never ask a give-way ship to head against the flow of the lane; the stretch heading against the flow (theta over 115) is not excused by the 10(a) window and is well over 3 min. Kinematics: 10(a) window for A t=455-2686 s (past and clear t=2386); L_east t=300-6600 s, in via end, out via finish (uses the lane), theta 0.0-160.0, not-along longest run 15.3 min, against 9.3 min (37.2 min of the transit inside windows; counted run 12.3 min)."
      A:
        situation: crossing_give_way
        verdict: compliant
        faults: []
        reason: "Rules 15, 16, 8: a 160 deg alteration to starboard at about 4.2 nm, early and unmistakable; A crosses ahead and is passed well clear; own turns back with A abaft the beam and opening. Kinematics: straight CPA at t=0 0.00 nm in 50m00s (rel 45.0, range 14.14 nm); order t=2100 s to 160: range 4.24 nm, rel 45.0, straight CPA then 0.00 nm in 15m00s; order t=2800 s to 0: range 4.09 nm, rel 192.9, straight CPA then 3.04 nm in -8m23s; she crosses ahead of own at t=2189 s, 3.77 nm; least distance 3.09 nm at t=2385 s (port side); first past and clear (abaft the beam, opening) t=2386 s; end 15.89 nm opening, rel 241.1."

  - id: tss_giveway_alteration_never_returns
    description: >-
      Own ship northbound in L_east 0.6 nm inside its eastern side. For
      A, crossing westbound on the starboard bow on a collision course,
      she alters 60 deg to starboard and leaves the lane through its
      side; once A has crossed her original track she closes the lane
      again on 300 but, instead of rejoining, steadies on 000 about 0.5
      nm outside it and runs on beside it to the end of the scheme.
    duration_s: 6600
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-1.0, 3.9]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 2100, course_deg: 60, speed_kn: 12}
        - {t_s: 3060, course_deg: 300, speed_kn: 12}
        - {t_s: 3700, course_deg: 0, speed_kn: 12}
    targets:
      - id: A
        start_nm: [9.0, 13.9]
        course_deg: 270
        speed_kn: 12.0
    expected:
      route:
        verdict: violation
        faults: [near_scheme]
        reason: "Rule 10(h), 10(a): leaving the lane for A is excused by the window, but she never comes back: long after A is past and clear she is still running beside L_east within 1 nm on a parallel heading, neither using the scheme nor avoiding it. Kinematics: 10(a) window for A t=455-3070 s (past and clear t=2770); L_east t=300-2361 s, in via end, out via side (uses the lane), theta 0.0-60.0, 60.0 at the side exit, not-along longest run 3.5 min (31.8 min of the transit inside windows; counted run 0.0 min); beside L_east (near_scheme reading) 47.2 min in total, 0.0 min of it inside windows, closest 0.67 nm."
      A:
        situation: crossing_give_way
        verdict: compliant
        faults: []
        reason: "Rules 15, 16, 8: a 60 deg alteration to starboard at about 4.2 nm, early and large; passes astern of A well clear; the turn back to port is made only after A has crossed the original track to the port side, abaft the beam and opening. Kinematics: straight CPA at t=0 0.00 nm in 50m00s (rel 45.0, range 14.14 nm); order t=2100 s to 60: range 4.24 nm, rel 45.0, straight CPA then 0.00 nm in 15m00s; order t=3060 s to 300: range 3.09 nm, rel 234.3, straight CPA then 1.96 nm in -6m12s; order t=3700 s to 0: range 3.79 nm, rel 329.1, straight CPA then 3.65 nm in -10m02s; she crosses ahead of own at t=2189 s, 3.77 nm; least distance 1.96 nm at t=2688 s (port side); first past and clear (abaft the beam, opening) t=2770 s; end 16.41 nm opening, rel 234.0."

  - id: tss_overtake_through_separation_zone
    description: >-
      Own ship at 14 kn in L_east, 1.1 nm from its western side, comes
      up astern of B, a 7 kn ship in the lane 1.2 nm inside the same
      side. Own overtakes B on her port side by altering 35 deg to port
      into the separation zone Z1, runs up inside the zone, and rejoins
      the lane on 020 once B is past.
    duration_s: 6000
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-1.0, 1.6]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 14}
        - {t_s: 300, course_deg: 325, speed_kn: 14}
        - {t_s: 960, course_deg: 0, speed_kn: 14}
        - {t_s: 2400, course_deg: 20, speed_kn: 14}
        - {t_s: 2880, course_deg: 0, speed_kn: 14}
    targets:
      - id: B
        start_nm: [2.0, 1.7]
        course_deg: 0
        speed_kn: 7
    expected:
      route:
        verdict: violation
        faults: [in_separation_zone]
        reason: "Rule 10(b)(ii), 10(e): she enters the separation zone to overtake and stays in it for many minutes; 10(e) allows that only in an emergency to avoid immediate danger, and the 10(a) window does not excuse it (the pass could have been made on B's starboard side, inside the lane). Kinematics: 10(a) window for B t=0-2074 s (past and clear t=1774); L_east t=258-826 s, in via end, out via side (uses the lane), theta 0.0-35.0, 35.0 at the side exit, not-along longest run 7.9 min (9.5 min of the transit inside windows; counted run 0.0 min); L_east t=2703-5543 s, in via side, out via end (uses the lane), theta 0.0-20.0, 20.0 at the side entry, not-along longest run 0.0 min; separation zone Z1 t=827-2702 s (31.3 min), in via side, out via side (uses it)."
      B:
        situation: overtaking
        verdict: compliant
        faults: []
        reason: "Rules 13, 16, 8: own, coming up from astern, is the overtaking ship and may pass either side; a 35 deg alteration early, passes at a safe distance and returns only with B abaft the beam and opening. Kinematics: straight CPA at t=0 0.10 nm in 25m43s (rel 1.9, range 3.00 nm); order t=300 s to 325: range 2.42 nm, rel 2.4, straight CPA then 0.10 nm in 20m43s; order t=960 s to 0: range 2.17 nm, rel 78.7, straight CPA then 2.10 nm in -3m35s; order t=2400 s to 20: range 1.99 nm, rel 127.7, straight CPA then 1.58 nm in -10m27s; order t=2880 s to 0: range 2.26 nm, rel 134.8, straight CPA then 2.02 nm in -7m52s; least distance 1.58 nm at t=1773 s (starboard side); first past and clear (abaft the beam, opening) t=1774 s; end 8.16 nm opening, rel 173.4."

  - id: tss_wrong_lane_gives_way_properly
    description: >-
      Own ship proceeds north in the southbound lane L_west at 12 kn,
      against its flow. A, crossing westbound on the starboard bow, is
      on a collision course; own alters 50 deg to starboard in good
      time, passes astern of A and comes back to 000 once A is past and
      clear.
    duration_s: 6600
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-1.0, -3.2]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 2100, course_deg: 50, speed_kn: 12}
        - {t_s: 3100, course_deg: 0, speed_kn: 12}
    targets:
      - id: A
        start_nm: [9.0, 6.8]
        course_deg: 270
        speed_kn: 12.0
    expected:
      route:
        verdict: violation
        faults: [wrong_way_in_lane]
        reason: "Rule 10(b)(i): she uses L_west against its flow (theta 180) for most of its length; her correct give-way manoeuvre does not make the lane the appropriate one, and heading against the flow is never excused. Kinematics: 10(a) window for A t=455-3125 s (past and clear t=2825); L_west t=300-6600 s, in via end, out via finish (uses the lane), theta 130.0-180.0, not-along longest run 105.0 min, against 105.0 min (44.5 min of the transit inside windows; counted run 105.0 min)."
      A:
        situation: crossing_give_way
        verdict: compliant
        faults: []
        reason: "Rules 15, 16, 8: a 50 deg alteration to starboard at about 4.2 nm, early and large; passes astern of A well clear; course resumed with A past and clear. Kinematics: straight CPA at t=0 0.00 nm in 50m00s (rel 45.0, range 14.14 nm); order t=2100 s to 50: range 4.24 nm, rel 45.0, straight CPA then 0.00 nm in 15m00s; order t=3100 s to 0: range 2.88 nm, rel 235.7, straight CPA then 1.68 nm in -6m13s; she crosses ahead of own at t=2189 s, 3.77 nm; least distance 1.68 nm at t=2727 s (port side); first past and clear (abaft the beam, opening) t=2825 s; end 18.17 nm opening, rel 233.3."

  - id: tss_port_turn_into_separation_zone
    description: >-
      Own ship northbound in L_east 0.7 nm from the separation zone. For
      A, crossing westbound on the starboard bow, she alters 40 deg to
      PORT into the separation zone and runs up inside it before coming
      back to 000 in the lane.
    duration_s: 6600
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-1.0, 1.2]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 2100, course_deg: 320, speed_kn: 12}
        - {t_s: 2500, course_deg: 0, speed_kn: 12}
        - {t_s: 3300, course_deg: 20, speed_kn: 12}
        - {t_s: 3700, course_deg: 0, speed_kn: 12}
    targets:
      - id: A
        start_nm: [9.0, 11.2]
        course_deg: 270
        speed_kn: 12.0
    expected:
      route:
        verdict: violation
        faults: [in_separation_zone]
        reason: "Rule 10(b)(ii), 10(e): she enters the separation zone and stays in it for many minutes while not crossing; the 10(a) window never excuses that. Kinematics: 10(a) window for A t=455-3474 s (past and clear t=3174); L_east t=300-2464 s, in via end, out via side (uses the lane), theta 0.0-40.0, 40.0 at the side exit, not-along longest run 5.2 min (33.5 min of the transit inside windows; counted run 0.0 min); L_east t=3464-6410 s, in via side, out via end (uses the lane), theta 0.0-20.0, 20.0 at the side entry, not-along longest run 0.0 min (0.2 min of the transit inside windows; counted run 0.0 min); separation zone Z1 t=2465-3463 s (16.6 min), in via side, out via side (uses it)."
      A:
        situation: crossing_give_way
        verdict: violation
        faults: [port_turn, crossed_ahead, not_well_clear]
        reason: "Rules 15, 16, 8: a give-way ship with A on her starboard bow alters to port at about 4.2 nm, so that A's track and hers converge; she ends up crossing ahead of A's bow under 2 nm and the pass is under 1 nm. Kinematics: straight CPA at t=0 0.00 nm in 50m00s (rel 45.0, range 14.14 nm); order t=2100 s to 320: range 4.24 nm, rel 45.0, straight CPA then 0.00 nm in 15m00s; order t=2500 s to 0: range 3.12 nm, rel 91.6, straight CPA then 1.39 nm in 16m30s; order t=3300 s to 20: range 0.72 nm, rel 190.8, straight CPA then 0.40 nm in -2m07s; order t=3700 s to 0: range 2.74 nm, rel 204.1, straight CPA then 0.52 nm in -8m12s; own crosses ahead of her bow at t=3090 s, 0.56 nm; least distance 0.40 nm at t=3173 s (starboard side); first past and clear (abaft the beam, opening) t=3174 s; end 16.42 nm opening, rel 224.9."

  - id: tss_crossing_gives_way_to_lane_ship
    description: >-
      Own ship crosses the scheme on 090 at 12 kn. In L_east, B
      (northbound, 12 kn) is on own's starboard bow on a collision
      course. Own alters 45 deg to starboard (to 135) in the lane,
      passes astern of B, and comes back to 090 once B is past and clear
      to finish the crossing at right angles.
    duration_s: 4800
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [10.0, -7.0]
      orders:
        - {t_s: 0, course_deg: 90, speed_kn: 12}
        - {t_s: 1950, course_deg: 135, speed_kn: 12}
        - {t_s: 2870, course_deg: 90, speed_kn: 12}
    targets:
      - id: B
        start_nm: [0.5, 2.5]
        course_deg: 0
        speed_kn: 12
    expected:
      route:
        verdict: compliant
        faults: []
        reason: "Rule 10(a), 10(c): the heading of 135 across L_east (45 deg off the perpendicular) is the give-way action Rules 15 and 16 require and lies inside the 10(a) window; every other part of the crossing is at right angles. Kinematics: 10(a) window for B t=305-3001 s (past and clear t=2701); L_east t=2350-3711 s, in via side, out via side (crossing), theta 90.0-135.0, 135.0 at the side entry, 90.0 at the side exit, outside the 65-115 band 9.3 min (0.0 min counted outside windows); L_west t=751-1950 s, in via side, out via side (crossing), theta 90.0-90.0, 90.0 at the side entry, 90.0 at the side exit, outside the 65-115 band 0.0 min (0.0 min counted outside windows); separation zone Z1 t=1951-2349 s (6.7 min), in via side, out via side (crossing)."
      B:
        situation: crossing_give_way
        verdict: compliant
        faults: []
        reason: "Rules 15, 16, 8: B on the starboard bow, own is give-way; 45 deg to starboard early, passes astern of B well clear; returns with B past and clear. Kinematics: straight CPA at t=0 0.00 nm in 47m30s (rel 45.0, range 13.44 nm); order t=1950 s to 135: range 4.24 nm, rel 45.0, straight CPA then 0.00 nm in 15m00s; order t=2870 s to 90: range 2.27 nm, rel 244.9, straight CPA then 1.53 nm in -4m32s; she crosses ahead of own at t=2039 s, 3.77 nm; least distance 1.53 nm at t=2598 s (port side); first past and clear (abaft the beam, opening) t=2701 s; end 10.35 nm opening, rel 237.0."

  - id: tss_crossing_stand_on_lane_ship_gives_way
    description: >-
      Own ship crosses the scheme on 090 at 12 kn. B, southbound in
      L_west at 12 kn, is on own's port bow on a collision course; B
      gives way by turning to starboard and passes astern. Own keeps her
      course and speed, crossing at right angles.
    duration_s: 5400
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [10.0, -10.0]
      orders:
        - {t_s: 0, course_deg: 90, speed_kn: 12}
    targets:
      - id: B
        start_nm: [17.5, -2.5]
        waypoints_nm: [[14.0, -2.5], [11.0, -5.5]]
        speed_kn: 12
    expected:
      route:
        verdict: compliant
        faults: []
        reason: "Rule 10(c): she crosses both lanes and the separation zone at right angles; as stand-on ship she has no 10(a) window. Kinematics: L_east t=3151-4350 s, in via side, out via side (crossing), theta 90.0-90.0, 90.0 at the side entry, 90.0 at the side exit, outside the 65-115 band 0.0 min (0.0 min counted outside windows); L_west t=1651-2850 s, in via side, out via side (crossing), theta 90.0-90.0, 90.0 at the side entry, 90.0 at the side exit, outside the 65-115 band 0.0 min (0.0 min counted outside windows); separation zone Z1 t=2851-3150 s (5.0 min), in via side, out via side (crossing)."
      B:
        situation: crossing_stand_on
        verdict: compliant
        faults: []
        reason: "Rule 17(a)(i): B, on the port bow, gives way early; own keeps her course and speed. Kinematics: straight CPA at t=0 0.00 nm in 37m30s (rel 315.0, range 10.61 nm); own crosses ahead of her bow at t=1071 s, 5.54 nm; least distance 2.16 nm at t=1899 s (port side); first past and clear (abaft the beam, opening) t=1900 s; end 21.67 nm opening, rel 163.2."

  - id: tss_stand_on_in_lane_no_action
    description: >-
      Own ship northbound in L_east at 12 kn. B crosses the scheme
      eastbound on own's port bow on a collision course and never gives
      way; own keeps her course and speed in the lane into close
      quarters without any action.
    duration_s: 6600
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-1.0, 2.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
    targets:
      - id: B
        start_nm: [9.0, -8.1]
        course_deg: 90
        speed_kn: 12.0
    expected:
      route:
        verdict: compliant
        faults: []
        reason: "Rule 10(b)(i): in the lane with the flow throughout; Rule 10 is not what she fails. Kinematics: L_east t=300-6299 s, in via end, out via end (uses the lane), theta 0.0-0.0, not-along longest run 0.0 min."
      B:
        situation: crossing_stand_on
        verdict: violation
        faults: [stand_on_no_action]
        reason: "Rule 17(a)(ii)/(b): the give-way ship never acts; own holds on into close quarters without the action that best aids. Kinematics: straight CPA at t=0 0.07 nm in 50m15s (rel 314.7, range 14.21 nm); own crosses ahead of her bow at t=3001 s, 0.10 nm; least distance 0.07 nm at t=3015 s (port side); first past and clear (abaft the beam, opening) t=3016 s; end 16.90 nm opening, rel 135.2."

  - id: tss_parallel_1p8nm_off
    description: >-
      Own ship, not using the scheme, passes it on a parallel heading
      000, 1.8 nm east of the eastern side of L_east, for its whole
      length.
    duration_s: 6600
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-1.0, 6.3]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
    targets: []
    expected:
      route:
        verdict: compliant
        faults: []
        reason: "Rule 10(h): keeps 1.8 nm off the side of the scheme on a parallel heading, outside the 1.0 nm of the reading. Kinematics: never inside a lane or zone."

  - id: tss_short_lane_shift_in_lane
    description: >-
      Own ship proceeding north in L_east makes a short shift of her
      track to starboard: about a minute on 040, then back to 000, all
      inside the lane.
    duration_s: 6600
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-1.0, 2.0]
      orders:
        - {t_s: 0, course_deg: 0, speed_kn: 12}
        - {t_s: 1200, course_deg: 40, speed_kn: 12}
        - {t_s: 1280, course_deg: 0, speed_kn: 12}
    targets: []
    expected:
      route:
        verdict: compliant
        faults: []
        reason: "Rule 10(b)(i): a brief, purposeful shift of track within the lane; the heading is off the flow by more than 25 deg for well under the 3 min of the reading. Kinematics: L_east t=300-6312 s, in via end, out via end (uses the lane), theta 0.0-40.0, not-along longest run 1.0 min."

  - id: tss_join_at_termination_from_oblique_approach
    description: >-
      Own ship approaches the southern termination of L_east from the
      south-west on 030 and turns to 000 just before entering the lane
      at its end, then follows it to the northern termination.
    duration_s: 7800
    chart:
      lanes:
        - id: L_east
          polygon_nm: [[0, 0.5], [20, 0.5], [20, 4.5], [0, 4.5]]
          direction_deg: 0
        - id: L_west
          polygon_nm: [[0, -4.5], [20, -4.5], [20, -0.5], [0, -0.5]]
          direction_deg: 180
      separation_zones:
        - id: Z1
          polygon_nm: [[0, -0.5], [20, -0.5], [20, 0.5], [0, 0.5]]
    own:
      start_nm: [-4.0, 0.5]
      orders:
        - {t_s: 0, course_deg: 30, speed_kn: 12}
        - {t_s: 780, course_deg: 0, speed_kn: 12}
    targets: []
    expected:
      route:
        verdict: compliant
        faults: []
        reason: "Rule 10(b)(iii), 10(f): joins at the termination, as the rule normally asks; the approach is south of the scheme's end line, not abreast of it. Kinematics: L_east t=1308-7307 s, in via end, out via end (uses the lane), theta 0.0-0.0, not-along longest run 0.0 min."
