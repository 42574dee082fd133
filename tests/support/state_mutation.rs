//! Mutations of serialized FMU states, shared by the call fuzzers of both standards
//! (`tests/fuzz_calls.rs` through `tests/fuzz/states.rs`, and `tests/fuzz_fmi3.rs`): the same
//! bytes (one envelope, `fmi2_export::envelope`) and the same hostile edits.
#![allow(dead_code)]

use super::rng::Rng;
use fmi2_export::machine::{restorable_mode, Mode};

/// Reals a hostile host might pass.
pub const NASTY: [f64; 14] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::MAX,
    -f64::MAX,
    1e300,
    -1e300,
    0.0,
    -0.0,
    f64::MIN_POSITIVE,
    5e-324,
    -1.0,
    1e-3,
    1e6,
];

/// Makes a mutated blob pass the envelope check: its last 8 bytes the FNV-1a checksum of the
/// rest (`fmi2_export::envelope`'s, the one definition).
pub fn repair_checksum(b: &mut [u8]) {
    if b.len() >= 8 {
        let n = b.len() - 8;
        let sum = fmi2_export::envelope::fnv1a64(&b[..n]);
        b[n..].copy_from_slice(&sum.to_le_bytes());
    }
}

/// The mode a serialized state was saved in, read as the FMU reads it
/// (`fmi2_export::machine::restorable_mode` of the word after the GUID and the format word:
/// src/fmi2/state_io.rs and Instance::save_state); None if it names no restorable mode.
pub fn saved_mode(bytes: &[u8]) -> Option<Mode> {
    let glen = u32::from_le_bytes(bytes.get(12..16)?.try_into().ok()?) as usize;
    let at = 16 + glen + 8;
    restorable_mode(u64::from_le_bytes(bytes.get(at..at + 8)?.try_into().ok()?)).ok()
}

/// A mutated copy of one of the valid `blobs` (not empty, none empty): bit flips, a truncation,
/// bytes appended, a splice of two blobs, an 8-byte word replaced by a [`NASTY`] f64 (a value
/// or a length field), or one byte replaced; then, seven times in ten, the checksum repaired so
/// that the contents, not the envelope, must refuse it.
pub fn mutate(rng: &mut Rng, blobs: &[&[u8]]) -> Vec<u8> {
    let mut b = blobs[rng.below(blobs.len())].to_vec();
    match rng.below(6) {
        0 => {
            for _ in 0..=rng.below(4) {
                let i = rng.below(b.len());
                b[i] ^= 1 << rng.below(8);
            }
        }
        1 => b.truncate(rng.below(b.len())),
        2 => {
            let n = rng.below(64);
            b.extend((0..n).map(|_| rng.next() as u8));
        }
        3 => {
            // Splice: the head of one blob, the tail of another.
            let other = blobs[rng.below(blobs.len())];
            let cut = rng.below(b.len().min(other.len()));
            b.truncate(cut);
            b.extend_from_slice(&other[cut..]);
        }
        4 => {
            let i = rng.below(b.len().saturating_sub(8).max(1));
            let v = rng.pick(&NASTY).to_bits().to_le_bytes();
            let end = (i + 8).min(b.len());
            b[i..end].copy_from_slice(&v[..end - i]);
        }
        _ => {
            let i = rng.below(b.len());
            b[i] = rng.next() as u8;
        }
    }
    if rng.chance(70) {
        repair_checksum(&mut b);
    }
    b
}
