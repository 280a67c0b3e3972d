//! Time: UTC calendar date-times, Julian dates and the TT scale.
//!
//! An [`Epoch`] is a UTC instant kept as a Julian date. ISO 8601 text (`2026-03-20T12:00:00Z`,
//! `2026-03-20T12:00:00.5+01:00`, `2026-03-20`) is parsed strictly: every component is
//! range-checked and the error says which one is wrong. TT = UTC + (TAI − UTC) + 32.184 s with the
//! IERS leap-second table (1972 onward; before 1972 the 1972 offset is used, which is far below
//! the precision of the low-precision ephemerides that consume it).

use serde::{Deserialize, Serialize};

/// Julian date of the J2000.0 epoch (2000-01-01T12:00:00 TT).
pub const J2000_JD: f64 = 2_451_545.0;
/// Days per Julian year.
pub const DAYS_PER_JULIAN_YEAR: f64 = 365.25;
/// Days per Julian century.
pub const DAYS_PER_JULIAN_CENTURY: f64 = 36_525.0;
/// Seconds per day.
use crate::units::SECONDS_PER_DAY;

/// A UTC instant, stored as a Julian date (UTC).
#[derive(Debug, Clone, Copy, PartialEq, PartialOrd, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Epoch {
    /// Julian date in the UTC scale.
    pub jd_utc: f64,
}

/// Why an ISO 8601 date-time could not be read.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct DateParseError(pub String);

/// (JD of the UTC day on which the offset starts, TAI − UTC in seconds), IERS Bulletin C.
const LEAP_SECONDS: &[(f64, f64)] = &[
    (2_441_317.5, 10.0), // 1972-01-01
    (2_441_499.5, 11.0), // 1972-07-01
    (2_441_683.5, 12.0), // 1973-01-01
    (2_442_048.5, 13.0), // 1974-01-01
    (2_442_413.5, 14.0), // 1975-01-01
    (2_442_778.5, 15.0), // 1976-01-01
    (2_443_144.5, 16.0), // 1977-01-01
    (2_443_509.5, 17.0), // 1978-01-01
    (2_443_874.5, 18.0), // 1979-01-01
    (2_444_239.5, 19.0), // 1980-01-01
    (2_444_786.5, 20.0), // 1981-07-01
    (2_445_151.5, 21.0), // 1982-07-01
    (2_445_516.5, 22.0), // 1983-07-01
    (2_446_247.5, 23.0), // 1985-07-01
    (2_447_161.5, 24.0), // 1988-01-01
    (2_447_892.5, 25.0), // 1990-01-01
    (2_448_257.5, 26.0), // 1991-01-01
    (2_448_804.5, 27.0), // 1992-07-01
    (2_449_169.5, 28.0), // 1993-07-01
    (2_449_534.5, 29.0), // 1994-07-01
    (2_450_083.5, 30.0), // 1996-01-01
    (2_450_630.5, 31.0), // 1997-07-01
    (2_451_179.5, 32.0), // 1999-01-01
    (2_453_736.5, 33.0), // 2006-01-01
    (2_454_832.5, 34.0), // 2009-01-01
    (2_456_109.5, 35.0), // 2012-07-01
    (2_457_204.5, 36.0), // 2015-07-01
    (2_457_754.5, 37.0), // 2017-01-01
];

/// Julian date of a proleptic Gregorian calendar date at 0h plus `day_fraction` of a day
/// (Meeus, *Astronomical Algorithms*, ch. 7). Valid for all years ≥ −4712.
pub fn julian_date(year: i32, month: u32, day: u32, day_fraction: f64) -> f64 {
    let (y, m) = if month <= 2 {
        (year as i64 - 1, month as i64 + 12)
    } else {
        (year as i64, month as i64)
    };
    let a = y.div_euclid(100);
    let b = 2 - a + a.div_euclid(4);
    (365.25 * (y as f64 + 4716.0)).floor()
        + (30.6001 * (m as f64 + 1.0)).floor()
        + day as f64
        + b as f64
        - 1524.5
        + day_fraction
}

/// Calendar date (year, month, day, fraction of day) of a Julian date (Meeus ch. 7).
pub fn calendar_date(jd: f64) -> (i32, u32, u32, f64) {
    let z = (jd + 0.5).floor();
    let f = jd + 0.5 - z;
    let a = if z < 2_299_161.0 {
        z
    } else {
        let alpha = ((z - 1_867_216.25) / 36_524.25).floor();
        z + 1.0 + alpha - (alpha / 4.0).floor()
    };
    let b = a + 1524.0;
    let c = ((b - 122.1) / 365.25).floor();
    let d = (365.25 * c).floor();
    let e = ((b - d) / 30.6001).floor();
    let day = b - d - (30.6001 * e).floor();
    let month = if e < 14.0 { e - 1.0 } else { e - 13.0 };
    let year = if month > 2.0 { c - 4716.0 } else { c - 4715.0 };
    (year as i32, month as u32, day as u32, f)
}

fn days_in_month(year: i32, month: u32) -> u32 {
    match month {
        1 | 3 | 5 | 7 | 8 | 10 | 12 => 31,
        4 | 6 | 9 | 11 => 30,
        _ => {
            let leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
            if leap { 29 } else { 28 }
        }
    }
}

fn parse_component(text: &str, what: &str, min: u32, max: u32) -> Result<u32, DateParseError> {
    if text.is_empty() || !text.bytes().all(|b| b.is_ascii_digit()) {
        return Err(DateParseError(format!("{what} {text:?} is not a number")));
    }
    let v: u32 = text
        .parse()
        .map_err(|_| DateParseError(format!("{what} {text:?} is not a number")))?;
    if v < min || v > max {
        return Err(DateParseError(format!(
            "{what} {v} out of range {min}..={max}"
        )));
    }
    Ok(v)
}

impl Epoch {
    /// The epoch of a Julian date in UTC.
    pub fn from_jd_utc(jd_utc: f64) -> Self {
        Self { jd_utc }
    }

    /// Parses an ISO 8601 UTC date-time: `YYYY-MM-DD`, `YYYY-MM-DDTHH:MM[:SS[.fff]]` followed by
    /// `Z` or a `±HH:MM` offset (a date-time without a zone is rejected: it would be ambiguous).
    pub fn parse_iso8601(text: &str) -> Result<Self, DateParseError> {
        let t = text.trim();
        // Byte offsets below assume ASCII (found by fuzzing: a multi-byte character in the date
        // part made the split panic).
        if let Some(c) = t.chars().find(|c| !c.is_ascii()) {
            return Err(DateParseError(format!(
                "{t:?} contains the character {c:?}: an ISO 8601 date is ASCII"
            )));
        }
        if t.len() < 10 {
            return Err(DateParseError(format!(
                "{t:?} is not an ISO 8601 date (YYYY-MM-DD[THH:MM:SSZ])"
            )));
        }
        let (date, rest) = t.split_at(10);
        let dparts: Vec<&str> = date.split('-').collect();
        if dparts.len() != 3 || dparts[0].len() != 4 || dparts[1].len() != 2 || dparts[2].len() != 2
        {
            return Err(DateParseError(format!(
                "date part {date:?} is not YYYY-MM-DD"
            )));
        }
        let year = parse_component(dparts[0], "year", 1600, 2500)? as i32;
        let month = parse_component(dparts[1], "month", 1, 12)?;
        let day = parse_component(dparts[2], "day", 1, days_in_month(year, month))?;
        let mut seconds_of_day = 0.0;
        let mut offset_s = 0.0;
        if !rest.is_empty() {
            let rest = rest
                .strip_prefix('T')
                .or_else(|| rest.strip_prefix(' '))
                .ok_or_else(|| {
                    DateParseError(format!("expected 'T' after the date, found {rest:?}"))
                })?;
            let (clock, zone) = match rest.find(['Z', 'z', '+', '-']) {
                Some(i) => rest.split_at(i),
                None => {
                    return Err(DateParseError(format!(
                        "time {rest:?} has no zone: append 'Z' for UTC"
                    )));
                }
            };
            let cparts: Vec<&str> = clock.split(':').collect();
            if cparts.len() < 2 || cparts.len() > 3 {
                return Err(DateParseError(format!("time {clock:?} is not HH:MM[:SS]")));
            }
            let hour = parse_component(cparts[0], "hour", 0, 23)?;
            let minute = parse_component(cparts[1], "minute", 0, 59)?;
            let second = if cparts.len() == 3 {
                let s = cparts[2];
                let (int, frac) = match s.split_once('.') {
                    Some((i, f)) => (i, Some(f)),
                    None => (s, None),
                };
                let whole = parse_component(int, "second", 0, 60)? as f64;
                let frac = match frac {
                    Some(f) => {
                        if f.is_empty() || f.len() > 9 || !f.bytes().all(|b| b.is_ascii_digit()) {
                            return Err(DateParseError(format!(
                                "fraction of second {f:?} is not 1-9 digits"
                            )));
                        }
                        f.parse::<f64>().unwrap_or(0.0) / 10f64.powi(f.len() as i32)
                    }
                    None => 0.0,
                };
                whole + frac
            } else {
                0.0
            };
            seconds_of_day = hour as f64 * 3600.0 + minute as f64 * 60.0 + second;
            match zone {
                "Z" | "z" => {}
                z => {
                    let sign = if z.starts_with('-') { -1.0 } else { 1.0 };
                    let hm = &z[1..];
                    let (h, m) = hm.split_once(':').ok_or_else(|| {
                        DateParseError(format!("zone offset {z:?} is not ±HH:MM"))
                    })?;
                    if h.len() != 2 || m.len() != 2 {
                        return Err(DateParseError(format!("zone offset {z:?} is not ±HH:MM")));
                    }
                    let h = parse_component(h, "zone hour", 0, 23)?;
                    let m = parse_component(m, "zone minute", 0, 59)?;
                    offset_s = sign * (h as f64 * 3600.0 + m as f64 * 60.0);
                }
            }
        }
        let jd = julian_date(
            year,
            month,
            day,
            (seconds_of_day - offset_s) / SECONDS_PER_DAY,
        );
        Ok(Self { jd_utc: jd })
    }

    /// TAI − UTC at this epoch, in seconds (leap-second table; 10 s before 1972).
    pub fn tai_minus_utc_s(&self) -> f64 {
        LEAP_SECONDS
            .iter()
            .rev()
            .find(|(start, _)| self.jd_utc >= *start)
            .map_or(10.0, |(_, dt)| *dt)
    }

    /// Julian date in the TT scale.
    pub fn jd_tt(&self) -> f64 {
        self.jd_utc + (self.tai_minus_utc_s() + 32.184) / SECONDS_PER_DAY
    }

    /// The epoch `seconds` later (UTC seconds; leap seconds inside the interval are ignored).
    pub fn plus_seconds(&self, seconds: f64) -> Self {
        Self {
            jd_utc: self.jd_utc + seconds / SECONDS_PER_DAY,
        }
    }

    /// Julian years (TT) since J2000.0.
    pub fn julian_years_since_j2000(&self) -> f64 {
        (self.jd_tt() - J2000_JD) / DAYS_PER_JULIAN_YEAR
    }

    /// ISO 8601 text of the epoch in UTC, to the millisecond (`2026-03-20T12:00:00.000Z`).
    pub fn to_iso8601(&self) -> String {
        let (y, mo, d, f) = calendar_date(self.jd_utc);
        let ms_total = (f * SECONDS_PER_DAY * 1000.0).round() as i64;
        // A fraction that rounds to a whole day rolls over to the next date.
        if ms_total >= 86_400_000 {
            return Epoch::from_jd_utc((self.jd_utc + 0.5).floor() + 0.5).to_iso8601();
        }
        let h = ms_total / 3_600_000;
        let mi = (ms_total / 60_000) % 60;
        let s = (ms_total / 1000) % 60;
        let ms = ms_total % 1000;
        format!("{y:04}-{mo:02}-{d:02}T{h:02}:{mi:02}:{s:02}.{ms:03}Z")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Meeus, *Astronomical Algorithms* (2nd ed.), example 7.a: 1957 October 4.81 = JD 2436116.31.
    #[test]
    fn meeus_example_7a() {
        let jd = julian_date(1957, 10, 4, 0.81);
        assert!((jd - 2_436_116.31).abs() < 1e-9, "{jd}");
    }

    /// J2000.0 is 2000-01-01T12:00:00 TT = 11:58:55.816 UTC.
    #[test]
    fn j2000_in_utc_and_tt() {
        let e = Epoch::parse_iso8601("2000-01-01T11:58:55.816Z").unwrap();
        assert!((e.jd_tt() - J2000_JD).abs() * SECONDS_PER_DAY < 1e-4);
    }

    #[test]
    fn round_trip_calendar() {
        let e = Epoch::parse_iso8601("2026-03-20T12:34:56.789Z").unwrap();
        assert_eq!(e.to_iso8601(), "2026-03-20T12:34:56.789Z");
        let e = Epoch::parse_iso8601("2026-03-20T13:34:56.789+01:00").unwrap();
        assert_eq!(e.to_iso8601(), "2026-03-20T12:34:56.789Z");
    }

    #[test]
    fn rejects_bad_dates_with_the_component() {
        let err = Epoch::parse_iso8601("2026-02-30T00:00:00Z").unwrap_err();
        assert!(err.0.contains("day 30"), "{err}");
        let err = Epoch::parse_iso8601("2026-03-20T25:00:00Z").unwrap_err();
        assert!(err.0.contains("hour"), "{err}");
        let err = Epoch::parse_iso8601("2026-03-20T12:00:00").unwrap_err();
        assert!(err.0.contains("zone"), "{err}");
        assert!(Epoch::parse_iso8601("yesterday").is_err());
        assert!(Epoch::parse_iso8601("2026-03-20T12:00:00.Z").is_err());
    }

    /// Regression (fuzzing, `fuzz/artifacts/scenario_json/crash-1fc9c6bd…`): a multi-byte
    /// character inside the date part panicked on a byte split instead of being an error.
    #[test]
    fn non_ascii_dates_are_errors_not_panics() {
        let err = Epoch::parse_iso8601("2025-03-2ƫ12:00:00Z").unwrap_err();
        assert!(err.0.contains("ASCII"), "{err}");
        assert!(Epoch::parse_iso8601("２０２６-03-20").is_err());
    }

    #[test]
    fn leap_seconds() {
        assert_eq!(
            Epoch::parse_iso8601("2016-12-31T23:59:59Z")
                .unwrap()
                .tai_minus_utc_s(),
            36.0
        );
        assert_eq!(
            Epoch::parse_iso8601("2017-01-01T00:00:00Z")
                .unwrap()
                .tai_minus_utc_s(),
            37.0
        );
    }
}
