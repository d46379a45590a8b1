//! Effective Chebyshev term counts of the modal table per piece and block of entries
//! ([`Terms`]): trailing coefficients that are round-off of their entry group's scale are not
//! evaluated, and a block that is round-off throughout is written as zero.

use super::Layout;

/// Entries accumulated together in registers (one block of the table's evaluation loop).
pub(super) const B: usize = 8;

/// Default bound on the dropped tail, relative to the scale of the entry's group on the piece
/// (the largest |value| of the group's entries over the piece's samples).
///
/// |T_k(x)| <= 1 on a piece, so dropping the terms k >= K of an entry changes its value
/// anywhere on the piece by at most sum_{k >= K} |coef_k|; K is the least count with that sum
/// <= `TAIL_TOL` x scale, so no value moves by more than 1e-12 of its group's scale on the
/// piece. That is the spectral block's own interpolation error (2e-12 at 10 terms,
/// `model::TABLE_SPECTRAL_TERMS`) and six orders below the tightest tolerance (1e-9) the
/// entries feed. Until 2026-12-15 the bound was 5e-15 (~20 ulp: the coefficients carry 2e-16
/// to 6e-16 of round-off each, from the transform's cosines and sample points, so a bound at
/// 2e-15 kept that noise); 1e-12 takes the elastic paper run's dynamics entries from 9.9 to 8.6
/// terms (`examples/table_accuracy.rs` measures the whole table).
pub const TAIL_TOL: f64 = 1e-12;

/// A run of at most [`B`] consecutive entries of the layout.
#[derive(Debug, Clone, Copy)]
pub(super) struct Block {
    pub start: usize,
    pub width: usize,
}

/// Which terms of the table are evaluated.
#[derive(Debug, Clone)]
pub(super) struct Terms {
    /// The blocks, in layout order; none crosses a boundary of a [`super::Part`] nor of a
    /// column of the spectral block (so that a mode's high-n coefficients share blocks).
    pub blocks: Vec<Block>,
    /// Terms per piece and block, count[p * blocks.len() + b]; 0: the block is zero there.
    pub count: Vec<u16>,
    /// The coefficients evaluated, packed per piece and block (offset[p * blocks.len() + b])
    /// term-major, packed[offset + k * width + j] for k < count, j < width: each block's
    /// evaluation reads one contiguous run of memory.
    pub packed: Vec<f64>,
    pub offset: Vec<usize>,
    /// Per piece, 1 + the largest n of a sine coefficient C_n[psi_k^(d)] whose whole series
    /// there is above the tail bound: past it every C_n of every mode is zero to round-off on
    /// the piece (the pressure's sum). C_n[psi_k] falls like (z/2)^n / n! past n ~ z =
    /// lambda_k c / 2, so the extent grows with c.
    pub sine_extent: Vec<usize>,
}

/// The coefficient array of a table and its shape, as the term counts see it.
pub(super) struct Coefs<'a> {
    pub layout: Layout,
    pub pieces: usize,
    pub degree: usize,
    /// coef[(p * degree + k) * len + e].
    pub coef: &'a [f64],
}

impl Coefs<'_> {
    /// The least K with sum_{k >= K}^{cap} |coef[p, k, e]| <= bound.
    fn needed(&self, p: usize, e: usize, cap: usize, bound: f64) -> usize {
        let len = self.layout.len();
        let mut tail = 0.0;
        let mut k_min = cap;
        for k in (0..cap).rev() {
            tail += self.coef[(p * self.degree + k) * len + e].abs();
            if tail > bound {
                break;
            }
            k_min = k;
        }
        k_min
    }
}

impl Terms {
    /// Term counts for the coefficients `c`, at most `spec_terms` for the spectral entries and
    /// the degree for the others, with tails up to `tol` x the group's scale on the piece
    /// dropped.
    pub fn new(c: &Coefs, scales: &Scales, spec_terms: usize, tol: f64) -> Self {
        let l = c.layout;
        let blocks = blocks(&l);
        let core = l.core_len();
        let mut count = vec![0u16; c.pieces * blocks.len()];
        let mut sine_extent = vec![0; c.pieces];
        let (mut packed, mut offset) = (Vec::new(), Vec::with_capacity(count.len()));
        for p in 0..c.pieces {
            for (b, blk) in blocks.iter().enumerate() {
                let cap = if blk.start >= core {
                    spec_terms
                } else {
                    c.degree
                };
                let mut k_blk = 0;
                for e in blk.start..blk.start + blk.width {
                    let k = c.needed(p, e, cap, scales.bound(p, e, tol));
                    if k > 0 && e >= core {
                        sine_extent[p] = sine_extent[p].max((e - core) % l.nc + 1);
                    }
                    k_blk = k_blk.max(k);
                }
                count[p * blocks.len() + b] = k_blk as u16;
                offset.push(packed.len());
                for k in 0..k_blk {
                    let row = (p * c.degree + k) * l.len() + blk.start;
                    packed.extend_from_slice(&c.coef[row..row + blk.width]);
                }
            }
        }
        Self {
            blocks,
            count,
            packed,
            offset,
            sine_extent,
        }
    }

    /// The blocks inside the entry range `r` (whose ends are block boundaries).
    pub fn blocks_in(&self, r: &std::ops::Range<usize>) -> std::ops::Range<usize> {
        let lo = self.blocks.partition_point(|b| b.start < r.start);
        let hi = self.blocks.partition_point(|b| b.start < r.end);
        lo..hi
    }

    /// The mean number of terms evaluated per entry of `r`, over the pieces (for the report of
    /// `examples/table_accuracy.rs`).
    pub fn mean_terms(&self, r: &std::ops::Range<usize>) -> f64 {
        let nb = self.blocks.len();
        let pieces = self.count.len() / nb.max(1);
        let mut sum = 0usize;
        for p in 0..pieces {
            for b in self.blocks_in(r) {
                sum += self.count[p * nb + b] as usize * self.blocks[b].width;
            }
        }
        sum as f64 / (pieces * r.len()).max(1) as f64
    }
}

/// The scale of each entry's group on each piece: the largest |sample| there of the group's
/// entries, the groups being each of the 5 vectors, each of the 5 matrices and each of the 3
/// coefficient matrices.
#[derive(Debug, Clone)]
pub(super) struct Scales {
    /// Group of each entry.
    group: Vec<u8>,
    /// scale[p * GROUPS + g].
    scale: Vec<f64>,
    /// Entries below this index are the core ones (vectors and matrices).
    core: usize,
}

const GROUPS: usize = 13;

impl Scales {
    pub fn new(l: &Layout, pieces: usize) -> Self {
        let (n, nc) = (l.n, l.nc);
        let mut groups: Vec<std::ops::Range<usize>> = Vec::new();
        groups.extend((0..5).map(|v| l.vec_off(v)..l.vec_off(v) + n));
        groups.extend((0..5).map(|m| l.mat_off(m)..l.mat_off(m) + n * n));
        groups.extend((0..3).map(|d| l.spec_off(d)..l.spec_off(d) + nc * n));
        let mut group = vec![0u8; l.len()];
        for (g, r) in groups.into_iter().enumerate() {
            group[r].fill(g as u8);
        }
        Self {
            group,
            scale: vec![0.0; pieces * GROUPS],
            core: l.core_len(),
        }
    }

    /// Takes the samples `row` (all entries at one c of piece p) into the scales.
    pub fn observe(&mut self, p: usize, row: &[f64]) {
        let s = &mut self.scale[p * GROUPS..(p + 1) * GROUPS];
        for (g, v) in self.group.iter().zip(row) {
            s[*g as usize] = s[*g as usize].max(v.abs());
        }
    }

    /// The bound on the dropped tail of entry e on piece p: `tol` x its group's scale there;
    /// for a core entry on the first piece also at most [`ABS_FLOOR`].
    fn bound(&self, p: usize, e: usize, tol: f64) -> f64 {
        let b = tol * self.scale[p * GROUPS + self.group[e] as usize];
        if p == 0 && e < self.core {
            b.min(ABS_FLOOR)
        } else {
            b
        }
    }
}

/// Cap of the dropped tail of the core entries on the first piece, absolute. Near c = 0 the
/// vectors vanish like c and the matrices like c^2, so a bound relative to the piece's scale
/// is not one relative to their size at small c (where the dynamics still need them: the exit
/// threshold lets a run go down to c ~ 1e-4). The Chebyshev sums of O(1) coefficients carry
/// ~1e-16 of absolute round-off anyway, which is what `tests/fast_kernels.rs` allows at small
/// c (5e-16); the cap keeps the dropped tail below it. On the pieces beyond, c >= width and
/// the entries are within a small factor of their piece's scale ((p + 1)^2 / p^2 for c^2).
/// The sine coefficients need no cap: C_1[psi_k] -> psi_k(0) as c -> 0, so their groups'
/// scale does not vanish with c, and the pressure is wanted relative to its own scale.
const ABS_FLOOR: f64 = 1e-16;

/// Blocks of [`B`] entries from the start of each segment: the dynamics' entries, the towing
/// entries, and each column C_n[psi_k^(d)], n = 1..N_c, of the spectral block.
fn blocks(l: &Layout) -> Vec<Block> {
    let mut segments = vec![0..l.mat_off(3), l.mat_off(3)..l.core_len()];
    for d in 0..3 {
        for k in 0..l.n {
            let s = l.spec_off(d) + k * l.nc;
            segments.push(s..s + l.nc);
        }
    }
    let mut out = Vec::new();
    for s in segments {
        let mut start = s.start;
        while start < s.end {
            let width = B.min(s.end - start);
            out.push(Block { start, width });
            start += width;
        }
    }
    out
}
