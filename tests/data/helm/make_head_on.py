#!/usr/bin/env python3
"""Writes head-on.nmea: a recorded NMEA 0183 stream of a head-on encounter for `dqsd helm --fast`.

Closed-form kinematics, no dqsd code: the own ship (MMSI 563000100) sails due north at 12 kn from
1.2 N 103.8 E for 30 minutes, as recorded (she does not answer the helm: the recording is open
loop); a tanker (MMSI 563000200) comes due south at 12 kn from 8 nm ahead, 100 m east of the own
track, so that the straight-line CPA is 100 m after 20 minutes (closing at 24 kn).

Own ship, every second: RMC and HDT; every 10 s also GGA, VTG, ROT and RSA. The tanker, by AIS
(encoded by maps/ais/ais_encoder.py, apart from dqsd's decoder): a type 1 position every 10 s from
t = 60 s on, a type 5 static report every 6 min. Also, for the fault counts: a sentence with a
bad checksum, two well-formed sentences of kinds the helm does not use ($GPGSV, $GPZDA) and one
line that is no sentence at all. Positions use the length of a degree on WGS 84 (the series
111132.92 - 559.82 cos 2phi + 1.175 cos 4phi m per degree of latitude and
111412.84 cos phi - 93.5 cos 3phi per degree of longitude), so a metre here is a metre in dqsd's
projection to about 1e-5.

Run it to regenerate the file; the output is deterministic.
"""
import functools
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "..", "maps", "ais"))
from ais_encoder import position, sentences, static_voyage  # noqa: E402

T0 = 1797494400  # 2026-12-17T08:00:00Z
KN = 1852.0 / 3600.0
LAT0, LON0 = 1.2, 103.8
PHI = math.radians(LAT0)
M_PER_DEG_LAT = 111132.92 - 559.82 * math.cos(2 * PHI) + 1.175 * math.cos(4 * PHI)
M_PER_DEG_LON = 111412.84 * math.cos(PHI) - 93.5 * math.cos(3 * PHI)


def checksum(body):
    return "%02X" % functools.reduce(lambda a, c: a ^ ord(c), body, 0)


def sentence(body):
    return "$%s*%s" % (body, checksum(body))


def lat_field(lat):
    d = int(abs(lat))
    return "%02d%07.4f,%s" % (d, (abs(lat) - d) * 60, "N" if lat >= 0 else "S")


def lon_field(lon):
    d = int(abs(lon))
    return "%03d%07.4f,%s" % (d, (abs(lon) - d) * 60, "E" if lon >= 0 else "W")


def hms(t):
    s = t % 86400
    return "%02d%02d%05.2f" % (s // 3600, (s // 60) % 60, s % 60)


def own(t):
    """Own ship at t seconds: north at 12 kn."""
    return LAT0 + 12 * KN * t / M_PER_DEG_LAT, LON0


def tanker(t):
    """The tanker at t seconds: south at 12 kn from 8 nm ahead, 100 m east."""
    north = 8 * 1852.0 - 12 * KN * t
    return LAT0 + north / M_PER_DEG_LAT, LON0 + 100.0 / M_PER_DEG_LON


lines = [
    "# A head-on encounter for `dqsd helm --fast` (tests/data/helm/make_head_on.py; closed-form",
    "# kinematics, AIS by maps/ais/ais_encoder.py). Scenario: tests/data/helm/head-on.yaml.",
]
for t in range(0, 1801):
    lat, lon = own(t)
    utc = T0 + t
    lines.append(sentence("GPRMC,%s,A,%s,%s,12.0,0.0,171226,,,A" % (hms(utc), lat_field(lat), lon_field(lon))))
    lines.append(sentence("HEHDT,0.0,T"))
    if t % 10 == 0:
        lines.append(sentence("GPGGA,%s,%s,%s,1,09,0.9,12.0,M,5.0,M,," % (hms(utc), lat_field(lat), lon_field(lon))))
        lines.append(sentence("GPVTG,0.0,T,,M,12.0,N,22.2,K,A"))
        lines.append(sentence("TIROT,0.0,A"))
        lines.append(sentence("AGRSA,0.0,A,,"))
    if t >= 60 and t % 360 == 60:
        lines += sentences(static_voyage(563000200, "SOUTHBOUND", 80, 160, 40, 16, 16, 10.5, "SINGAPORE"),
                           utc, seq=str((t // 360) % 10))
    if t >= 60 and t % 10 == 0:
        tl, tn = tanker(t)
        lines += sentences(position(563000200, tl, tn, 12.0, 180.0, 180), utc)
    if t == 300:
        lines.append(sentence("GPGSV,1,1,01,05,40,083,46"))
        lines.append(sentence("GPZDA,%s,17,12,2026,00,00" % hms(utc)))
        bad = sentence("GPRMC,%s,A,%s,%s,12.0,0.0,171226,,,A" % (hms(utc), lat_field(lat), lon_field(lon)))
        lines.append(bad[:-2] + ("00" if bad[-2:] != "00" else "01"))  # a wrong checksum
        lines.append("garbage on the line")

with open(os.path.join(HERE, "head-on.nmea"), "w") as f:
    f.write("\n".join(lines) + "\n")
