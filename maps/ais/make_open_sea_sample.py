#!/usr/bin/env python3
"""Writes open-sea-traffic.nmea: AIS sentences for the open-sea-crossing-starboard scenario.

An encoder written apart from dqsd's decoder (ITU-R M.1371-5 field layouts, IEC 61162-1 armouring
and checksums, NMEA 4 tag blocks with c: Unix times), so that `dqsd ais` and `dqsd plan --ais`
read a file that dqsd did not write. Run it to regenerate the file; the output is deterministic.
"""
import functools
import os

T0 = 1797370200  # 2026-12-15T21:30:00Z, the planning time of the sample


def bits(value, length):
    value &= (1 << length) - 1  # two's complement for negative fields
    return format(value, "0%db" % length)


def text(s, chars):
    out = ""
    for i in range(chars):
        c = ord(s[i]) if i < len(s) else ord("@")
        out += bits(c - 64 if c >= 64 else c, 6)
    return out


def armour(bitstring):
    fill = (6 - len(bitstring) % 6) % 6
    bitstring += "0" * fill
    chars = ""
    for i in range(0, len(bitstring), 6):
        v = int(bitstring[i:i + 6], 2)
        chars += chr(v + 48 if v < 40 else v + 56)
    return chars, fill


def checksum(body):
    return "%02X" % functools.reduce(lambda a, c: a ^ ord(c), body, 0)


def sentences(bitstring, t, own=False, seq=""):
    payload, fill = armour(bitstring)
    parts = [payload[i:i + 60] for i in range(0, len(payload), 60)]
    out = []
    for n, part in enumerate(parts, 1):
        body = "%s,%d,%d,%s,A,%s,%d" % ("AIVDO" if own else "AIVDM", len(parts), n, seq if len(parts) > 1 else "",
                                      part, fill if n == len(parts) else 0)
        tag = "c:%d" % t
        out.append("\\%s*%s\\!%s*%s" % (tag, checksum(tag), body, checksum(body)))
    return out


def position(mmsi, lat, lon, sog_kn, cog_deg, heading, status=0, msg_type=1):
    return (bits(msg_type, 6) + bits(0, 2) + bits(mmsi, 30) + bits(status, 4) + bits(-128, 8) +
            bits(round(sog_kn * 10), 10) + bits(1, 1) + bits(round(lon * 600000), 28) + bits(round(lat * 600000), 27) +
            bits(round(cog_deg * 10), 12) + bits(heading, 9) + bits(30, 6) + bits(0, 2) + bits(0, 3) + bits(0, 1) +
            bits(0, 19))


def class_b_position(mmsi, lat, lon, sog_kn, cog_deg):
    return (bits(18, 6) + bits(0, 2) + bits(mmsi, 30) + bits(0, 8) + bits(round(sog_kn * 10), 10) + bits(0, 1) +
            bits(round(lon * 600000), 28) + bits(round(lat * 600000), 27) + bits(round(cog_deg * 10), 12) +
            bits(511, 9) + bits(30, 6) + bits(0, 2) + bits(1, 1) + bits(0, 1) + bits(1, 1) + bits(1, 1) + bits(0, 1) +
            bits(0, 1) + bits(0, 1) + bits(0, 20))


def static_voyage(mmsi, name, ship_type, a, b, c, d, draught_m, destination):
    return (bits(5, 6) + bits(0, 2) + bits(mmsi, 30) + bits(0, 2) + bits(9000001, 30) + text("9V1234", 7) +
            text(name, 20) + bits(ship_type, 8) + bits(a, 9) + bits(b, 9) + bits(c, 6) + bits(d, 6) + bits(1, 4) +
            bits(12, 4) + bits(16, 5) + bits(6, 5) + bits(0, 6) + bits(round(draught_m * 10), 8) +
            text(destination, 20) + bits(0, 1) + bits(0, 1))


def class_b_static_a(mmsi, name):
    return bits(24, 6) + bits(0, 2) + bits(mmsi, 30) + bits(0, 2) + text(name, 20)


def class_b_static_b(mmsi, ship_type, a, b, c, d):
    return (bits(24, 6) + bits(0, 2) + bits(mmsi, 30) + bits(1, 2) + bits(ship_type, 8) + text("ABC", 3) +
            bits(0, 4) + bits(0, 20) + text("9V5678", 7) + bits(a, 9) + bits(b, 9) + bits(c, 6) + bits(d, 6) +
            bits(1, 4) + bits(0, 2))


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
