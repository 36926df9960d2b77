#!/usr/bin/env python3
"""Writes strait-tss/DQSDTS01.000: the strait cell of make_strait_s57.py (land, shoal, restricted
area, deep water) with ships' routeing measures added, by GDAL's S57 writer (Debian gdal-bin):

- a traffic separation scheme in the western part (103.83-103.88 E): an eastbound lane (TSSLPT,
  ORIENT 090) south of a separation zone (TSEZNE) and a westbound lane (ORIENT 270) north of it, as
  rule 10 and the keep-to-starboard convention arrange them;
- a two-way fairway (FAIRWY, ORIENT 090 as its axis, TRAFIC 4) in the middle part (103.92-104.02 E),
  east of the middle bank and west of the anchorage.

The measures are made up for the fictional strait; they are not from any chart. Run it to
regenerate the cell; the output is deterministic.
"""
import os

from make_strait_s57 import HERE, strait_areas, write_cell

# S-57 object classes and their OBJL codes (IHO S-57 Appendix A; GDAL's s57objectclasses.csv).
TSSLPT, TSEZNE, FAIRWY = 148, 150, 51


def box(lon0, lon1, lat0, lat1):
    return [[lon0, lat0], [lon1, lat0], [lon1, lat1], [lon0, lat1]]


def routeing_areas():
    west, east = 103.83, 103.88
    return [
        ("TSSLPT", TSSLPT, {"OBJNAM": "eastbound-lane", "ORIENT": 90.0}, box(west, east, 1.1800, 1.1975)),
        ("TSEZNE", TSEZNE, {"OBJNAM": "separation-zone"}, box(west, east, 1.1975, 1.2025)),
        ("TSSLPT", TSSLPT, {"OBJNAM": "westbound-lane", "ORIENT": 270.0}, box(west, east, 1.2025, 1.2200)),
        ("FAIRWY", FAIRWY, {"OBJNAM": "middle-fairway", "ORIENT": 90.0, "TRAFIC": 4},
         box(103.92, 104.02, 1.1820, 1.2180)),
    ]


def main():
    write_cell(strait_areas() + routeing_areas(), os.path.join(HERE, "strait-tss", "DQSDTS01.000"))


if __name__ == "__main__":
    main()
