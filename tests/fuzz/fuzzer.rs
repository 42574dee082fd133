//! The fuzzer of `fuzz_calls`: its pool of instances and states, the run loop, one call and
//! the invariants checked after it, and the state machine's transitions; `dispatch` makes each
//! call, `states` picks and mutates FMU states.

use crate::*;

#[path = "dispatch.rs"]
mod dispatch;
#[path = "states.rs"]
mod states;

/// What one run found and did.
#[derive(Default, Debug)]
pub(crate) struct Tally {
    calls: u64,
    non_ok: u64,
    illegal_sequence: u64,
    states_saved: u64,
    states_mutated: u64,
    mutated_deserialized: u64,
    mutated_restored: u64,
    pub(crate) mutated_stepped: u64,
    /// States the FMU saved itself that it refused to restore (a known defect, see set_state).
    valid_states_refused: u64,
    steps_ok: u64,
    steps_discarded: u64,
    inits_ok: u64,
    inits_failed: u64,
    pub(crate) failures: Vec<String>,
    /// Seconds spent per kind of call (where the time budget goes).
    seconds: std::collections::BTreeMap<String, f64>,
}

struct Slot {
    fmu: Option<Fmu>,
    mode: Mode,
    /// Holds a restored mutated state: not stepped (see `set_state`) until reset or restored.
    tainted: bool,
}

struct State {
    ptr: fmi2::fmi2FMUstate,
    /// Mode of the instance when the state was taken (None: a deserialized mutated state).
    mode: Option<Mode>,
}

pub(crate) struct Fuzzer {
    rng: Rng,
    slots: Vec<Slot>,
    states: Vec<State>,
    /// Serialized states, with the mode they hold when they are known to be valid.
    blobs: Vec<(Vec<u8>, Option<Mode>)>,
    /// Counts of Real, Integer, Boolean, String variables.
    n: [u32; 4],
    /// A buffer that is neither an instance nor a state (a foreign pointer).
    foreign: Box<[u64; 512]>,
    resources: CString,
    tally: Tally,
    seed: u64,
}

impl Fuzzer {
    pub(crate) fn new(seed: u64) -> Fuzzer {
        Fuzzer {
            rng: Rng(seed),
            slots: (0..SLOTS)
                .map(|_| Slot {
                    fmu: None,
                    mode: Instantiated,
                    tainted: false,
                })
                .collect(),
            states: Vec::new(),
            blobs: Vec::new(),
            n: [
                count("Real"),
                count("Integer"),
                count("Boolean"),
                count("String"),
            ],
            foreign: Box::new([0x5a5a_5a5a_5a5a_5a5a; 512]),
            resources: fmu::resource_uri(),
            tally: Tally::default(),
            seed,
        }
    }

    fn fail(&mut self, what: String) {
        if self.tally.failures.len() < 20 {
            self.tally.failures.push(format!(
                "seed {} call {}: {what}",
                self.seed, self.tally.calls
            ));
        }
    }

    /// Value references: mostly valid, sometimes unknown, with duplicates.
    fn vrs(&mut self, n_of_type: u32) -> Vec<u32> {
        let len = self.rng.pick(&[0usize, 1, 1, 2, 3, 5, 8]);
        (0..len)
            .map(|_| match self.rng.below(20) {
                0 => u32::MAX,
                1 => n_of_type + self.rng.below(3) as u32,
                _ => self.rng.below(n_of_type.max(1) as usize) as u32,
            })
            .collect()
    }

    fn real(&mut self) -> f64 {
        if self.rng.chance(30) {
            self.rng.pick(&NASTY)
        } else {
            // A plausible value: the order of magnitude of the start values.
            (self.rng.next() as f64 / u64::MAX as f64 - 0.5) * self.rng.pick(&[0.1, 2.0, 20.0])
        }
    }

    /// Takes the messages logged by slot `k` since the last call.
    fn drain(&mut self, k: usize) -> Vec<(i32, String)> {
        match &self.slots[k].fmu {
            Some(f) => std::mem::take(&mut *f.log.lock().unwrap()),
            None => Vec::new(),
        }
    }

    /// A component pointer: mostly the slot's instance, sometimes NULL or a foreign pointer.
    fn component(&mut self, k: usize) -> (fmi2::fmi2Component, bool) {
        match (self.rng.below(50), &self.slots[k].fmu) {
            (0, _) => (std::ptr::null_mut(), false),
            (1, _) => (self.foreign.as_mut_ptr() as fmi2::fmi2Component, false),
            (_, Some(f)) => (f.c, true),
            (_, None) => (std::ptr::null_mut(), false),
        }
    }

    fn instantiate(&mut self, k: usize) {
        self.tally.calls += 1;
        let guid = fmu::guid();
        let res = self.resources.clone();
        let bad_guid = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
        let bad_res = CString::new("file:///no/such/folder").unwrap();
        let (name, guid, ty, res): (&str, &CStr, i32, Option<&CStr>) = match self.rng.below(10) {
            0 => ("", &guid, 1, None),
            1 => ("fz", &bad_guid, 1, None),
            2 => ("fz", &guid, 0, None),
            3 => ("fz", &guid, 1, Some(&bad_res)),
            4 | 5 => ("fz", &guid, 1, None),
            _ => ("fz", &guid, 1, Some(&res)),
        };
        if self.rng.chance(3) {
            // NULL everything: no logger to report through, NULL expected.
            let c = unsafe {
                fmi2::fmi2Instantiate(
                    std::ptr::null(),
                    1,
                    std::ptr::null(),
                    std::ptr::null(),
                    std::ptr::null(),
                    0,
                    0,
                )
            };
            if !c.is_null() {
                self.fail("fmi2Instantiate with NULL arguments returned an instance".into());
                unsafe { fmi2::fmi2FreeInstance(c) };
            }
            return;
        }
        let valid = !name.is_empty()
            && guid.to_bytes() == fmu::guid().to_bytes()
            && ty == 1
            && res.is_none_or(|r| r.to_bytes() == self.resources.to_bytes());
        match Fmu::instantiate_with(name, guid, ty, res) {
            Some(f) => {
                if !valid {
                    self.fail(format!(
                        "instantiate accepted {name:?} {guid:?} {ty} {res:?}"
                    ));
                }
                self.slots[k].fmu = Some(f);
                self.slots[k].mode = Instantiated;
                self.slots[k].tainted = false;
            }
            None if valid => self.fail(format!("instantiate refused valid arguments {res:?}")),
            None => {}
        }
    }

    pub(crate) fn run(&mut self, calls: u64) {
        let total: u32 = WEIGHTS.iter().map(|w| w.1).sum();
        while self.tally.calls < calls {
            let k = self.rng.below(SLOTS);
            if self.slots[k].fmu.is_none() {
                let t0 = std::time::Instant::now();
                self.instantiate(k);
                *self.tally.seconds.entry("Instantiate".into()).or_default() +=
                    t0.elapsed().as_secs_f64();
                continue;
            }
            if self.rng.chance(1) {
                // Functions without a component.
                self.tally.calls += 1;
                let v = unsafe { CStr::from_ptr(fmi2::fmi2GetVersion()) };
                let p = unsafe { CStr::from_ptr(fmi2::fmi2GetTypesPlatform()) };
                if v.to_bytes() != b"2.0" || p.to_bytes() != b"default" {
                    self.fail("version or types platform".into());
                }
                continue;
            }
            // Progress bias: an instance moves on from instantiation and initialization soon
            // (there each Get after a Set re-trims, which costs milliseconds) so that most calls
            // meet a simulation that steps.
            let progress = match self.slots[k].mode {
                Instantiated if self.rng.chance(5) => Some(EnterInit),
                Init if self.rng.chance(15) => Some(ExitInit),
                _ => None,
            };
            if let Some(call) = progress {
                self.one(k, call);
                continue;
            }
            let mut r = self.rng.below(total as usize) as u32;
            let call = WEIGHTS
                .iter()
                .find(|(_, w)| {
                    if r < *w {
                        true
                    } else {
                        r -= w;
                        false
                    }
                })
                .map(|w| w.0)
                .unwrap();
            self.one(k, call);
        }
    }

    /// One call on slot `k`, then the invariants.
    fn one(&mut self, k: usize, call: Call) {
        let call = if call == DoStep && self.slots[k].tainted {
            GetReal
        } else {
            call
        };
        let (c, live) = self.component(k);
        let mode = self.slots[k].mode;
        self.tally.calls += 1;
        let t0 = std::time::Instant::now();
        let status = self.dispatch(k, c, call);
        *self.tally.seconds.entry(format!("{call:?}")).or_default() += t0.elapsed().as_secs_f64();
        let log = self.drain(k);
        if status == FATAL {
            self.fail(format!("{call:?} returned fmi2Fatal: {log:?}"));
        }
        if !live {
            if status != ERROR {
                self.fail(format!(
                    "{call:?} on a NULL or foreign component gave {status}"
                ));
            }
            return;
        }
        if status != OK {
            self.tally.non_ok += 1;
            if CAPTURES_LOG && !log.iter().any(|(s, _)| *s != OK) {
                self.fail(format!(
                    "{call:?} in {mode:?} gave {status} without a message"
                ));
            }
        }
        let illegal = log.iter().any(|(_, m)| m.contains("illegal call sequence"));
        let may = allowed(call).contains(&mode);
        if illegal {
            self.tally.illegal_sequence += 1;
        }
        if may == illegal || (!may && status != ERROR) {
            self.fail(format!(
                "{call:?} in {mode:?}: allowed {may}, status {status}, log {log:?}"
            ));
        }
        if call == FreeInstance {
            self.slots[k].fmu = None;
        } else if status == OK || status == DISCARD {
            self.transition(k, call, status);
        }
    }

    /// The state machine's transition after a successful call (FMI 2.0.4 section 4.2.4).
    fn transition(&mut self, k: usize, call: Call, status: i32) {
        let m = &mut self.slots[k].mode;
        match call {
            EnterInit => *m = Init,
            ExitInit => *m = StepComplete,
            Terminate => *m = Terminated,
            Reset => *m = Instantiated,
            DoStep if status == DISCARD => *m = StepFailed,
            _ => {}
        }
        if call == Reset {
            self.slots[k].tainted = false;
        }
    }

    /// Frees every instance and state (through a fresh instance for the states).
    pub(crate) fn finish(mut self) -> Tally {
        let f = Fmu::instantiate("cleanup", None).expect("instantiate");
        for st in self.states.drain(..) {
            let mut p = st.ptr;
            assert_eq!(unsafe { fmi2::fmi2FreeFMUstate(f.c, &mut p) as i32 }, OK);
        }
        self.slots.clear();
        self.tally
    }
}
