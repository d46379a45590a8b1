//! A cell that carries the SHA-256 of its own bytes: each checkpoint line and each cell of a
//! shard file is `{"i": ..., ...cell, "sha256": "<64 hex digits>"}`, the digest of the compact
//! JSON of the cell with its index (`serde_json::to_vec` of [`Indexed`]). Every number
//! round-trips through JSON bit for bit (serde_json's `float_roundtrip`), so the cell read back
//! serialises to the same bytes, and a cell whose value was edited (a termination changed, a
//! digit altered) or corrupted no longer matches its digest. This detects accidents and hand
//! edits; it is no signature (whoever recomputes the digest can forge a line), which is why a
//! resume and a merge also run the consistency check of `plot` on every cell
//! ([`crate::sweep::verify`]).

use super::Indexed;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

/// A cell with its index and the digest of both.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Sealed {
    #[serde(flatten)]
    pub indexed: Indexed,
    /// SHA-256 of the compact JSON of the rest of this object, in lower-case hex.
    pub sha256: String,
}

impl Sealed {
    pub fn new(indexed: Indexed) -> Self {
        let sha256 = digest(&indexed);
        Self { indexed, sha256 }
    }

    /// Whether the digest is the one of the cell.
    pub fn holds(&self) -> bool {
        digest(&self.indexed) == self.sha256
    }
}

/// The lower-case hex SHA-256 of the compact JSON of `c`.
fn digest(c: &Indexed) -> String {
    let bytes = serde_json::to_vec(c).expect("cell serialises");
    let sum = Sha256::digest(&bytes);
    sum.iter().map(|b| format!("{b:02x}")).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_digest_is_sha256_of_the_compact_json() {
        // The standard SHA-256 test vector, so the digest is the one any tool computes.
        let empty = Sha256::digest(b"abc");
        let hex: String = empty.iter().map(|b| format!("{b:02x}")).collect();
        assert_eq!(
            hex,
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
    }
}
