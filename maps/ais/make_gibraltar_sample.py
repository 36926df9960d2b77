#!/usr/bin/env python3
"""Writes gibraltar-traffic.nmea: AIS sentences for gibraltar-strait.yaml at 2026-12-17T08:00:00Z.

Encoded by ais_encoder.py (apart from dqsd's decoder). The traffic is invented but laid out as the
strait's is: a westbound tanker in the northern lane, an eastbound container ship in the southern
lane ahead of the own ship, a ferry from the Moroccan side to Tarifa crossing the lanes, a yacht off
Tarifa and a tanker at anchor east of Gibraltar. The MMSIs are fictional. Run it to
regenerate the file; the output is deterministic.
"""
import os

from ais_encoder import class_b_position, class_b_static_a, class_b_static_b, position, sentences, static_voyage

T0 = 1797494400  # 2026-12-17T08:00:00Z, the scenario's time:

lines = [
    "# AIS sample for maps/gibraltar-strait.yaml, planning time 2026-12-17T08:00:00Z.",
    "# Written by make_gibraltar_sample.py (an encoder apart from dqsd's decoder).",
]
# The own ship (esso-osaka at the scenario's start, eastbound), from its own transponder.
lines += sentences(position(224000100, 35.93, -5.75, 12.0, 82.0, 82), T0 - 4, own=True)
# A westbound tanker in the northern lane: meets the own ship in about 25 minutes.
lines += sentences(static_voyage(224000200, "ATLANTIC DAWN", 80, 200, 50, 22, 22, 14.2, "HUELVA"), T0 - 240,
                   seq="1")
lines += sentences(position(224000200, 35.985, -5.50, 12.5, 262.0, 263), T0 - 6)
# An eastbound container ship in the southern lane, 7 km ahead on the own course and slower: the
# own ship overtakes it (rule 13) in about an hour.
lines += sentences(static_voyage(224000300, "MED CARRIER", 70, 150, 30, 14, 14, 9.8, "GENOVA"), T0 - 300,
                   seq="2")
lines += sentences(position(224000300, 35.9390, -5.6731, 8.0, 82.0, 82), T0 - 3)
# A ferry from the Moroccan side to Tarifa, on a collision course from the own ship's starboard
# side (rule 15: the own ship gives way) in about 26 minutes.
lines += sentences(static_voyage(242000400, "ESTRECHO EXPRESS", 60, 80, 20, 10, 10, 3.5, "TARIFA"), T0 - 180,
                   seq="3")
lines += sentences(position(242000400, 35.8517, -5.7125, 15.0, 30.0, 30), T0 - 2)
# A class B yacht off Tarifa heading west, with its two static parts.
lines += sentences(class_b_static_a(224000500, "LEVANTE"), T0 - 120)
lines += sentences(class_b_static_b(224000500, 36, 10, 4, 2, 2), T0 - 119)
lines += sentences(class_b_position(224000500, 35.995, -5.58, 6.0, 250.0), T0 - 15)
# A tanker at anchor off the east side of Gibraltar (status 1), without a static report: default size.
lines += sentences(position(236000600, 36.13, -5.32, 0.0, 0.0, 200, status=1, msg_type=3), T0 - 150)
# A base station report (type 4): counted and skipped.
lines.append("!AIVDM,1,1,,A,403OviQuMGCqWrRO9>E6fE700@GO,0*4D")

with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "gibraltar-traffic.nmea"), "w") as f:
    f.write("\n".join(lines) + "\n")
