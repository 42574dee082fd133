//! The phi functions of the exponential steps, kept for the few step sizes in use with one L:
//! the error-controlled steps move between neighbouring levels of the ladder, and a level
//! change inside a communication step makes one odd step, so a change of step computes them
//! only when no slot holds that step (least recently used replaced).

use super::phi;
use crate::numerics::{same_bits, NumericsError};

/// Step sizes whose phi functions are kept.
const PHI_SLOTS: usize = 4;

/// phi1(hL), phi2(hL) and phi3(hL) for a few step sizes and one L, stored column-major: they
/// are computed as the phi functions of (hL)^T, which are their transposes.
#[derive(Debug, Clone, Default)]
pub(super) struct PhiSlots {
    /// The L of the slots, and its tag (0: unknown).
    l: Vec<f64>,
    l_tag: u64,
    /// The computation's workspace (phi_1..phi_3 of (hL)^T).
    phi: phi::PhiWork,
    /// One entry per step size, the least recently used replaced.
    slots: Vec<PhiSlot>,
    /// Counter of uses (for the replacement).
    clock: u64,
    /// (h L)^T.
    hl_t: Vec<f64>,
}

/// The phi functions of one step size.
#[derive(Debug, Clone, Default)]
struct PhiSlot {
    /// The step (s); NaN when empty.
    h: f64,
    /// The clock at the last use.
    used: u64,
    p1: Vec<f64>,
    p2: Vec<f64>,
    p3: Vec<f64>,
}

impl PhiSlots {
    /// phi1(hL), phi2(hL), phi3(hL) for the n x n L `l` (row-major) tagged `l_tag` (the same
    /// non-zero tag: the same contents; 0: unknown), column-major ([`phi::phi_functions_into`]
    /// of (hL)^T), computed when no slot holds them.
    pub fn ensure(
        &mut self,
        h: f64,
        l: &[f64],
        l_tag: u64,
        n: usize,
    ) -> Result<[&[f64]; 3], NumericsError> {
        let nn = n * n;
        if self.slots.len() != PHI_SLOTS || self.slots.iter().any(|s| s.p1.capacity() < nn) {
            // all slots at full size at once (no allocation in later steps)
            self.slots = (0..PHI_SLOTS)
                .map(|_| PhiSlot {
                    h: f64::NAN,
                    used: 0,
                    p1: Vec::with_capacity(nn),
                    p2: Vec::with_capacity(nn),
                    p3: Vec::with_capacity(nn),
                })
                .collect();
        }
        // the slots' L compared bitwise unless its tag says it is the same
        if l_tag == 0 || l_tag != self.l_tag {
            if !same_bits(&self.l, l) {
                self.slots.iter_mut().for_each(|s| s.h = f64::NAN);
                self.l.clear();
                self.l.extend_from_slice(l);
            }
            self.l_tag = l_tag;
        }
        self.clock += 1;
        let found = self.slots.iter().position(|s| s.h == h && s.p1.len() == nn);
        let k = match found {
            Some(k) => k,
            None => {
                let k = (0..PHI_SLOTS)
                    .min_by_key(|&k| self.slots[k].used)
                    .unwrap_or(0);
                self.compute(h, l, n, k)?;
                k
            }
        };
        let slot = &mut self.slots[k];
        slot.used = self.clock;
        Ok([&slot.p1, &slot.p2, &slot.p3])
    }

    /// Computes the phi functions of h L into slot `k`.
    fn compute(&mut self, h: f64, l: &[f64], n: usize, k: usize) -> Result<(), NumericsError> {
        self.hl_t.resize(n * n, 0.0);
        for (j, row) in l.chunks_exact(n).enumerate() {
            for (i, v) in row.iter().enumerate() {
                self.hl_t[i * n + j] = h * v;
            }
        }
        let w = &mut self.phi;
        let slot = &mut self.slots[k];
        slot.h = f64::NAN; // overwritten below: matches no step until complete
        let finite = phi::phi_functions_into(&self.hl_t, n, w)
            && [&w.p1, &w.p2, &w.p3]
                .iter()
                .all(|p| p.iter().all(|v| v.is_finite()));
        if !finite {
            return Err(NumericsError::PhiNotFinite);
        }
        for (to, from) in [
            (&mut slot.p1, &w.p1),
            (&mut slot.p2, &w.p2),
            (&mut slot.p3, &w.p3),
        ] {
            to.clear();
            to.extend_from_slice(from);
        }
        slot.h = h;
        Ok(())
    }
}
