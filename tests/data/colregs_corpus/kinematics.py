#!/usr/bin/env python3
"""Sail the own routes and targets of cases.yaml and print the geometry.

Independent checking tool for the COLREGs label corpus in this folder.
Standard library only, except that it uses PyYAML when it is installed;
otherwise it falls back to a tiny parser that reads the subset of YAML
used by cases.yaml (block mappings/sequences, flow mappings/lists,
scalars, '>-' folded strings, comments).

Motion model (the one the corpus is labelled against):
  * own ship starts at start_nm with the course/speed of the t_s: 0 order,
    heading = course, no drift;
  * at each later order's t_s it starts turning toward the new course at
    0.5 deg/s (the shorter way unless 'turn: port|starboard' is given) and
    holds the course when reached; the speed changes toward the new speed
    at 0.05 kn/s; both at the same time; a new order replaces an
    unfinished one;
  * position integrates speed along heading, 1-second Euler steps;
  * 1 nm = 1852 m, 1 kn = 1 nm/h;
  * targets sail at constant course and speed from start_nm, or along
    waypoints_nm (start_nm is the first point) at their constant speed,
    turning instantly at each waypoint and keeping the last leg's course.

Usage:  python3 kinematics.py [cases.yaml] [--case ID] [--summary]
        python3 kinematics.py --file restricted_visibility.yaml [--case ID] [--summary]
        python3 kinematics.py --file narrow_channel.yaml [--case ID] [--summary]
        python3 kinematics.py --file multi_ship.yaml [--case ID] --detail
        python3 kinematics.py --file traffic_separation.yaml [--case ID] [--summary]
        (the file's format and label vocabulary are checked on every run;
        --summary prints one line per case and target; --file NAME reads
        NAME from this folder unless it is a path that exists)

Cases with 'visibility: restricted' (restricted_visibility.yaml) are checked
against the Rule 19 vocabulary and get an extra "Rule 19 view" block in the
full report: at each own order the course change and its side, the target's
relative bearing (forward of / abaft the beam), whether the turn is toward
the target's side, whether own is overtaking the target (own more than
22.5 deg abaft the target's beam), the straight-line CPA just before and
after the order, the deviation from the original course, and whether the
target is past and clear; then where the range first comes within 2 nm and
when the target is first past and clear.

Cases with a 'chart' (narrow_channel.yaml) get a "Rule 9 view" block: each
channel's axis, width and length; the own route's length in the channels,
along them (heading within 45 deg of the axis) and on the starboard half
(signed lateral offset > 0, positive to starboard of the direction
sailed); each crossing of a channel boundary with its angle to the axis
(90 = right angle); a table every 120 s of the channel each ship is in,
its signed offset and its angle to the axis; and, per target, both ships'
offsets at the least distance. The summary adds one line per case.
Cases whose chart has 'lanes' (traffic_separation.yaml) get a "Rule 10
view" instead: each lane, separation zone and inshore zone; the 10(a)
windows per target; every transit of each area (entry/exit through a side,
an end, the start or the finish; CROSSING or USES), per lane transit the
theta range, the longest run and total of not-along, oblique, against and
outside-crossing-band time and the counted time; the near_scheme time per
lane/zone; the route faults derived by the project's readings, with a
LABEL MISMATCH line when they differ from expected.route, and a MARGIN line
when a window 120 s narrower or wider would change them.
--detail (used for multi_ship.yaml; off by default, so the output for the
other files is unchanged) adds, for every case, the same per-order block
("order view") and, per target, the first time the range is within 5, 3, 2
and 1 nm with the straight-line CPA then.
"""

import math
import os
import sys

TURN_RATE_DEG_S = 0.5
ACCEL_KN_S = 0.05
DT = 1.0


# --------------------------------------------------------------------------
# YAML loading
# --------------------------------------------------------------------------

def _scalar(tok):
    tok = tok.strip()
    if tok == "":
        return None
    if (tok[0] == tok[-1]) and tok[0] in "\"'" and len(tok) >= 2:
        s = tok[1:-1]
        if tok[0] == '"':
            s = s.replace('\\"', '"').replace("\\\\", "\\")
        else:
            s = s.replace("''", "'")
        return s
    if tok in ("null", "~"):
        return None
    if tok in ("true", "True"):
        return True
    if tok in ("false", "False"):
        return False
    try:
        return int(tok)
    except ValueError:
        pass
    try:
        return float(tok)
    except ValueError:
        return tok


def _flow(text):
    """Parse a flow value: [..], {..} or a scalar."""
    pos = [0]

    def ws():
        while pos[0] < len(text) and text[pos[0]] in " \t":
            pos[0] += 1

    def value():
        ws()
        c = text[pos[0]]
        if c == "[":
            pos[0] += 1
            out = []
            ws()
            if text[pos[0]] == "]":
                pos[0] += 1
                return out
            while True:
                out.append(value())
                ws()
                c = text[pos[0]]
                pos[0] += 1
                if c == "]":
                    return out
        if c == "{":
            pos[0] += 1
            out = {}
            ws()
            if text[pos[0]] == "}":
                pos[0] += 1
                return out
            while True:
                ws()
                start = pos[0]
                while text[pos[0]] != ":":
                    pos[0] += 1
                key = _scalar(text[start:pos[0]])
                pos[0] += 1
                out[key] = value()
                ws()
                c = text[pos[0]]
                pos[0] += 1
                if c == "}":
                    return out
        if c in "\"'":
            q = c
            start = pos[0]
            pos[0] += 1
            while text[pos[0]] != q or text[pos[0] - 1] == "\\":
                pos[0] += 1
            pos[0] += 1
            return _scalar(text[start:pos[0]])
        start = pos[0]
        while pos[0] < len(text) and text[pos[0]] not in ",]}":
            pos[0] += 1
        return _scalar(text[start:pos[0]])

    return value()


def _strip_comment(line):
    out, q = [], None
    for i, c in enumerate(line):
        if q:
            if c == q:
                q = None
        elif c in "\"'":
            q = c
        elif c == "#" and (i == 0 or line[i - 1] in " \t"):
            break
        out.append(c)
    return "".join(out).rstrip()


def tiny_yaml_load(text):
    """Minimal YAML subset loader (enough for cases.yaml)."""
    raw = text.splitlines()
    lines = []  # (indent, content, raw_line)
    for r in raw:
        s = _strip_comment(r)
        if s.strip() == "":
            lines.append((None, "", r))
            continue
        lines.append((len(s) - len(s.lstrip(" ")), s.strip(), r))
    idx = [0]

    def next_sig(i):
        while i < len(lines) and lines[i][0] is None:
            i += 1
        return i

    def folded(min_indent):
        parts = []
        while idx[0] < len(lines):
            ind, content, r = lines[idx[0]]
            rind = len(r) - len(r.lstrip(" "))
            if r.strip() and rind < min_indent:
                break
            if r.strip():
                parts.append(r.strip())
            idx[0] += 1
        return " ".join(parts)

    def parse_value_after_key(rest, indent):
        rest = rest.strip()
        if rest in (">-", ">", "|", "|-"):
            return folded(indent + 1)
        if rest == "":
            j = next_sig(idx[0])
            if j < len(lines) and lines[j][0] is not None and (
                    lines[j][0] > indent or
                    (lines[j][0] == indent and lines[j][1].startswith("- "))):
                idx[0] = j
                return block(lines[j][0])
            return None
        return _flow(rest)

    def split_key(content):
        q = None
        for i, c in enumerate(content):
            if q:
                if c == q:
                    q = None
            elif c in "\"'":
                q = c
            elif c == ":" and (i + 1 == len(content) or content[i + 1] == " "):
                return content[:i].strip(), content[i + 1:]
        return None, None

    def block(indent):
        idx[0] = next_sig(idx[0])
        ind, content, _ = lines[idx[0]]
        if content.startswith("- ") or content == "-":
            out = []
            while True:
                idx[0] = next_sig(idx[0])
                if idx[0] >= len(lines):
                    return out
                ind, content, r = lines[idx[0]]
                if ind != indent or not (content.startswith("- ") or content == "-"):
                    return out
                item = content[2:].strip()
                key, rest = split_key(item) if item and item[0] not in "[{\"'" else (None, None)
                if key is not None:
                    # mapping that starts on the dash line
                    sub_indent = indent + 2
                    lines[idx[0]] = (sub_indent, item, r)
                    out.append(block(sub_indent))
                else:
                    idx[0] += 1
                    out.append(_flow(item))
        out = {}
        while True:
            idx[0] = next_sig(idx[0])
            if idx[0] >= len(lines):
                return out
            ind, content, _ = lines[idx[0]]
            if ind != indent or content.startswith("- "):
                return out
            key, rest = split_key(content)
            idx[0] += 1
            out[_scalar(key)] = parse_value_after_key(rest, indent)

    return block(lines[next_sig(0)][0])


def load_cases(path):
    with open(path) as f:
        text = f.read()
    try:
        import yaml  # type: ignore
        data = yaml.safe_load(text)
    except ImportError:
        data = tiny_yaml_load(text)
    return data["cases"]


# --------------------------------------------------------------------------
# Kinematics
# --------------------------------------------------------------------------

def norm360(a):
    a = math.fmod(a, 360.0)
    return a + 360.0 if a < 0 else a


def norm180(a):
    a = norm360(a)
    return a - 360.0 if a > 180.0 else a


def vel(course_deg, speed_kn):
    """Velocity (north, east) in nm/h."""
    r = math.radians(course_deg)
    return speed_kn * math.cos(r), speed_kn * math.sin(r)


def simulate_own(own, duration_s):
    """Return list of (t, n, e, heading, speed) for t = 0..duration_s."""
    orders = sorted(own["orders"], key=lambda o: o["t_s"])
    if not orders or orders[0]["t_s"] != 0:
        raise ValueError("first order must be at t_s: 0")
    n, e = float(own["start_nm"][0]), float(own["start_nm"][1])
    hdg = norm360(float(orders[0]["course_deg"]))
    spd = float(orders[0]["speed_kn"])
    cmd_c, cmd_s, turn_sign = hdg, spd, 0
    k = 1
    out = [(0, n, e, hdg, spd)]
    t = 0
    steps = int(round(duration_s / DT))
    for _ in range(steps):
        while k < len(orders) and orders[k]["t_s"] <= t:
            o = orders[k]
            cmd_c = norm360(float(o["course_deg"]))
            cmd_s = float(o["speed_kn"])
            diff = norm180(cmd_c - hdg)
            want = o.get("turn")
            if want == "port":
                turn_sign = -1
            elif want == "starboard":
                turn_sign = 1
            else:
                turn_sign = 1 if diff >= 0 else -1
            k += 1
        # heading
        if turn_sign != 0:
            remaining = norm360((cmd_c - hdg) * turn_sign)
            if remaining <= TURN_RATE_DEG_S * DT or remaining >= 360.0 - 1e-9:
                hdg = cmd_c
                turn_sign = 0
            else:
                hdg = norm360(hdg + turn_sign * TURN_RATE_DEG_S * DT)
        # speed
        if spd != cmd_s:
            ds = cmd_s - spd
            step = ACCEL_KN_S * DT
            spd = cmd_s if abs(ds) <= step else spd + math.copysign(step, ds)
        vn, ve = vel(hdg, spd)
        n += vn * DT / 3600.0
        e += ve * DT / 3600.0
        t += DT
        out.append((int(round(t)), n, e, hdg, spd))
    return out


class Target:
    def __init__(self, spec):
        self.id = str(spec["id"])
        self.speed = float(spec["speed_kn"])
        start = (float(spec["start_nm"][0]), float(spec["start_nm"][1]))
        wps = spec.get("waypoints_nm") or []
        self.points = [start] + [(float(p[0]), float(p[1])) for p in wps]
        self.legs = []  # (t_start_s, n0, e0, course, length_nm)
        t = 0.0
        for a, b in zip(self.points, self.points[1:]):
            dn, de = b[0] - a[0], b[1] - a[1]
            length = math.hypot(dn, de)
            if length < 1e-9:
                continue
            course = norm360(math.degrees(math.atan2(de, dn)))
            self.legs.append((t, a[0], a[1], course, length))
            t += length / self.speed * 3600.0 if self.speed > 0 else 1e12
        if self.legs:
            self.final_course = self.legs[-1][3]
        else:
            self.final_course = norm360(float(spec["course_deg"]))
        self.final_start = (t, self.points[-1][0], self.points[-1][1])
        self.turn_times = [leg[0] for leg in self.legs[1:]] + (
            [t] if self.legs else [])

    def state(self, t):
        """(n, e, course) at time t seconds."""
        for (t0, n0, e0, c, length) in self.legs:
            t1 = t0 + length / self.speed * 3600.0
            if t < t1:
                vn, ve = vel(c, self.speed)
                dt = (t - t0) / 3600.0
                return n0 + vn * dt, e0 + ve * dt, c
        t0, n0, e0 = self.final_start
        vn, ve = vel(self.final_course, self.speed)
        dt = (t - t0) / 3600.0
        return n0 + vn * dt, e0 + ve * dt, self.final_course


def straight_cpa(on, oe, oc, os_, tn, te, tc, ts):
    """Straight-line CPA distance (nm) and time from now (s)."""
    pn, pe = tn - on, te - oe
    von, voe = vel(oc, os_)
    vtn, vte = vel(tc, ts)
    vn, ve = vtn - von, vte - voe
    v2 = vn * vn + ve * ve
    if v2 < 1e-12:
        return math.hypot(pn, pe), float("inf")
    tcpa_h = -(pn * vn + pe * ve) / v2
    d = math.hypot(pn + vn * tcpa_h, pe + ve * tcpa_h)
    return d, tcpa_h * 3600.0


def true_bearing(fn, fe, tn, te):
    return norm360(math.degrees(math.atan2(te - fe, tn - fn)))


def side(rel):
    rel = norm360(rel)
    if rel < 1e-6 or abs(rel - 180.0) < 1e-6:
        return "dead ahead/astern"
    return "starboard" if rel < 180.0 else "port"


def bow_crossings(rows, col):
    """Times/ranges at which the bearing in rows[.][col] (relative to a
    ship's heading) passes from one side of her bow to the other."""
    out, last = [], None
    for row in rows:
        x = norm180(row[col])
        if abs(x) >= 90.0:
            last = None
            continue
        if abs(x) < 0.5:
            continue
        s = x > 0
        if last is not None and s != last:
            out.append((row[0], row[1]))
        last = s
    return out


def analyse(case):
    dur = int(case["duration_s"])
    own = simulate_own(case["own"], dur)
    res = {"id": case["id"], "own": own, "targets": {}}
    orders = sorted(case["own"]["orders"], key=lambda o: o["t_s"])
    for spec in case.get("targets", []):
        tg = Target(spec)
        rows = []
        for (t, n, e, h, s) in own:
            tn, te, tc = tg.state(t)
            r = math.hypot(tn - n, te - e)
            brg = true_bearing(n, e, tn, te)
            rel = norm360(brg - h)  # target's relative bearing from own
            # own's bearing relative to target's heading
            rel_from_t = norm360(true_bearing(tn, te, n, e) - tc)
            rows.append((t, r, rel, rel_from_t, tn, te, tc))
        t0 = rows[0]
        o0 = own[0]
        cpa0, tcpa0 = straight_cpa(o0[1], o0[2], o0[3], o0[4],
                                   t0[4], t0[5], t0[6], tg.speed)
        imin = min(range(len(rows)), key=lambda i: rows[i][1])
        # bow-crossing events: the bearing relative to the other's heading
        # changes side (clearly, by more than 0.5 deg) while forward of her beam
        own_cross_t_bow = bow_crossings(rows, 3)  # own crosses target's bow
        t_cross_own_bow = bow_crossings(rows, 2)  # target crosses own bow
        at_orders = []
        for o in orders:
            t = int(o["t_s"])
            if t > dur:
                continue
            (tt, n, e, h, s) = own[t]
            rr = rows[t]
            d, tc = straight_cpa(n, e, h, s, rr[4], rr[5], rr[6], tg.speed)
            at_orders.append({"t": t, "range": rr[1], "rel": rr[2],
                              "cpa": d, "tcpa": tc, "hdg": h, "spd": s,
                              "order": (o["course_deg"], o["speed_kn"])})
        # first time within 5 nm (or t=0 if already inside)
        i5 = next((i for i, r in enumerate(rows) if r[1] <= 5.0), None)
        # last row
        last, prev = rows[-1], rows[-2]
        # target's own turn times (waypoints)
        t_turns = []
        for tt in tg.turn_times:
            if tt <= dur:
                i = int(round(tt))
                (_, n, e, h, s) = own[i]
                rr = rows[i]
                # straight-line CPA as seen just after the target's turn
                tn2, te2, tc2 = tg.state(tt + 1.0)
                d, tc = straight_cpa(n, e, h, s, tn2, te2, tc2, tg.speed)
                t_turns.append({"t": tt, "range": rr[1], "rel": rr[2],
                                "cpa_after": d, "tcpa_after": tc,
                                "course_after": tc2})
        res["targets"][tg.id] = {
            "cpa0": cpa0, "tcpa0": tcpa0,
            "range0": t0[1], "rel0": t0[2], "rel_from_t0": t0[3],
            "min_d": rows[imin][1], "t_min": rows[imin][0],
            "rel_at_min": rows[imin][2], "side": side(rows[imin][2]),
            "own_crosses_bow": own_cross_t_bow,
            "crosses_own_bow": t_cross_own_bow,
            "at_orders": at_orders,
            "at5": (None if i5 is None else
                    {"t": rows[i5][0], "range": rows[i5][1],
                     "rel": rows[i5][2], "rel_from_t": rows[i5][3]}),
            "end": {"t": last[0], "range": last[1], "rel": last[2],
                    "opening": last[1] > prev[1],
                    "abaft_beam": 90.0 < last[2] < 270.0},
            "target_turns": t_turns,
            "rows": rows,
        }
    return res


# --------------------------------------------------------------------------
# Reporting
# --------------------------------------------------------------------------

def fmt_t(t):
    if t == float("inf"):
        return "inf"
    sign = "-" if t < 0 else ""
    t = int(round(abs(t)))
    return "%s%dm%02ds" % (sign, t // 60, t % 60)


def report(case, res, out=sys.stdout):
    w = out.write
    w("=" * 78 + "\n")
    w("case %s  (duration %d s)\n" % (case["id"], case["duration_s"]))
    own = res["own"]
    o0 = own[0]
    w("  own start %.2f/%.2f  course %.1f  speed %.1f kn\n"
      % (o0[1], o0[2], o0[3], o0[4]))
    oe = own[-1]
    w("  own end   t=%d  %.2f/%.2f  heading %.1f  speed %.1f kn\n"
      % (oe[0], oe[1], oe[2], oe[3], oe[4]))
    exp = case.get("expected", {})
    for tid, m in res["targets"].items():
        e = exp.get(tid, {})
        w("  target %s  [label: %s / %s %s]\n"
          % (tid, e.get("situation"), e.get("verdict"), e.get("faults")))
        w("    t=0: range %.2f nm, rel bearing %.1f, own bears %.1f rel from target's head\n"
          % (m["range0"], m["rel0"], m["rel_from_t0"]))
        w("    straight-line CPA at t=0: %.2f nm at %s (t=%.0f s)\n"
          % (m["cpa0"], fmt_t(m["tcpa0"]), m["tcpa0"]))
        if m["at5"]:
            a = m["at5"]
            w("    first within 5 nm: t=%d s, range %.2f, rel bearing %.1f, own %.1f rel from target's head\n"
              % (a["t"], a["range"], a["rel"], a["rel_from_t"]))
        for a in m["at_orders"]:
            w("    order t=%5d s -> course %s speed %s: range %.2f nm, rel %.1f, "
              "hdg %.1f spd %.1f, straight CPA then %.2f nm in %s\n"
              % (a["t"], a["order"][0], a["order"][1], a["range"], a["rel"],
                 a["hdg"], a["spd"], a["cpa"], fmt_t(a["tcpa"])))
        for a in m["target_turns"]:
            w("    target turns t=%6.0f s to %.1f: range %.2f, rel %.1f, "
              "straight CPA after %.2f nm in %s\n"
              % (a["t"], a["course_after"], a["range"], a["rel"],
                 a["cpa_after"], fmt_t(a["tcpa_after"])))
        w("    least distance on sailed route: %.2f nm at t=%d s, target on own %s side (rel %.1f)\n"
          % (m["min_d"], m["t_min"], m["side"], m["rel_at_min"]))
        for (t, r) in m["own_crosses_bow"]:
            w("    own crosses ahead of target's bow at t=%d s, range %.2f nm\n" % (t, r))
        for (t, r) in m["crosses_own_bow"]:
            w("    target crosses ahead of own bow at t=%d s, range %.2f nm\n" % (t, r))
        en = m["end"]
        w("    end: range %.2f nm %s, rel %.1f (%s)\n"
          % (en["range"], "opening" if en["opening"] else "CLOSING",
             en["rel"], "abaft beam" if en["abaft_beam"] else "FORWARD of beam"))

def _own_at(own, t):
    t = max(0, min(int(round(t)), len(own) - 1))
    return own[t]


def rv_report(case, res, out=sys.stdout, title="Rule 19 view"):
    """Extra lines for restricted-visibility cases (Rule 19(d), 8)."""
    w = out.write
    orders = sorted(case["own"]["orders"], key=lambda o: o["t_s"])
    own = res["own"]
    dur = int(case["duration_s"])
    c0 = norm360(float(orders[0]["course_deg"]))
    s0 = float(orders[0]["speed_kn"])
    specs = {str(t["id"]): t for t in case.get("targets", [])}
    for tid, m in res["targets"].items():
        tg = Target(specs[tid])
        rows = m["rows"]
        w("  %s of target %s:\n" % (title, tid))
        prev_c, prev_s = c0, s0
        for o in orders[1:]:
            t = int(o["t_s"])
            if t > dur:
                continue
            new_c = norm360(float(o["course_deg"]))
            new_s = float(o["speed_kn"])
            (_, n, e, h, sp) = own[t]
            rr = rows[t]
            dc = norm180(new_c - h)
            if o.get("turn") == "port" and dc > 0:
                dc -= 360.0
            elif o.get("turn") == "starboard" and dc < 0:
                dc += 360.0
            turn = ("starboard" if dc > 5.0 else
                    "port" if dc < -5.0 else "none (<=5 deg)")
            rel = norm180(rr[2])
            tside = "starboard" if rel > 0 else "port"
            fwd = abs(rel) < 90.0
            toward = (turn == tside)
            overt = 112.5 < rr[3] < 247.5
            d0, tc0 = straight_cpa(n, e, h, sp, rr[4], rr[5], rr[6], tg.speed)
            t_done = t + max(abs(dc) / TURN_RATE_DEG_S,
                             abs(new_s - sp) / ACCEL_KN_S)
            if t_done <= dur:
                (_, n1, e1, h1, s1) = _own_at(own, t_done)
                tn1, te1, tc1 = tg.state(t_done)
                d1, tcp1 = straight_cpa(n1, e1, h1, s1, tn1, te1, tc1, tg.speed)
                after = ("%.2f nm in %.1f min (at t=%d s, order complete)"
                         % (d1, tcp1 / 60.0, int(round(t_done))))
            else:
                after = "n/a (order not complete before end)"
            dev = norm180(new_c - c0)
            opening = t > 0 and rows[t][1] > rows[t - 1][1]
            w("    t=%5d s  course %05.1f -> %05.1f (%+.0f deg, %s), speed "
              "%.1f -> %.1f kn (%.2f of initial)\n"
              % (t, h, new_c, dc, turn, sp, new_s, new_s / s0 if s0 else 0))
            w("      target at range %.2f nm, rel %.1f = %.1f deg %s, %s the beam; "
              "turn %s\n"
              % (rr[1], rr[2], abs(rel), tside,
                 "FORWARD of" if fwd else "abeam/ABAFT",
                 ("TOWARD her side" if toward else
                  "away from her side" if turn in ("port", "starboard")
                  else "-")))
            w("      own bears %.1f rel from target's head (%s); range %s; "
              "%s\n"
              % (rr[3], "own OVERTAKING her" if overt else "not overtaking",
                 "opening" if opening else "closing",
                 "past and clear" if (not fwd and opening)
                 else "NOT past and clear"))
            w("      straight CPA before %.2f nm in %.1f min; after %s\n"
              % (d0, tc0 / 60.0, after))
            w("      new course %+.0f deg from original %05.1f (%s)\n"
              % (dev, c0, "WITHIN 10 deg of original" if abs(dev) <= 10.0
                 else "off the original course"))
            prev_c, prev_s = new_c, new_s
        i2 = next((i for i, r in enumerate(rows) if r[1] <= 2.0), None)
        if i2 is not None:
            (_, n, e, h, sp) = own[i2]
            r = rows[i2]
            d, tc = straight_cpa(n, e, h, sp, r[4], r[5], r[6], tg.speed)
            w("    first within 2 nm at t=%d s: rel %.1f (%s), straight CPA then "
              "%.2f nm in %.1f min\n"
              % (r[0], r[2], "forward of beam" if abs(norm180(r[2])) < 90
                 else "abaft beam", d, tc / 60.0))
        else:
            w("    never within 2 nm\n")
        ipc = next((i for i in range(1, len(rows))
                    if abs(norm180(rows[i][2])) >= 90.0
                    and rows[i][1] > rows[i - 1][1]), None)
        if ipc is not None:
            w("    first past and clear (abaft beam, opening) at t=%d s, "
              "range %.2f, rel %.1f\n" % (rows[ipc][0], rows[ipc][1], rows[ipc][2]))
        else:
            w("    never past and clear (abaft beam and opening)\n")


def milestones(case, res, out=sys.stdout):
    """First time within 5, 3, 2, 1 nm, with the straight-line CPA then."""
    w = out.write
    own = res["own"]
    specs = {str(t["id"]): t for t in case.get("targets", [])}
    for tid, m in res["targets"].items():
        tg = Target(specs[tid])
        rows = m["rows"]
        for lim in (5.0, 3.0, 2.0, 1.0):
            i = next((i for i, r in enumerate(rows) if r[1] <= lim), None)
            if i is None:
                w("    %s never within %.0f nm\n" % (tid, lim))
                continue
            (_, n, e, h, sp) = own[i]
            r = rows[i]
            d, tc = straight_cpa(n, e, h, sp, r[4], r[5], r[6], tg.speed)
            w("    %s first within %.0f nm at t=%d s: rel %.1f, own hdg %.1f "
              "spd %.1f, straight CPA then %.2f nm in %.1f min\n"
              % (tid, lim, r[0], r[2], h, sp, d, tc / 60.0))


SITUATIONS = {"head_on", "crossing_give_way", "crossing_stand_on", "overtaking",
              "overtaken", "none"}
VERDICTS = {"compliant", "violation", "not_applicable"}
FAULTS = {"port_turn", "not_well_clear", "late_action", "not_substantial",
          "resumed_before_clear", "crossed_ahead", "starboard_to_starboard",
          "stand_on_early_action", "stand_on_no_action"}


RV_SITUATIONS = {"restricted_visibility", "none"}
RV_FAULTS = {"port_turn", "turned_toward", "not_well_clear", "late_action",
             "not_substantial", "resumed_before_clear"}


# --------------------------------------------------------------------------
# Narrow channels (narrow_channel.yaml: cases with a 'chart')
# --------------------------------------------------------------------------

CHANNEL_FAULTS = {"port_side_of_channel", "impeded_channel_ship",
                  "overtook_without_room"}
SAMPLE_EVERY_S = 120


class Channel:
    """One straight channel piece: a convex quadrilateral [[n, e], x4].
    The two shorter opposite edges are its ends; the centreline joins their
    midpoints (direction: from the first end to the second)."""

    def __init__(self, spec):
        self.id = str(spec["id"])
        self.poly = [(float(p[0]), float(p[1])) for p in spec["polygon_nm"]]
        self.orientation = spec.get("orientation_deg")
        p = self.poly
        e = [math.hypot(p[(i + 1) % 4][0] - p[i][0], p[(i + 1) % 4][1] - p[i][1])
             for i in range(4)]
        # ends: the pair (0,2) or (1,3) with the smaller summed length
        k = 0 if e[0] + e[2] <= e[1] + e[3] else 1
        a0, a1 = p[k], p[k + 1]
        b0, b1 = p[k + 2], p[(k + 3) % 4]
        self.m0 = ((a0[0] + a1[0]) / 2.0, (a0[1] + a1[1]) / 2.0)
        self.m1 = ((b0[0] + b1[0]) / 2.0, (b0[1] + b1[1]) / 2.0)
        dn, de = self.m1[0] - self.m0[0], self.m1[1] - self.m0[1]
        self.length = math.hypot(dn, de)
        self.un, self.ue = dn / self.length, de / self.length
        self.axis = norm360(math.degrees(math.atan2(de, dn)))
        # width: least distance of the long sides' vertices from centreline
        self.width = 2.0 * min(abs(self._cross(q)) for q in p)
        self.end_edges = (k, k + 2)

    def _cross(self, q):
        """Signed distance of q from the centreline, positive to the
        starboard (right) of the axis direction."""
        pn, pe = q[0] - self.m0[0], q[1] - self.m0[1]
        return pe * self.un - pn * self.ue

    def contains(self, n, e):
        p, sgn = self.poly, 0
        for i in range(4):
            a, b = p[i], p[(i + 1) % 4]
            c = (b[0] - a[0]) * (e - a[1]) - (b[1] - a[1]) * (n - a[0])
            s = 1 if c > 1e-12 else -1 if c < -1e-12 else 0
            if s == 0:
                continue
            if sgn == 0:
                sgn = s
            elif s != sgn:
                return False
        return True

    def offset(self, n, e, heading):
        """Signed lateral offset (nm) positive to starboard of the direction
        sailed along the channel, and the angle (0..90) between heading and
        the channel axis."""
        d = self._cross((n, e))
        rel = norm180(heading - self.axis)
        along = abs(rel) <= 90.0
        ang = abs(rel) if along else 180.0 - abs(rel)
        return (d if along else -d), ang

    def convex(self):
        p, sgn = self.poly, 0
        for i in range(4):
            a, b, c = p[i], p[(i + 1) % 4], p[(i + 2) % 4]
            z = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0])
            s = 1 if z > 0 else -1 if z < 0 else 0
            if s == 0:
                return False
            if sgn == 0:
                sgn = s
            elif s != sgn:
                return False
        return True


def channels_of(case):
    return [Channel(c) for c in (case.get("chart") or {}).get("channels", [])]


def where(chs, n, e, heading):
    """(channel, offset, angle) of the first channel containing the point,
    or (None, None, None)."""
    for ch in chs:
        if ch.contains(n, e):
            off, ang = ch.offset(n, e, heading)
            return ch, off, ang
    return None, None, None


def check_chart(c):
    bad = []
    cid = c.get("id")
    chart = c.get("chart")
    if not isinstance(chart, dict) or not chart.get("channels"):
        return ["%s: chart without channels" % cid]
    ids = []
    for spec in chart["channels"]:
        ids.append(spec.get("id"))
        poly = spec.get("polygon_nm")
        if not isinstance(poly, list) or len(poly) != 4 or any(
                not isinstance(q, list) or len(q) != 2 for q in poly):
            bad.append("%s/%s: polygon_nm must be 4 [n, e] points" % (cid, spec.get("id")))
            continue
        ch = Channel(spec)
        if not ch.convex():
            bad.append("%s/%s: channel not a convex quadrilateral" % (cid, ch.id))
        if ch.width < 0.4 - 1e-9:
            bad.append("%s/%s: channel narrower than 0.4 nm (%.2f)" % (cid, ch.id, ch.width))
        o = spec.get("orientation_deg")
        if o is not None and not isinstance(o, (int, float)):
            bad.append("%s/%s: bad orientation_deg" % (cid, ch.id))
    if len(set(ids)) != len(ids):
        bad.append("%s: duplicate channel id" % cid)
    ships = [c["own"]] + list(c.get("targets", []))
    for s in ships:
        v = s.get("only_in_channel")
        if v not in (None, True, False):
            bad.append("%s: bad only_in_channel %r" % (cid, v))
        L = s.get("length_m")
        if L is not None and (not isinstance(L, (int, float)) or L <= 0):
            bad.append("%s: bad length_m %r" % (cid, L))
    return bad


def _own_track(own, chs):
    """Per-second (channel id, offset, angle) for the own route."""
    return [where(chs, n, e, h) for (_, n, e, h, _) in own]


def _channel_stats(case, res):
    chs = channels_of(case)
    own = res["own"]
    trk = _own_track(own, chs)
    length_in = length_stbd = length_along = 0.0
    crossings = []
    for i in range(1, len(own)):
        step = math.hypot(own[i][1] - own[i - 1][1], own[i][2] - own[i - 1][2])
        ch, off, ang = trk[i]
        if ch is not None:
            length_in += step
            if ang <= 45.0:
                length_along += step
                if off > 0.0:
                    length_stbd += step
        a, b = trk[i - 1][0], trk[i][0]
        if (a is None) != (b is None) or (a is not None and b is not None
                                          and a.id != b.id):
            # boundary crossing between samples i-1 and i
            ref = b if b is not None else a
            _, ang2 = ref.offset(own[i][1], own[i][2], own[i][3])
            kind = ("enters %s" % b.id if a is None else
                    "leaves %s" % a.id if b is None else
                    "from %s into %s" % (a.id, b.id))
            crossings.append((own[i][0], own[i][1], own[i][2], kind,
                              ang2))
    return chs, trk, length_in, length_along, length_stbd, crossings


def channel_report(case, res, out=sys.stdout):
    """Extra lines for cases with a chart (Rule 9 view)."""
    w = out.write
    chs, trk, l_in, l_al, l_st, crossings = _channel_stats(case, res)
    own = res["own"]
    dur = int(case["duration_s"])
    specs = {str(t["id"]): t for t in case.get("targets", [])}
    w("  Rule 9 view (channels; offset = nm from the centreline, + to "
      "starboard of the direction sailed):\n")
    for ch in chs:
        w("    channel %s: axis %05.1f, width %.2f nm, length %.2f nm%s\n"
          % (ch.id, ch.axis, ch.width, ch.length,
             "" if ch.orientation is None else
             ", one-way %05.1f" % float(ch.orientation)))
    w("    own%s%s: route in channel %.2f nm, of which along the channel "
      "(heading within 45 deg of the axis) %.2f nm; on the starboard half "
      "%.2f nm = %s of the along-channel length\n"
      % (" only_in_channel" if case["own"].get("only_in_channel") else "",
         (" length %s m" % case["own"]["length_m"]) if case["own"].get("length_m") else "",
         l_in, l_al, l_st,
         ("%.2f" % (l_st / l_al)) if l_al > 1e-9 else "n/a"))
    for (t, n, e, kind, x) in crossings:
        w("    own boundary crossing t=%d s at %.2f/%.2f: %s, crossing angle "
          "%.1f deg to the channel axis (90 = right angle)\n" % (t, n, e, kind, x))
    offs = [o for (c, o, a) in trk if c is not None and a <= 45.0]
    if offs:
        w("    own along-channel offset: min %+.2f, max %+.2f nm\n"
          % (min(offs), max(offs)))
    tgts = {}
    for tid in res["targets"]:
        tg = Target(specs[tid])
        rows = []
        for (t, n, e, h, s) in own:
            tn, te, tc = tg.state(t)
            rows.append(where(chs, tn, te, tc))
        tgts[tid] = rows
    # samples
    hdr = "    %6s  %-4s %7s %5s" % ("t_s", "own", "offset", "angle")
    for tid in tgts:
        hdr += "  %-4s %7s %5s" % (tid, "offset", "angle")
    w(hdr + "\n")

    def cell(x):
        c, o, a = x
        if c is None:
            return "%-4s %7s %5s" % ("-", "-", "-")
        return "%-4s %+7.2f %5.1f" % (c.id, o, a)

    for t in list(range(0, dur + 1, SAMPLE_EVERY_S)) + (
            [dur] if dur % SAMPLE_EVERY_S else []):
        line = "    %6d  %s" % (t, cell(trk[t]))
        for tid, rows in tgts.items():
            line += "  " + cell(rows[t])
        w(line + "\n")
    for tid, m in res["targets"].items():
        rows = tgts[tid]
        i = m["t_min"]
        tofs = [o for (c, o, a) in rows if c is not None and a <= 45.0]
        w("    target %s%s%s: at least distance (t=%d s, %.2f nm) own %s, "
          "target %s; target along-channel offset %s\n"
          % (tid, " only_in_channel" if specs[tid].get("only_in_channel") else "",
             (" length %s m" % specs[tid]["length_m"]) if specs[tid].get("length_m") else "",
             i, m["min_d"],
             "outside channels" if trk[i][0] is None else
             "in %s offset %+.2f (angle %.1f)" % (trk[i][0].id, trk[i][1], trk[i][2]),
             "outside channels" if rows[i][0] is None else
             "in %s offset %+.2f (angle %.1f)" % (rows[i][0].id, rows[i][1], rows[i][2]),
             ("min %+.2f max %+.2f nm" % (min(tofs), max(tofs))) if tofs else "n/a"))


def channel_summary(case, res):
    chs, trk, l_in, l_al, l_st, crossings = _channel_stats(case, res)
    offs = [o for (c, o, a) in trk if c is not None and a <= 45.0]
    print("    own: stbd-half fraction %s, offset %s, crossings %s" % (
        ("%.2f" % (l_st / l_al)) if l_al > 1e-9 else "n/a",
        ("%+.2f..%+.2f" % (min(offs), max(offs))) if offs else "n/a",
        ", ".join("t=%d %s %.0fdeg" % (t, k, x) for (t, n, e, k, x) in crossings)
        or "none"))


# --------------------------------------------------------------------------
# Traffic separation schemes (traffic_separation.yaml: charts with 'lanes')
# --------------------------------------------------------------------------

TSS_FAULTS = {"wrong_way_in_lane", "side_join_angle", "crossing_angle",
              "in_separation_zone", "inshore_zone", "near_scheme"}
TSS_ACTING = {"crossing_give_way", "head_on", "overtaking"}
ALONG_DEG, BAND_LO, BAND_HI, AGAINST_DEG = 25.0, 65.0, 115.0, 115.0
RUN_S, SIDE_DEG, BAND_TOTAL_S, AREA_S = 180, 45.0, 180, 60
NEAR_NM, NEAR_HDG_DEG, NEAR_S, WINDOW_AFTER_S = 1.0, 25.0, 300, 300
WINDOW_SLACK_S = 120


def is_tss(case):
    ch = case.get("chart")
    return isinstance(ch, dict) and "lanes" in ch


class Area:
    """A lane, separation zone or inshore zone: a convex polygon
    [[n, e], ...]. For a quadrilateral the two shorter opposite edges (by
    summed length) are its ends, the other two its sides, and its axis
    joins the midpoints of the ends. Other polygons have sides only."""

    def __init__(self, spec, kind):
        self.id = str(spec["id"])
        self.kind = kind
        self.poly = [(float(p[0]), float(p[1])) for p in spec["polygon_nm"]]
        p, m = self.poly, len(self.poly)
        self.edges = [(p[i], p[(i + 1) % m]) for i in range(m)]
        self.ends = set()
        self.direction = spec.get("direction_deg")
        if m == 4:
            L = [math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in self.edges]
            k = 0 if L[0] + L[2] <= L[1] + L[3] else 1
            self.ends = {k, k + 2}
            a0, a1 = self.edges[k]
            b0, b1 = self.edges[k + 2]
            self.m0 = ((a0[0] + a1[0]) / 2.0, (a0[1] + a1[1]) / 2.0)
            self.m1 = ((b0[0] + b1[0]) / 2.0, (b0[1] + b1[1]) / 2.0)
            dn, de = self.m1[0] - self.m0[0], self.m1[1] - self.m0[1]
            self.length = math.hypot(dn, de)
            self.axis = norm360(math.degrees(math.atan2(de, dn)))
            self.end_lines = (self.edges[k], self.edges[k + 2])
            self.width = min(self._dist_line(q, self.m0, self.m1) for q in p) * 2.0
        else:
            self.length = self.width = None
            self.axis = None
            self.end_lines = None
        self.flow = (float(self.direction) if self.direction is not None
                     else self.axis)

    @staticmethod
    def _dist_line(q, a, b):
        dn, de = b[0] - a[0], b[1] - a[1]
        L = math.hypot(dn, de)
        return abs((q[1] - a[1]) * dn - (q[0] - a[0]) * de) / L

    def convex(self):
        p, m, sgn = self.poly, len(self.poly), 0
        if m < 3:
            return False
        for i in range(m):
            a, b, c = p[i], p[(i + 1) % m], p[(i + 2) % m]
            z = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0])
            s = 1 if z > 0 else -1 if z < 0 else 0
            if s == 0:
                return False
            if sgn == 0:
                sgn = s
            elif s != sgn:
                return False
        return True

    def contains(self, n, e):
        sgn = 0
        for a, b in self.edges:
            c = (b[0] - a[0]) * (e - a[1]) - (b[1] - a[1]) * (n - a[0])
            s = 1 if c > 1e-12 else -1 if c < -1e-12 else 0
            if s == 0:
                continue
            if sgn == 0:
                sgn = s
            elif s != sgn:
                return False
        return True

    def distance(self, n, e):
        if self.contains(n, e):
            return 0.0
        best = float("inf")
        for a, b in self.edges:
            dn, de = b[0] - a[0], b[1] - a[1]
            L2 = dn * dn + de * de
            u = max(0.0, min(1.0, ((n - a[0]) * dn + (e - a[1]) * de) / L2))
            best = min(best, math.hypot(n - a[0] - u * dn, e - a[1] - u * de))
        return best

    def abreast(self, n, e):
        """Between the lines through the two ends (quadrilaterals only)."""
        if self.end_lines is None:
            return False
        sides = []
        for (a, b) in self.end_lines:
            sides.append((b[0] - a[0]) * (e - a[1]) - (b[1] - a[1]) * (n - a[0]))
        # the two end edges run in opposite senses around the polygon, so a
        # point between them is on the inner side of both: same sign
        return sides[0] * sides[1] > 0

    def edge_crossed(self, p_out, p_in):
        """Index of the edge crossed by the segment p_out -> p_in."""
        best, bu = None, None
        for i, (a, b) in enumerate(self.edges):
            r = (p_in[0] - p_out[0], p_in[1] - p_out[1])
            s = (b[0] - a[0], b[1] - a[1])
            den = r[0] * s[1] - r[1] * s[0]
            if abs(den) < 1e-15:
                continue
            qp = (a[0] - p_out[0], a[1] - p_out[1])
            u = (qp[0] * s[1] - qp[1] * s[0]) / den
            v = (qp[0] * r[1] - qp[1] * r[0]) / den
            if -1e-9 <= u <= 1 + 1e-9 and -1e-9 <= v <= 1 + 1e-9:
                if bu is None or u < bu:
                    best, bu = i, u
        if best is None:  # fallback: nearest edge to p_in
            best = min(range(len(self.edges)), key=lambda i: self._seg_d(i, p_in))
        return best

    def _seg_d(self, i, q):
        a, b = self.edges[i]
        dn, de = b[0] - a[0], b[1] - a[1]
        L2 = dn * dn + de * de
        u = max(0.0, min(1.0, ((q[0] - a[0]) * dn + (q[1] - a[1]) * de) / L2))
        return math.hypot(q[0] - a[0] - u * dn, q[1] - a[1] - u * de)

    def edge_kind(self, i):
        return "end" if i in self.ends else "side"


def theta_of(heading, flow):
    return abs(norm180(heading - flow))


def tss_areas(case):
    ch = case["chart"]
    return ([Area(s, "lane") for s in ch.get("lanes") or []],
            [Area(s, "zone") for s in ch.get("separation_zones") or []],
            [Area(s, "inshore") for s in ch.get("inshore_zones") or []])


def check_tss_chart(c):
    bad = []
    cid = c.get("id")
    ch = c.get("chart")
    if not ch.get("lanes"):
        return ["%s: chart without lanes" % cid]
    allowed = {"lanes", "separation_zones", "inshore_zones"}
    for k in ch:
        if k not in allowed:
            bad.append("%s: unknown chart key %s" % (cid, k))
    ids = []
    for key, kind in (("lanes", "lane"), ("separation_zones", "zone"),
                      ("inshore_zones", "inshore")):
        for spec in ch.get(key) or []:
            ids.append(spec.get("id"))
            poly = spec.get("polygon_nm")
            if not isinstance(poly, list) or len(poly) < 3 or any(
                    not isinstance(q, list) or len(q) != 2 for q in poly):
                bad.append("%s/%s: bad polygon_nm" % (cid, spec.get("id")))
                continue
            if kind != "inshore" and len(poly) != 4:
                bad.append("%s/%s: %s must be a quadrilateral" % (cid, spec.get("id"), kind))
                continue
            a = Area(spec, kind)
            if not a.convex():
                bad.append("%s/%s: not convex" % (cid, a.id))
            if kind == "lane":
                d = spec.get("direction_deg")
                if not isinstance(d, (int, float)):
                    bad.append("%s/%s: lane without direction_deg" % (cid, a.id))
                elif theta_of(float(d), a.axis) > 10.0 and theta_of(float(d), a.axis) < 170.0:
                    bad.append("%s/%s: direction_deg not along the lane" % (cid, a.id))
                if a.width < 1.0 - 1e-9:
                    bad.append("%s/%s: lane narrower than 1 nm (%.2f)" % (cid, a.id, a.width))
            elif spec.get("direction_deg") is not None:
                bad.append("%s/%s: direction_deg only on lanes" % (cid, a.id))
    if len(set(ids)) != len(ids):
        bad.append("%s: duplicate area id" % cid)
    ex = c.get("expected", {})
    r = ex.get("route")
    if not isinstance(r, dict):
        bad.append("%s: no expected.route" % cid)
    else:
        if r.get("verdict") not in ("compliant", "violation"):
            bad.append("%s/route: bad verdict" % cid)
        f = r.get("faults")
        if not isinstance(f, list) or any(x not in TSS_FAULTS for x in f):
            bad.append("%s/route: bad faults %r" % (cid, f))
        elif (r.get("verdict") == "violation") != bool(f):
            bad.append("%s/route: verdict/faults mismatch" % cid)
        elif len(set(f)) != len(f):
            bad.append("%s/route: duplicate fault" % cid)
        if not r.get("reason"):
            bad.append("%s/route: no reason" % cid)
        extra = set(r) - {"verdict", "faults", "reason"}
        if extra:
            bad.append("%s/route: unknown keys %s" % (cid, sorted(extra)))
    if any(str(t.get("id")) == "route" for t in c.get("targets", [])):
        bad.append("%s: a target may not be called route" % cid)
    sp = [float(o["speed_kn"]) for o in c["own"]["orders"]]
    if min(sp) < 10.0 - 1e-9 or max(sp) > 16.0 + 1e-9:
        bad.append("%s: own speed outside 10-16 kn" % cid)
    return bad


def _windows(case, res):
    """10(a) windows: {tid: dict} for targets toward which own must act."""
    out = {}
    own = res["own"]
    specs = {str(t["id"]): t for t in case.get("targets", [])}
    for tid, m in res["targets"].items():
        sit = case["expected"].get(tid, {}).get("situation")
        if sit not in TSS_ACTING:
            continue
        tg = Target(specs[tid])
        rows = m["rows"]
        s12 = s5 = None
        for i, r in enumerate(rows):
            if s5 is None and r[1] <= 5.0:
                s5 = i
            if s12 is None and r[1] <= 12.0:
                (_, n, e, h, sp) = own[i]
                d, tc = straight_cpa(n, e, h, sp, r[4], r[5], r[6], tg.speed)
                if d < 1.0 and 0.0 < tc <= 3600.0:
                    s12 = i
            if s5 is not None and s12 is not None:
                break
        cands = [x for x in (s5, s12) if x is not None]
        if not cands:
            continue
        start = min(cands)
        pac = next((i for i in range(max(1, start), len(rows))
                    if abs(norm180(rows[i][2])) >= 90.0
                    and rows[i][1] > rows[i - 1][1]), None)
        end = (len(own) - 1) if pac is None else min(len(own) - 1, pac + WINDOW_AFTER_S)
        out[tid] = {"situation": sit, "s5": s5, "s12": s12, "start": start,
                    "pac": pac, "end": end,
                    "late_start": max(cands)}
    return out


def _in_windows(wins, t, variant="nominal"):
    for w in wins.values():
        if variant == "nominal":
            a, b = w["start"], w["end"]
        elif variant == "narrow":
            a, b = w["late_start"] + WINDOW_SLACK_S, w["end"] - WINDOW_SLACK_S
        else:
            a, b = w["start"] - WINDOW_SLACK_S, w["end"] + WINDOW_SLACK_S
        if a <= t <= b:
            return True
    return False


def _transits(area, own):
    inside = [area.contains(n, e) for (_, n, e, _, _) in own]
    out, i, N = [], 0, len(own)
    while i < N:
        if not inside[i]:
            i += 1
            continue
        j = i
        while j + 1 < N and inside[j + 1]:
            j += 1
        if i == 0:
            ek, ei = "start", None
        else:
            ei = area.edge_crossed((own[i - 1][1], own[i - 1][2]), (own[i][1], own[i][2]))
            ek = area.edge_kind(ei)
        if j == N - 1:
            xk, xi = "finish", None
        else:
            xi = area.edge_crossed((own[j + 1][1], own[j + 1][2]), (own[j][1], own[j][2]))
            xk = area.edge_kind(xi)
        crossing = (ek == "side" and xk == "side" and ei != xi)
        out.append({"t_in": i, "t_out": j, "entry": ek, "entry_edge": ei,
                    "exit": xk, "exit_edge": xi, "crossing": crossing,
                    "dur": j - i + 1})
        i = j + 1
    return out


def _run_stats(flags):
    """Longest run of True in a row, and the total."""
    best = cur = tot = 0
    for f in flags:
        if f:
            cur += 1
            tot += 1
            best = max(best, cur)
        else:
            cur = 0
    return best, tot


def tss_analyse(case, res):
    own = res["own"]
    lanes, zones, inshore = tss_areas(case)
    wins = _windows(case, res)
    N = len(own)
    variants = ("nominal", "narrow", "wide")
    inwin = {v: [_in_windows(wins, t, v) for t in range(N)] for v in variants}
    info = {"lanes": [], "zones": [], "inshore": [], "near": [],
            "windows": wins, "faults": {}, "evidence": {v: {} for v in variants}}
    found = {v: set() for v in variants}

    def note(v, fault, text):
        found[v].add(fault)
        info["evidence"][v].setdefault(fault, []).append(text)

    for ln in lanes:
        for tr in _transits(ln, own):
            ts = range(tr["t_in"], tr["t_out"] + 1)
            th = [theta_of(own[t][3], ln.flow) for t in ts]
            st = {"tr": tr, "theta_in": th[0], "theta_out": th[-1]}
            st["not_along"] = _run_stats([x > ALONG_DEG for x in th])
            st["oblique"] = _run_stats([ALONG_DEG < x <= AGAINST_DEG and not
                                        (BAND_LO <= x <= BAND_HI) for x in th])
            st["band"] = _run_stats([x >= BAND_LO and x <= BAND_HI for x in th])
            st["against"] = _run_stats([x > AGAINST_DEG for x in th])
            st["outside_band"] = _run_stats([not (BAND_LO <= x <= BAND_HI) for x in th])
            st["hdg_in"], st["hdg_out"] = own[tr["t_in"]][3], own[tr["t_out"]][3]
            st["min_theta"], st["max_theta"] = min(th), max(th)
            st["win"] = {}
            for v in variants:
                w = [inwin[v][t] for t in ts]
                st["win"][v] = sum(w)
                if not tr["crossing"]:
                    flags = [x > ALONG_DEG and (not wi or x > AGAINST_DEG)
                             for x, wi in zip(th, w)]
                    run, tot = _run_stats(flags)
                    st.setdefault("counted_run", {})[v] = (run, tot)
                    if run >= RUN_S:
                        note(v, "wrong_way_in_lane", "%s run %d s" % (ln.id, run))
                    if tr["entry"] == "side" and th[0] > SIDE_DEG and not w[0]:
                        note(v, "side_join_angle", "%s entry %.1f" % (ln.id, th[0]))
                    if tr["exit"] == "side" and th[-1] > SIDE_DEG and not w[-1]:
                        note(v, "side_join_angle", "%s exit %.1f" % (ln.id, th[-1]))
                else:
                    tot = sum(1 for x, wi in zip(th, w)
                              if not (BAND_LO <= x <= BAND_HI) and not wi)
                    st.setdefault("counted_band", {})[v] = tot
                    if tot >= BAND_TOTAL_S:
                        note(v, "crossing_angle", "%s %d s" % (ln.id, tot))
            info["lanes"].append((ln, st))
    for group, key, fault in ((zones, "zones", "in_separation_zone"),
                              (inshore, "inshore", "inshore_zone")):
        for z in group:
            for tr in _transits(z, own):
                info[key].append((z, tr))
                if tr["crossing"] or tr["dur"] < AREA_S:
                    continue
                if fault == "inshore_zone" and tr["exit"] == "finish":
                    continue
                for v in variants:
                    note(v, fault, "%s %d s" % (z.id, tr["dur"]))
    scheme = lanes + zones
    for a in scheme:
        tot = {"all": 0}
        for v in variants:
            tot[v] = 0
        closest = None
        for t in range(N):
            (_, n, e, h, _) = own[t]
            if any(x.contains(n, e) for x in scheme):
                continue
            d = a.distance(n, e)
            if d > NEAR_NM or not a.abreast(n, e):
                continue
            th = theta_of(h, a.flow)
            if min(th, 180.0 - th) > NEAR_HDG_DEG:
                continue
            tot["all"] += 1
            closest = d if closest is None else min(closest, d)
            for v in variants:
                if not inwin[v][t]:
                    tot[v] += 1
        # beside distances (any heading, abreast, outside the scheme)
        info["near"].append((a, tot, closest))
        for v in variants:
            if tot[v] >= NEAR_S:
                note(v, "near_scheme", "%s %d s" % (a.id, tot[v]))
    info["faults"] = {v: sorted(found[v]) for v in variants}
    return info


def _fmt_edge(kind, t):
    return "%s (t=%d s)" % (kind, t)


def tss_report(case, res, out=sys.stdout):
    w = out.write
    info = tss_analyse(case, res)
    own = res["own"]
    w("  Rule 10 view (theta = angle between own heading and the lane's "
      "direction, 0..180; along <= 25, crossing band 65-115, against > 115):\n")
    for kind, key in (("lane", "lanes"), ("zone", "separation_zones"),
                      ("inshore", "inshore_zones")):
        for spec in case["chart"].get(key) or []:
            a = Area(spec, kind)
            w("    %s %s: %s%s\n" % (
                kind, a.id,
                ("direction %05.1f, " % a.flow) if kind == "lane" else "",
                ("axis %05.1f, width %.2f nm, length %.2f nm" % (a.axis, a.width, a.length))
                if a.axis is not None else "%d-sided polygon" % len(a.poly)))
    for tid, wd in info["windows"].items():
        def tt(x):
            return "never" if x is None else "t=%d s" % x
        w("    10(a) window for %s (%s): from t=%d s (within 5 nm %s; risk "
          "within 12 nm %s) to t=%d s (past and clear %s + 5 min)\n"
          % (tid, wd["situation"], wd["start"], tt(wd["s5"]), tt(wd["s12"]),
             wd["end"], tt(wd["pac"])))
    if not info["windows"]:
        w("    no 10(a) window (no target toward which own must act)\n")
    for ln, st in info["lanes"]:
        tr = st["tr"]
        w("    lane %s transit t=%d..%d s (%.1f min): in via %s, out via %s: %s\n"
          % (ln.id, tr["t_in"], tr["t_out"], tr["dur"] / 60.0, tr["entry"],
             tr["exit"], "CROSSING" if tr["crossing"] else "USES the lane"))
        w("      theta min %.1f max %.1f; at entry hdg %05.1f theta %.1f; at exit "
          "hdg %05.1f theta %.1f\n" % (st["min_theta"], st["max_theta"],
                                        st["hdg_in"], st["theta_in"],
                                        st["hdg_out"], st["theta_out"]))
        for lab in ("not_along", "oblique", "against", "outside_band"):
            run, tot = st[lab]
            w("      %-12s longest run %5.1f min, total %5.1f min\n"
              % (lab.replace("_", "-"), run / 60.0, tot / 60.0))
        w("      inside 10(a) windows: %.1f min of the transit\n" % (st["win"]["nominal"] / 60.0))
        if "counted_run" in st:
            run, tot = st["counted_run"]["nominal"]
            w("      counted toward wrong_way_in_lane (outside windows, or against): "
              "longest run %.1f min, total %.1f min\n" % (run / 60.0, tot / 60.0))
        if "counted_band" in st:
            w("      counted toward crossing_angle (outside band, outside windows): "
              "%.1f min\n" % (st["counted_band"]["nominal"] / 60.0))
    for key, kind in (("zones", "separation zone"), ("inshore", "inshore zone")):
        for z, tr in info[key]:
            w("    %s %s transit t=%d..%d s (%.1f min): in via %s, out via %s: %s\n"
              % (kind, z.id, tr["t_in"], tr["t_out"], tr["dur"] / 60.0,
                 tr["entry"], tr["exit"], "CROSSING" if tr["crossing"] else "uses it"))
    for a, tot, closest in info["near"]:
        w("    near_scheme %s: %.1f min in total (of which %.1f min inside 10(a) "
          "windows)%s\n" % (a.id, tot["all"] / 60.0,
                            (tot["all"] - tot["nominal"]) / 60.0,
                            "" if closest is None else ", closest %.2f nm" % closest))
    lab = case["expected"]["route"]
    derived = info["faults"]["nominal"]
    w("    derived route faults: %s; label: %s %s\n"
      % (derived or "none", lab.get("verdict"), lab.get("faults")))
    for f, ev in info["evidence"]["nominal"].items():
        w("      %s: %s\n" % (f, "; ".join(ev)))
    _tss_mismatch(case, info, out)


def _tss_mismatch(case, info, out):
    lab = sorted(case["expected"]["route"].get("faults") or [])
    if info["faults"]["nominal"] != lab:
        out.write("    LABEL MISMATCH %s: derived %s, label %s\n"
                  % (case["id"], info["faults"]["nominal"], lab))
    for v in ("narrow", "wide"):
        if info["faults"][v] != info["faults"]["nominal"]:
            out.write("    MARGIN %s: with the %s window (+-%d s) the faults "
                      "would be %s\n" % (case["id"], v, WINDOW_SLACK_S,
                                         info["faults"][v]))


def tss_summary(case, res):
    info = tss_analyse(case, res)
    lab = case["expected"]["route"]
    parts = []
    for ln, st in info["lanes"]:
        tr = st["tr"]
        parts.append("%s %s %s->%s" % (ln.id, "X" if tr["crossing"] else "U",
                                       tr["entry"], tr["exit"]))
    print("%-44s %-5s derived %s | label %s %s | %s" % (
        case["id"], "route", ",".join(info["faults"]["nominal"]) or "-", lab["verdict"],
        ",".join(lab["faults"]) or "-", "; ".join(parts) or "no lane transit"))
    _tss_mismatch(case, info, sys.stdout)



def check_format(cases):
    """Return a list of format problems (empty when the file is sound)."""
    bad = []
    ids = [c.get("id") for c in cases]
    for i in set(ids):
        if ids.count(i) > 1:
            bad.append("duplicate id %s" % i)
    for c in cases:
        cid = c.get("id")
        for key in ("id", "description", "duration_s", "own", "targets", "expected"):
            if key not in c:
                bad.append("%s: missing %s" % (cid, key))
        orders = c["own"]["orders"]
        if orders[0]["t_s"] != 0:
            bad.append("%s: first order not at t_s 0" % cid)
        ts = [o["t_s"] for o in orders]
        if ts != sorted(ts) or len(set(ts)) != len(ts):
            bad.append("%s: order times not strictly increasing" % cid)
        for o in orders:
            if o.get("turn") not in (None, "port", "starboard"):
                bad.append("%s: bad turn %r" % (cid, o.get("turn")))
        tids = [str(t["id"]) for t in c["targets"]]
        tss = is_tss(c)
        if sorted(tids) != sorted(str(k) for k in c["expected"]
                                  if not (tss and k == "route")):
            bad.append("%s: expected keys %s != targets %s"
                       % (cid, sorted(c["expected"]), tids))
        if tss:
            bad.extend(check_tss_chart(c))
        elif c.get("chart") is not None:
            bad.extend(check_chart(c))
        vis = c.get("visibility")
        if vis not in (None, "restricted"):
            bad.append("%s: bad visibility %r" % (cid, vis))
        sits, faults = ((RV_SITUATIONS, RV_FAULTS) if vis == "restricted"
                        else (SITUATIONS, FAULTS) if tss
                        else (SITUATIONS, FAULTS | CHANNEL_FAULTS)
                        if c.get("chart") is not None
                        else (SITUATIONS, FAULTS))
        for tid, e in c["expected"].items():
            if tss and tid == "route":
                continue
            if e.get("situation") not in sits:
                bad.append("%s/%s: bad situation" % (cid, tid))
            if e.get("verdict") not in VERDICTS:
                bad.append("%s/%s: bad verdict" % (cid, tid))
            f = e.get("faults")
            if not isinstance(f, list) or any(x not in faults for x in f):
                bad.append("%s/%s: bad faults %r" % (cid, tid, f))
            elif (e["verdict"] == "violation") != bool(f):
                bad.append("%s/%s: verdict/faults mismatch" % (cid, tid))
            if (e["verdict"] == "not_applicable") != (e["situation"] == "none"):
                bad.append("%s/%s: not_applicable <-> none mismatch" % (cid, tid))
            if not e.get("reason"):
                bad.append("%s/%s: no reason" % (cid, tid))
    return bad


def main(argv):
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "cases.yaml")
    only, summary, detail = None, False, False
    args = list(argv)
    while args:
        a = args.pop(0)
        if a == "--case":
            only = args.pop(0)
        elif a == "--summary":
            summary = True
        elif a == "--detail":
            detail = True
        elif a == "--file":
            name = args.pop(0)
            path = name if os.path.exists(name) else os.path.join(
                os.path.dirname(os.path.abspath(__file__)), name)
        else:
            path = a
    cases = load_cases(path)
    problems = check_format(cases)
    for p in problems:
        print("FORMAT: " + p)
    if summary:
        print("%-44s %-3s %6s %6s %-9s %s" % ("case", "tgt", "cpa0", "least", "side", "label"))
    for c in cases:
        if only and c["id"] != only:
            continue
        res = analyse(c)
        if summary:
            for tid, m in res["targets"].items():
                e = c["expected"][tid]
                print("%-44s %-3s %6.2f %6.2f %-9s %s %s %s" % (
                    c["id"], tid, m["cpa0"], m["min_d"], m["side"],
                    e["situation"], e["verdict"], ",".join(e["faults"])))
            if is_tss(c):
                tss_summary(c, res)
            elif c.get("chart"):
                channel_summary(c, res)
        else:
            report(c, res)
            if c.get("visibility") == "restricted":
                rv_report(c, res)
            elif detail:
                rv_report(c, res, title="order view")
            if detail:
                milestones(c, res)
            if is_tss(c):
                tss_report(c, res)
            elif c.get("chart"):
                channel_report(c, res)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
