//! The compact embedded form of the shipped Hipparcos extract (`crates/pads-core/data/hipparcos8.bin`, also at `catalog/hipparcos8.bin`).
//!
//! The file is written by `catalog/build_catalog.py` (provenance and rebuild: `catalog/README.md`)
//! and decoded here into a [`Catalog`]: every Hipparcos star to V = 8.0, positions ICRS at epoch
//! J2000.0 (spec §2), proper motions, Johnson V, B − V, HD numbers and display names.
//!
//! # Format, version 1 (all integers little-endian)
//!
//! A 48-byte header, then one zlib stream (RFC 1950; its Adler-32 checks the payload):
//!
//! | offset | type | field |
//! |---|---|---|
//! | 0 | `[u8; 8]` | magic `PADSCAT\0` |
//! | 8 | u16 | format version (1) |
//! | 10 | u16 | header length in bytes (48) |
//! | 12 | u32 | row count *n* |
//! | 16 | f64 | position epoch, Julian date TT (2451545.0) |
//! | 24 | f64 | equinox, Julian date TT (2451545.0; the ICRS) |
//! | 32 | u32 | payload length after inflation, = 30·*n* + names length |
//! | 36 | u32 | names length in bytes |
//! | 40 | u32 | zlib stream length (the rest of the file) |
//! | 44 | u32 | reserved, 0 |
//!
//! The payload is a sequence of columns of *n* rows each, rows in ascending HIP order. A column
//! of *w*-byte integers is stored as *w* byte planes: the least significant byte of every row,
//! then the next byte of every row, and so on (this groups the near-constant high bytes, which
//! deflate then compresses well). "zigzag" marks a signed integer mapped to unsigned as
//! `(v << 1) ^ (v >> 31)` (0, −1, 1, −2, … → 0, 1, 2, 3, …).
//!
//! | column | width | encoding | unit |
//! |---|---|---|---|
//! | HIP | 4 | difference from the previous row's HIP (first: from 0), ≥ 1 | — |
//! | RA | 4 | zigzag of the wrapped difference from the previous row's RA (first: from 0) | 2⁻³² turn ≈ 0.302 mas |
//! | Dec | 4 | zigzag, \|Dec\| ≤ 2³⁰ | 2⁻³² turn |
//! | μα* = μα cos δ | 4 | zigzag | 0.01 mas/yr |
//! | μδ | 4 | zigzag | 0.01 mas/yr |
//! | V | 2 | zigzag | 0.01 mag |
//! | B − V | 2 | zigzag; 0xFFFF = unknown | 0.001 mag |
//! | HD | 4 | 0 = unknown, else 1 + zigzag of the difference from the previous known HD | — |
//! | name length | 1 | UTF-8 bytes of the row's display name, 0 = none | — |
//! | flags | 1 | bit 0: astrometry is d3-celestial's fallback (hip2 lacks the star; μ = 0) | — |
//!
//! followed by the names of all named rows, concatenated in row order (UTF-8, no separators).
//!
//! Every field is checked on decoding: a corrupt file is a [`BinaryCatalogError`], never a panic
//! or a silently wrong star.

use super::{Catalog, MagnitudeSystem, Star};
use crate::astro::time::J2000_JD;

/// The shipped catalog file, embedded in the library.
#[cfg(not(feature = "stored-catalog"))]
pub const EMBEDDED_HIPPARCOS_BIN: &[u8] = include_bytes!("../../data/hipparcos8.bin");
/// The shipped catalog file, embedded in the library: with the `stored-catalog` feature, its
/// payload in zlib stored blocks (the same stars; see `build.rs`).
#[cfg(feature = "stored-catalog")]
pub const EMBEDDED_HIPPARCOS_BIN: &[u8] =
    include_bytes!(concat!(env!("OUT_DIR"), "/hipparcos8-stored.bin"));

/// File magic of the format.
pub const MAGIC: &[u8; 8] = b"PADSCAT\0";
/// The format version this decoder reads.
pub const FORMAT_VERSION: u16 = 1;
/// Header length, bytes.
pub const HEADER_BYTES: usize = 48;
/// Bytes per row in the payload, names excluded.
const ROW_BYTES: usize = 30;
/// Largest row count accepted (bounds the memory a corrupt header can ask for).
pub const MAX_ROWS: usize = 1_000_000;
/// Degrees per angle unit (2⁻³² turn).
const DEG_PER_UNIT: f64 = 360.0 / 4_294_967_296.0;
/// Flag: position from the d3-celestial fallback (no Hipparcos-2 solution), proper motion zero.
pub const FLAG_FALLBACK_ASTROMETRY: u8 = 1;
const KNOWN_FLAGS: u8 = FLAG_FALLBACK_ASTROMETRY;
const BV_UNKNOWN: u16 = 0xFFFF;

/// Why a binary catalog could not be decoded.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum BinaryCatalogError {
    /// The data is shorter than its header says.
    #[error("binary catalog truncated: {field} needs {needed} bytes, {available} available")]
    Truncated {
        /// What was being read.
        field: &'static str,
        /// Bytes needed.
        needed: usize,
        /// Bytes available.
        available: usize,
    },
    /// The file does not start with the format's magic.
    #[error("not a pads binary catalog (magic {found:?}, expected {MAGIC:?})")]
    BadMagic {
        /// The first eight bytes found.
        found: Vec<u8>,
    },
    /// A header field has a value this decoder does not accept.
    #[error("binary catalog header field {field} = {value}: expected {expected}")]
    Header {
        /// Header field name.
        field: &'static str,
        /// Value found.
        value: String,
        /// What was expected.
        expected: String,
    },
    /// The zlib stream is corrupt (bad header, data or Adler-32 checksum).
    #[error("binary catalog payload does not inflate: {0}")]
    Inflate(String),
    /// A row holds an impossible value.
    #[error("binary catalog row {row} (HIP {hip}): {field} = {value}: expected {expected}")]
    Row {
        /// 0-based row index.
        row: usize,
        /// HIP number of the row (as decoded so far).
        hip: u32,
        /// Column name.
        field: &'static str,
        /// Value found.
        value: String,
        /// What was expected.
        expected: &'static str,
    },
}

fn unzigzag32(v: u32) -> i32 {
    ((v >> 1) as i32) ^ -((v & 1) as i32)
}

fn unzigzag16(v: u16) -> i16 {
    ((v >> 1) as i16) ^ -((v & 1) as i16)
}

/// Reads the little-endian header field of `N` bytes at `offset`.
fn header_bytes<const N: usize>(bytes: &[u8], offset: usize) -> [u8; N] {
    let mut out = [0u8; N];
    out.copy_from_slice(&bytes[offset..offset + N]);
    out
}

/// A cursor over the inflated payload that hands out byte-planed columns.
struct Columns<'a> {
    data: &'a [u8],
    pos: usize,
    rows: usize,
}

impl<'a> Columns<'a> {
    /// The next column of `width`-byte integers, reassembled from its byte planes.
    fn planed(&mut self, width: usize) -> Vec<u32> {
        let n = self.rows;
        let start = self.pos;
        self.pos += width * n;
        let mut out = vec![0u32; n];
        for p in 0..width {
            let plane = &self.data[start + p * n..start + (p + 1) * n];
            for (v, &b) in out.iter_mut().zip(plane) {
                *v |= (b as u32) << (8 * p);
            }
        }
        out
    }

    /// The next `len` raw bytes.
    fn bytes(&mut self, len: usize) -> &'a [u8] {
        let s = &self.data[self.pos..self.pos + len];
        self.pos += len;
        s
    }
}

/// Decodes a binary catalog (the format of the module documentation) into a [`Catalog`] named
/// `name`, with star ids prefixed `id_prefix` in display names and magnitudes in Johnson V.
pub fn decode(bytes: &[u8], name: &str, id_prefix: &str) -> Result<Catalog, BinaryCatalogError> {
    if bytes.len() < HEADER_BYTES {
        return Err(BinaryCatalogError::Truncated {
            field: "header",
            needed: HEADER_BYTES,
            available: bytes.len(),
        });
    }
    if &bytes[0..8] != MAGIC {
        return Err(BinaryCatalogError::BadMagic {
            found: bytes[0..8].to_vec(),
        });
    }
    let version = u16::from_le_bytes(header_bytes(bytes, 8));
    if version != FORMAT_VERSION {
        return Err(header_error("version", version, FORMAT_VERSION.to_string()));
    }
    let header_len = u16::from_le_bytes(header_bytes(bytes, 10)) as usize;
    if header_len != HEADER_BYTES {
        return Err(header_error(
            "header_bytes",
            header_len,
            HEADER_BYTES.to_string(),
        ));
    }
    let rows = u32::from_le_bytes(header_bytes(bytes, 12)) as usize;
    if rows == 0 || rows > MAX_ROWS {
        return Err(header_error("rows", rows, format!("1..={MAX_ROWS}")));
    }
    let epoch = f64::from_le_bytes(header_bytes(bytes, 16));
    let equinox = f64::from_le_bytes(header_bytes(bytes, 24));
    // Julian dates 0 .. 4e6 cover −4712 .. +6000: anything else is corruption.
    for (field, v) in [("position_epoch_jd_tt", epoch), ("equinox_jd_tt", equinox)] {
        if !(v.is_finite() && (0.0..4.0e6).contains(&v)) {
            return Err(header_error(field, v, "a Julian date 0 ≤ x < 4e6".into()));
        }
    }
    let payload_len = u32::from_le_bytes(header_bytes(bytes, 32)) as usize;
    let names_len = u32::from_le_bytes(header_bytes(bytes, 36)) as usize;
    let zlib_len = u32::from_le_bytes(header_bytes(bytes, 40)) as usize;
    if names_len > 255 * rows {
        return Err(header_error(
            "names_bytes",
            names_len,
            format!("≤ 255 × rows = {}", 255 * rows),
        ));
    }
    if payload_len != ROW_BYTES * rows + names_len {
        return Err(header_error(
            "payload_bytes",
            payload_len,
            format!("30 × rows + names_bytes = {}", ROW_BYTES * rows + names_len),
        ));
    }
    let stream = &bytes[HEADER_BYTES..];
    if zlib_len != stream.len() {
        return Err(header_error(
            "zlib_bytes",
            zlib_len,
            format!("the {} bytes after the header", stream.len()),
        ));
    }
    let payload = miniz_oxide::inflate::decompress_to_vec_zlib_with_limit(stream, payload_len)
        .map_err(|e| BinaryCatalogError::Inflate(e.to_string()))?;
    if payload.len() != payload_len {
        return Err(BinaryCatalogError::Truncated {
            field: "payload",
            needed: payload_len,
            available: payload.len(),
        });
    }

    let mut cols = Columns {
        data: &payload,
        pos: 0,
        rows,
    };
    let hip_delta = cols.planed(4);
    let ra_delta = cols.planed(4);
    let dec = cols.planed(4);
    let pm_ra = cols.planed(4);
    let pm_dec = cols.planed(4);
    let vmag = cols.planed(2);
    let bv = cols.planed(2);
    let hd = cols.planed(4);
    let name_len = cols.bytes(rows);
    let flags = cols.bytes(rows);
    let names = cols.bytes(names_len);
    let total_name_bytes: usize = name_len.iter().map(|&l| l as usize).sum();
    if total_name_bytes != names_len {
        return Err(header_error(
            "names_bytes",
            names_len,
            format!("the sum of the rows' name lengths, {total_name_bytes}"),
        ));
    }

    let mut stars = Vec::with_capacity(rows);
    let (mut hip, mut ra_units, mut last_hd, mut name_pos) = (0u32, 0u32, 0u32, 0usize);
    for row in 0..rows {
        let row_error = |hip: u32, field: &'static str, value: String, expected: &'static str| {
            BinaryCatalogError::Row {
                row,
                hip,
                field,
                value,
                expected,
            }
        };
        hip = match hip.checked_add(hip_delta[row]) {
            Some(h) if hip_delta[row] >= 1 => h,
            _ => {
                return Err(row_error(
                    hip,
                    "hip_delta",
                    hip_delta[row].to_string(),
                    "≥ 1 without overflow (rows in ascending HIP order)",
                ));
            }
        };
        ra_units = ra_units.wrapping_add(unzigzag32(ra_delta[row]) as u32);
        let dec_units = unzigzag32(dec[row]);
        if dec_units.unsigned_abs() > 1 << 30 {
            return Err(row_error(
                hip,
                "dec",
                dec_units.to_string(),
                "|dec| ≤ 2^30 units (90°)",
            ));
        }
        let v = unzigzag16(vmag[row] as u16);
        // V in −2 .. 30 mag: anything else is corruption.
        if !(-200..=3000).contains(&v) {
            return Err(row_error(
                hip,
                "vmag",
                v.to_string(),
                "−200 ≤ x ≤ 3000 (0.01 mag)",
            ));
        }
        let bv_mag = match bv[row] as u16 {
            BV_UNKNOWN => None,
            raw => {
                let b = unzigzag16(raw);
                if !(-1000..=6000).contains(&b) {
                    return Err(row_error(
                        hip,
                        "bv",
                        b.to_string(),
                        "−1000 ≤ x ≤ 6000 (0.001 mag) or unknown",
                    ));
                }
                Some(b as f64 / 1000.0)
            }
        };
        let hd_number = match hd[row] {
            0 => None,
            code => {
                let next = last_hd as i64 + unzigzag32(code - 1) as i64;
                if !(1..=u32::MAX as i64).contains(&next) {
                    return Err(row_error(
                        hip,
                        "hd",
                        next.to_string(),
                        "a positive Henry Draper number",
                    ));
                }
                last_hd = next as u32;
                Some(last_hd)
            }
        };
        if flags[row] & !KNOWN_FLAGS != 0 {
            return Err(row_error(
                hip,
                "flags",
                flags[row].to_string(),
                "only bit 0 set",
            ));
        }
        let len = name_len[row] as usize;
        let star_name = if len == 0 {
            None
        } else {
            let text = std::str::from_utf8(&names[name_pos..name_pos + len]).map_err(|_| {
                row_error(
                    hip,
                    "name",
                    format!("{:?}", &names[name_pos..name_pos + len]),
                    "UTF-8 text",
                )
            })?;
            name_pos += len;
            Some(text.to_string())
        };
        stars.push(Star {
            id: hip,
            ra_deg: ra_units as f64 * DEG_PER_UNIT,
            dec_deg: dec_units as f64 * DEG_PER_UNIT,
            pm_ra_mas_per_yr: unzigzag32(pm_ra[row]) as f64 / 100.0,
            pm_dec_mas_per_yr: unzigzag32(pm_dec[row]) as f64 / 100.0,
            mag: v as f64 / 100.0,
            bv: bv_mag,
            name: star_name,
            hd: hd_number,
        });
    }
    Ok(Catalog {
        name: name.to_string(),
        description: String::new(),
        id_prefix: id_prefix.to_string(),
        magnitude_system: MagnitudeSystem::JohnsonV,
        position_epoch_jd_tt: epoch,
        equinox_jd_tt: equinox,
        stars,
    })
}

fn header_error(
    field: &'static str,
    value: impl std::fmt::Display,
    expected: String,
) -> BinaryCatalogError {
    BinaryCatalogError::Header {
        field,
        value: value.to_string(),
        expected,
    }
}

/// Decodes the embedded Hipparcos extract: name "hipparcos", ids "HIP n", Johnson V, positions
/// ICRS at epoch J2000.0.
pub fn embedded_hipparcos() -> Catalog {
    let mut c = decode(EMBEDDED_HIPPARCOS_BIN, "hipparcos", "HIP")
        .expect("the embedded catalog decodes (tested: embedded_catalog_decodes)");
    c.description = format!(
        "Hipparcos to V = 8.0 ({} stars): astrometry from the new reduction (van Leeuwen 2007) \
         propagated to J2000, V and B−V from XHIP via d3-celestial",
        c.stars.len()
    );
    debug_assert_eq!(c.position_epoch_jd_tt, J2000_JD);
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    // The decoded embedded catalog is the one the whole library uses: it must decode.
    #[test]
    fn embedded_catalog_decodes() {
        let c = decode(EMBEDDED_HIPPARCOS_BIN, "hipparcos", "HIP").unwrap();
        assert_eq!(c.position_epoch_jd_tt, J2000_JD);
        assert_eq!(c.equinox_jd_tt, J2000_JD);
        assert!(c.stars.len() > 40_000);
    }

    #[test]
    fn zigzag_inverts_the_writers_mapping() {
        for v in [0i32, -1, 1, -2, 2, i32::MAX, i32::MIN, 123_456, -987_654] {
            let z = ((v << 1) ^ (v >> 31)) as u32;
            assert_eq!(unzigzag32(z), v);
        }
        for v in [0i16, -1, 1, -144, 800, i16::MAX, i16::MIN] {
            let z = ((v << 1) ^ (v >> 15)) as u16;
            assert_eq!(unzigzag16(z), v);
        }
    }

    fn set_u32(b: &mut [u8], offset: usize, v: u32) {
        b[offset..offset + 4].copy_from_slice(&v.to_le_bytes());
    }

    // Corruptions of each kind give the matching error, never a panic.
    #[test]
    fn corrupt_data_is_an_error() {
        let good = EMBEDDED_HIPPARCOS_BIN;
        let d = |b: &[u8]| decode(b, "t", "T").unwrap_err();
        assert!(matches!(
            d(&good[..20]),
            BinaryCatalogError::Truncated { .. }
        ));
        let mut b = good.to_vec();
        b[0] = b'X';
        assert!(matches!(d(&b), BinaryCatalogError::BadMagic { .. }));
        let mut b = good.to_vec();
        b[8] = 2;
        assert!(matches!(
            d(&b),
            BinaryCatalogError::Header {
                field: "version",
                ..
            }
        ));
        let mut b = good.to_vec();
        set_u32(&mut b, 12, 0);
        assert!(matches!(
            d(&b),
            BinaryCatalogError::Header { field: "rows", .. }
        ));
        let mut b = good.to_vec();
        set_u32(&mut b, 12, 2_000_000_000);
        assert!(matches!(
            d(&b),
            BinaryCatalogError::Header { field: "rows", .. }
        ));
        let mut b = good.to_vec();
        b[16..24].copy_from_slice(&f64::NAN.to_le_bytes());
        assert!(matches!(
            d(&b),
            BinaryCatalogError::Header {
                field: "position_epoch_jd_tt",
                ..
            }
        ));
        // Truncated stream: the length check catches it.
        assert!(matches!(
            d(&good[..good.len() - 100]),
            BinaryCatalogError::Header {
                field: "zlib_bytes",
                ..
            }
        ));
        // A flipped bit inside the deflate data: inflate or Adler-32 fails.
        let mut b = good.to_vec();
        let mid = HEADER_BYTES + (good.len() - HEADER_BYTES) / 2;
        b[mid] ^= 0x10;
        assert!(matches!(d(&b), BinaryCatalogError::Inflate(_)));
        // Only the Adler-32 trailer changed: the checksum catches it.
        let mut b = good.to_vec();
        let last = b.len() - 1;
        b[last] ^= 0x01;
        assert!(matches!(d(&b), BinaryCatalogError::Inflate(_)));
    }

    // A row-level corruption, re-deflated so that the stream itself is valid.
    #[test]
    fn impossible_row_values_are_errors() {
        let good = EMBEDDED_HIPPARCOS_BIN;
        let rows = u32::from_le_bytes(header_bytes(good, 12)) as usize;
        let payload = miniz_oxide::inflate::decompress_to_vec_zlib(&good[HEADER_BYTES..]).unwrap();
        let rebuild = |p: &[u8]| {
            let z = miniz_oxide::deflate::compress_to_vec_zlib(p, 6);
            let mut b = good[..HEADER_BYTES].to_vec();
            set_u32(&mut b, 40, z.len() as u32);
            b.extend_from_slice(&z);
            b
        };
        // Sanity: re-deflating the unchanged payload decodes.
        assert!(decode(&rebuild(&payload), "t", "T").is_ok());
        // Second row's HIP delta = 0 (not ascending).
        let mut p = payload.clone();
        for plane in 0..4 {
            p[plane * rows + 1] = 0;
        }
        let e = decode(&rebuild(&p), "t", "T").unwrap_err();
        assert!(matches!(
            e,
            BinaryCatalogError::Row {
                row: 1,
                field: "hip_delta",
                ..
            }
        ));
        // First row's Dec beyond 90°: zigzag value 0xFFFF_FFFE is +2^31 − 1.
        let mut p = payload.clone();
        let dec_col = 8 * rows;
        for plane in 0..4 {
            p[dec_col + plane * rows] = if plane == 0 { 0xFE } else { 0xFF };
        }
        let e = decode(&rebuild(&p), "t", "T").unwrap_err();
        assert!(matches!(
            e,
            BinaryCatalogError::Row {
                row: 0,
                field: "dec",
                ..
            }
        ));
        // Unknown flag bit on the first row.
        let mut p = payload.clone();
        p[29 * rows] = 0x80;
        let e = decode(&rebuild(&p), "t", "T").unwrap_err();
        assert!(matches!(
            e,
            BinaryCatalogError::Row {
                row: 0,
                field: "flags",
                ..
            }
        ));
    }
}
