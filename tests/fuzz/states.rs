//! FMU states for the fuzzer: one of the pool's, NULL or a foreign pointer, and serialized
//! states mutated (bit flips, truncation, splices, with and without a repaired checksum).

use super::{Fuzzer, State};
use crate::support::state_mutation;
use crate::*;

impl Fuzzer {
    /// A state pointer: one of ours, or NULL, or a foreign one.
    pub(super) fn any_state(&mut self) -> fmi2::fmi2FMUstate {
        if self.states.is_empty() || self.rng.chance(5) {
            if self.rng.chance(50) {
                std::ptr::null_mut()
            } else {
                self.foreign.as_mut_ptr() as fmi2::fmi2FMUstate
            }
        } else {
            self.states[self.rng.below(self.states.len())].ptr
        }
    }

    pub(super) unsafe fn get_state(&mut self, k: usize, c: fmi2::fmi2Component) -> i32 {
        if self.rng.chance(5) {
            return fmi2::fmi2GetFMUstate(c, std::ptr::null_mut()) as i32;
        }
        // Sometimes into an existing state (the standard lets the FMU reuse it).
        let reuse = !self.states.is_empty() && self.rng.chance(30);
        let mut p = if reuse {
            self.states[self.states.len() - 1].ptr
        } else {
            std::ptr::null_mut()
        };
        let s = fmi2::fmi2GetFMUstate(c, &mut p) as i32;
        if s == OK {
            self.tally.states_saved += 1;
            let mode = Some(self.slots[k].mode);
            if reuse {
                let last = self.states.len() - 1;
                if self.states[last].ptr != p {
                    self.fail("GetFMUstate did not reuse the state it was given".into());
                }
                self.states[last].mode = mode;
            } else {
                self.states.push(State { ptr: p, mode });
                if self.states.len() > MAX_STATES {
                    let mut old = self.states.remove(0).ptr;
                    assert_eq!(fmi2::fmi2FreeFMUstate(c, &mut old) as i32, OK);
                }
            }
        }
        s
    }

    pub(super) unsafe fn serialize(&mut self, c: fmi2::fmi2Component) -> i32 {
        let st = self.any_state();
        let mut n = 0usize;
        let s = fmi2::fmi2SerializedFMUstateSize(c, st, &mut n) as i32;
        self.tally.calls += 1;
        if s != OK {
            return s;
        }
        let wrong = self.rng.chance(5);
        let mut buf = vec![0u8; n + 1];
        let size = if wrong { n + 1 } else { n };
        let s = fmi2::fmi2SerializeFMUstate(c, st, buf.as_mut_ptr().cast(), size) as i32;
        if s == OK {
            buf.truncate(n);
            let mode = self
                .states
                .iter()
                .find(|x| x.ptr == st)
                .and_then(|x| x.mode);
            let buf = (buf, mode);
            if self.blobs.len() < 16 {
                self.blobs.push(buf);
            } else {
                let i = self.rng.below(16);
                self.blobs[i] = buf;
            }
        }
        s
    }

    /// A mutated copy of a valid blob (`support::state_mutation`, shared with the FMI 3.0
    /// fuzzer).
    pub(super) fn mutate(&mut self) -> Vec<u8> {
        self.tally.states_mutated += 1;
        let pool: Vec<&[u8]> = self.blobs.iter().map(|b| b.0.as_slice()).collect();
        state_mutation::mutate(&mut self.rng, &pool)
    }

    pub(super) unsafe fn deserialize(&mut self, c: fmi2::fmi2Component) -> i32 {
        let (bytes, mode) = if self.blobs.is_empty() || self.rng.chance(5) {
            let n = self.rng.below(64);
            (
                (0..n).map(|_| self.rng.next() as u8).collect::<Vec<_>>(),
                None,
            )
        } else if self.rng.chance(80) {
            (self.mutate(), None)
        } else {
            self.blobs[self.rng.below(self.blobs.len())].clone()
        };
        let mut p: fmi2::fmi2FMUstate = std::ptr::null_mut();
        let (ptr, slot) = match self.rng.below(40) {
            0 => (std::ptr::null(), &mut p as *mut _),
            1 => (bytes.as_ptr(), std::ptr::null_mut()),
            _ => (bytes.as_ptr(), &mut p as *mut _),
        };
        let s = fmi2::fmi2DeSerializeFMUstate(c, ptr.cast(), bytes.len(), slot) as i32;
        if s == OK {
            if mode.is_none() {
                self.tally.mutated_deserialized += 1;
            }
            self.states.push(State { ptr: p, mode });
            if self.states.len() > MAX_STATES {
                let mut old = self.states.remove(0).ptr;
                assert_eq!(fmi2::fmi2FreeFMUstate(c, &mut old) as i32, OK);
            }
        }
        s
    }

    pub(super) unsafe fn set_state(&mut self, k: usize, c: fmi2::fmi2Component) -> i32 {
        if self.states.is_empty() || self.rng.chance(5) {
            let st = if self.rng.chance(50) {
                std::ptr::null_mut()
            } else {
                self.foreign.as_mut_ptr() as fmi2::fmi2FMUstate
            };
            return fmi2::fmi2SetFMUstate(c, st) as i32;
        }
        let i = self.rng.below(self.states.len());
        let (ptr, known) = (self.states[i].ptr, self.states[i].mode);
        let s = fmi2::fmi2SetFMUstate(c, ptr) as i32;
        let live = self.slots[k].fmu.as_ref().is_some_and(|f| f.c == c);
        if s != OK || !live {
            if known.is_some() && live {
                // A state the FMU saved itself must restore (found by this fuzzer: one saved
                // after an extreme input was set was refused, because the restore's output
                // evaluation failed there; fixed in Simulation::restore).
                self.tally.valid_states_refused += 1;
                let said = (self.slots[k].fmu.as_ref())
                    .and_then(|f| f.log.lock().unwrap().last().map(|(_, m)| m.clone()))
                    .unwrap_or_default();
                self.fail(format!(
                    "a state the FMU saved itself was refused (status {s}: {said})"
                ));
            }
            return s;
        }
        let mode = match known {
            Some(m) => m,
            None => {
                self.tally.mutated_restored += 1;
                // The mode the restored state holds.
                let mut n = 0usize;
                fmi2::fmi2SerializedFMUstateSize(c, ptr, &mut n);
                let mut buf = vec![0u8; n];
                fmi2::fmi2SerializeFMUstate(c, ptr, buf.as_mut_ptr().cast(), n);
                match blob_mode(&buf) {
                    Some(m) => m,
                    None => {
                        self.fail("a state with an unknown mode was restored".into());
                        Error
                    }
                }
            }
        };
        self.slots[k].mode = mode;
        self.slots[k].tainted = known.is_none();
        // A restored mutated state is stepped once (when one step is cheap: see
        // `cheap_to_step`) and must give finite outputs or refuse with a reason; the slot is then
        // marked tainted, and takes no further doStep until it is reset or a valid state is
        // restored (a mutated state may be legal and slow to fly: a tiny interval, a far stop
        // time). A state whose time runs ahead of its update schedule is refused by the restore
        // (Simulation::restore, the schedule check); regress_fuzz_mutated_state_words_* steps
        // every single-word mutation.
        if known.is_none() && mode == StepComplete && self.cheap_to_step(c) {
            // The restored mutated state must step with finite outputs (or discard with reason).
            self.tally.mutated_stepped += 1;
            let _ = self.drain(k);
            let s = self.do_step(k, c);
            let log = self.drain(k);
            if s != OK && s != DISCARD && !log.iter().any(|(_, m)| !m.is_empty()) {
                self.fail(format!(
                    "a restored mutated state stepped with {s} silently"
                ));
            }
            if s == DISCARD {
                self.slots[k].mode = StepFailed;
            }
            let all: Vec<u32> = (0..self.n[0]).collect();
            let mut out = vec![0.0; all.len()];
            let g = fmi2::fmi2GetReal(c, all.as_ptr(), all.len(), out.as_mut_ptr()) as i32;
            if g == OK && out.iter().any(|x| !x.is_finite()) {
                let bad: Vec<_> = out
                    .iter()
                    .enumerate()
                    .filter(|x| !x.1.is_finite())
                    .collect();
                self.fail(format!(
                    "a restored mutated state gave non-finite Reals {bad:?}"
                ));
            }
            self.drain(k);
        }
        OK
    }

    /// Whether one step of 0.01 s of the restored state costs at most about ten sub-steps: a
    /// mutated state may hold an integrator step or update interval of 1e-300 s, which the FMU
    /// honours (up to 1e7 sub-steps per call), or an error-controlled integrator at a tolerance
    /// no step can meet.
    pub(super) unsafe fn cheap_to_step(&self, c: fmi2::fmi2Component) -> bool {
        let vrs = [
            "integrator_step",
            "thermal_update_interval",
            "structure_update_interval",
        ]
        .map(fmu::vr);
        let mut v = [0.0; 3];
        let s = fmi2::fmi2GetReal(c, vrs.as_ptr(), 3, v.as_mut_ptr()) as i32;
        let mut method = 0;
        let m = fmu::vr("integrator_method");
        let s2 = fmi2::fmi2GetInteger(c, &m, 1, &mut method) as i32;
        s == OK && s2 == OK && v.iter().all(|&x| x >= 1e-3) && method != 5
    }

    pub(super) unsafe fn do_step(&mut self, k: usize, c: fmi2::fmi2Component) -> i32 {
        let mut t = 0.0;
        fmi2::fmi2GetRealStatus(c, 2, &mut t);
        let _ = self.drain(k);
        let t_c = if self.rng.chance(90) { t } else { self.real() };
        let h = if self.rng.chance(85) {
            self.rng.pick(&[0.01, 0.01, 0.005, 0.02, 1e-6])
        } else {
            self.rng.pick(&NASTY)
        };
        let s = fmi2::fmi2DoStep(c, t_c, h, self.rng.below(2) as i32) as i32;
        match s {
            OK => self.tally.steps_ok += 1,
            DISCARD => {
                self.tally.steps_discarded += 1;
                let mut last = f64::NAN;
                let mut term = 0;
                fmi2::fmi2GetRealStatus(c, 2, &mut last);
                fmi2::fmi2GetBooleanStatus(c, 3, &mut term);
                if !(last >= t_c && last <= t_c + h) || term != 1 {
                    self.fail(format!(
                        "discarded step from {t_c} by {h}: last successful time {last}, \
                         terminated {term}"
                    ));
                }
            }
            _ => {}
        }
        s
    }
}
