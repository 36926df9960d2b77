#!/usr/bin/env python3
"""Writes open-sea-traffic.nmea: AIS sentences for the open-sea-crossing-starboard scenario.

Encoded by ais_encoder.py (apart from dqsd's decoder). Run it to regenerate the file; the output
is deterministic.
"""
import os

from ais_encoder import class_b_position, class_b_static_a, class_b_static_b, position, sentences, static_voyage

T0 = 1797370200  # 2026-12-15T21:30:00Z, the planning time of the sample


lines = [
    "# AIS sample for maps/open-sea-crossing-starboard.yaml, planning time 2026-12-15T21:30:00Z.",
    "# Written by make_open_sea_sample.py (an encoder apart from dqsd's decoder).",
]
# The own ship (esso-osaka at the scenario's start), from its own transponder.
lines += sentences(position(563000100, 1.2, 103.8, 12.0, 0.0, 0), T0 - 5, own=True)
# A container ship crossing from starboard, its static report first; reported 30 s before T0.
lines += sentences(static_voyage(563000200, "STRAITS PIONEER", 71, 150, 30, 14, 16, 11.5, "PORT KLANG"), T0 - 200,
                   seq="1")
lines += sentences(position(563000200, 1.2669959, 103.8582413 + 30 * 12 * 1852 / 3600 / 111320, 12.0, 270.0, 270),
                   T0 - 30)
# A tanker at anchor west of the track (status 1), without a static report: default size.
lines += sentences(position(563000300, 1.26, 103.785, 0.1, 45.0, 45, status=1, msg_type=3), T0 - 120)
# A class B yacht crossing from port, slowly, with its two static parts.
lines += sentences(class_b_static_a(503000400, "SEA BREEZE"), T0 - 90)
lines += sentences(class_b_static_b(503000400, 36, 8, 4, 2, 2), T0 - 89)
lines += sentences(class_b_position(503000400, 1.285, 103.77, 5.0, 100.0), T0 - 20)
# A base station report (type 4: counted, skipped), a sentence with a bad checksum, and a
# second part whose first part was lost.
lines.append("!AIVDM,1,1,,A,403OviQuMGCqWrRO9>E6fE700@GO,0*4D")
lines.append("!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4B")
lines.append("!AIVDM,2,2,7,A,88888888880,2*23")

with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "open-sea-traffic.nmea"), "w") as f:
    f.write("\n".join(lines) + "\n")
