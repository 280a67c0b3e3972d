//! With the `stored-catalog` feature (the page's module), the shipped Hipparcos extract is
//! embedded with its payload in zlib *stored* blocks instead of deflated: the same format and
//! decoder (`catalog::binary`), the same stars, but the bytes stay compressible, so the brotli
//! the page is served with makes them 30 KB smaller than the deflated file (BENCHMARKS.md).
//! Without the feature nothing is written and `data/hipparcos8.bin` is embedded as it is.

use std::path::PathBuf;

const HEADER_BYTES: usize = 48;

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=data/hipparcos8.bin");
    if std::env::var_os("CARGO_FEATURE_STORED_CATALOG").is_none() {
        return;
    }
    let file = std::fs::read("data/hipparcos8.bin").expect("data/hipparcos8.bin");
    let (header, stream) = file.split_at(HEADER_BYTES);
    let payload_len = u32::from_le_bytes(header[32..36].try_into().unwrap()) as usize;
    let payload = miniz_oxide::inflate::decompress_to_vec_zlib_with_limit(stream, payload_len)
        .expect("the shipped catalog inflates");
    assert_eq!(
        payload.len(),
        payload_len,
        "the shipped catalog's payload length"
    );
    // Level 0: stored blocks (a valid zlib stream with its Adler-32; inflating it copies).
    let stored = miniz_oxide::deflate::compress_to_vec_zlib(&payload, 0);
    let mut out = header.to_vec();
    out[40..44].copy_from_slice(&(stored.len() as u32).to_le_bytes());
    out.extend_from_slice(&stored);
    let dir = PathBuf::from(std::env::var_os("OUT_DIR").expect("OUT_DIR"));
    std::fs::write(dir.join("hipparcos8-stored.bin"), out).expect("write the stored catalog");
}
