"""Stellar annual aberration from ERFA, the reference for pads' apparent places.

For each date (UTC) and star (ICRS/J2000 right ascension and declination, no proper motion)
this writes the proper direction an observer at the earth's centre sees: eraEpv00 gives the
earth's barycentric velocity (au/day, BCRS) and heliocentric distance, eraAb applies the
aberration (relativistic, with the sun's potential term). Directions stay in the ICRS frame, so
a comparison with pads rotates pads' of-date result back with the inverse of its precession.
Run through scripts/erfa-reference.sh (installs pyerfa in a virtual environment).
"""

import json
import math
import warnings

import erfa
import numpy as np

# au/day
C_AU_PER_DAY = erfa.CMPS * 86400.0 / erfa.DAU

DATES = [
    "1980-01-01T00:00:00",
    "2000-01-01T12:00:00",
    "2026-01-03T00:00:00",
    "2026-03-20T12:00:00",
    "2026-06-21T06:00:00",
    "2026-09-23T00:00:00",
    "2026-12-21T18:00:00",
    "2049-07-04T00:00:00",
]

# (label, ra_deg, dec_deg): the poles of the equator and the ecliptic, points on the ecliptic
# every 45° of longitude, and bright stars (positions rounded; they are inputs, not data).
EPS0 = math.radians(23.439291111)


def ecliptic(lon_deg, lat_deg=0.0):
    lam, beta = math.radians(lon_deg), math.radians(lat_deg)
    x = math.cos(beta) * math.cos(lam)
    y = math.cos(beta) * math.sin(lam) * math.cos(EPS0) - math.sin(beta) * math.sin(EPS0)
    z = math.cos(beta) * math.sin(lam) * math.sin(EPS0) + math.sin(beta) * math.cos(EPS0)
    return math.degrees(math.atan2(y, x)) % 360.0, math.degrees(math.asin(z))


STARS = [("north celestial pole", 0.0, 89.9), ("south celestial pole", 180.0, -89.9)]
STARS.append(("north ecliptic pole",) + ecliptic(0.0, 90.0))
STARS.append(("south ecliptic pole",) + ecliptic(0.0, -90.0))
STARS += [(f"ecliptic {lon}", *ecliptic(lon)) for lon in range(0, 360, 45)]
STARS += [
    ("Sirius", 101.287155, -16.716116),
    ("Canopus", 95.987958, -52.695661),
    ("Vega", 279.234735, 38.783689),
    ("Polaris", 37.954561, 89.264109),
    ("Achernar", 24.428523, -57.236753),
]


def main():
    # ERFA flags years past its leap-second table as "dubious"; TT − UTC there only shifts the
    # date by a second or so, nothing to the aberration.
    warnings.filterwarnings("ignore", category=erfa.ErfaWarning)
    rows = []
    for date in DATES:
        y, mo, rest = date.split("-")
        d, hms = rest.split("T")
        h, mi, s = hms.split(":")
        u1, u2 = erfa.dtf2d("UTC", int(y), int(mo), int(d), int(h), int(mi), float(s))
        a1, a2 = erfa.utctai(u1, u2)
        t1, t2 = erfa.taitt(a1, a2)
        pvh, pvb = erfa.epv00(t1, t2)
        v = np.array(pvb["v"]) / C_AU_PER_DAY
        dist = float(np.linalg.norm(pvh["p"]))
        bm1 = math.sqrt(1.0 - float(v @ v))
        for label, ra, dec in STARS:
            p = erfa.s2c(math.radians(ra), math.radians(dec))
            ppr = erfa.ab(p, v, dist, bm1)
            shift = math.degrees(math.acos(min(1.0, float(p @ ppr)))) * 3600.0
            rows.append(
                {
                    "epoch_utc": date + "Z",
                    "jd_tt": t1 + t2,
                    "star": label,
                    "ra_deg": ra,
                    "dec_deg": dec,
                    "proper": [float(c) for c in ppr],
                    "aberration_arcsec": shift,
                }
            )
    doc = {
        "source": f"ERFA {erfa.__version__} (pyerfa): eraEpv00 barycentric velocity, eraAb",
        "frame": "ICRS (J2000 mean equator and equinox to 0.02 arcsec); natural direction = (ra, dec)",
        "rows": rows,
    }
    # One row per line: small and reviewable as a diff.
    lines = ",\n".join("  " + json.dumps(r) for r in rows)
    head = json.dumps({k: v for k, v in doc.items() if k != "rows"})[:-1]
    print(head + ', "rows": [\n' + lines + "\n]}")


if __name__ == "__main__":
    main()
