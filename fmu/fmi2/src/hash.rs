//! FNV-1a 64 (Fowler, Noll, Vo): the checksum of serialized FMU states and
//! the source of the model GUID. Not cryptographic; it detects accidents.

const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
const PRIME: u64 = 0x0000_0100_0000_01b3;

/// FNV-1a 64 of `bytes`, continuing from `seed` (use [`fnv1a64`] to start).
pub fn fnv1a64_from(seed: u64, bytes: &[u8]) -> u64 {
    bytes
        .iter()
        .fold(seed, |h, &b| (h ^ b as u64).wrapping_mul(PRIME))
}

/// FNV-1a 64 of `bytes`.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    fnv1a64_from(OFFSET, bytes)
}
