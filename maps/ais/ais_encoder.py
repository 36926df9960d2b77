"""An AIS encoder written apart from dqsd's decoder, for the shipped samples.

ITU-R M.1371-5 field layouts (types 1-3, 5, 18, 24), IEC 61162-1 6-bit armouring with fill bits and
checksums, NMEA 4 tag blocks with c: Unix times. The samples are read by `dqsd ais` and
`dqsd plan --ais`, so that the decoder under test reads files it did not write.
"""
import functools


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
