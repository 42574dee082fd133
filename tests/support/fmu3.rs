//! A small safe wrapper over the exported FMI 3.0 functions for the Rust integration tests
//! (`tests/fmi3_api.rs`, `tests/fuzz_fmi3.rs`): value references from the FMI 3.0 table that
//! build.rs generates from modelDescription.xml, an instance that frees itself on drop, and the
//! messages of fmi3LogMessageCallback (a plain C function: no variadic trick needed) captured
//! per instance.
#![allow(dead_code)]

use std::ffi::{c_char, c_void, CStr, CString};

use HypersonicVehicle::fmi3;

/// Messages received by one instance's logger (the status an fmi3Status).
pub use super::fmu::Messages;

unsafe extern "C" fn capture(
    env: *mut c_void,
    status: i32,
    _category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: `env` is the `Messages` box of the instance (see `Fmu3::instantiate_with`).
    let messages = unsafe { &*(env as *const Messages) };
    let text = if message.is_null() {
        String::new()
    } else {
        // SAFETY: the FMU passes NUL-terminated strings.
        unsafe { CStr::from_ptr(message) }
            .to_string_lossy()
            .into_owned()
    };
    if let Ok(mut m) = messages.lock() {
        m.push((status, text));
    }
}

/// The FMI 3.0 value reference of a variable by name (an array by its own name).
pub fn vr3(name: &str) -> u32 {
    fmi3::FMI3_VARS
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no FMI 3.0 variable {name}"))
        .vr
}

/// The FMI 3.0 value references of every variable of `kinds`, in table order, and the number of
/// values they read (arrays whole).
pub fn vrs_of(kinds: &[fmi3_export::vars::Kind]) -> (Vec<u32>, usize) {
    let vars = fmi3::FMI3_VARS.iter().filter(|v| kinds.contains(&v.kind));
    (
        vars.clone().map(|v| v.vr).collect(),
        vars.map(|v| v.len as usize).sum(),
    )
}

/// The instantiation token: the FMI 2.0 GUID.
pub fn token() -> CString {
    super::fmu::guid()
}

/// The crate's `resources/` directory as FMI 3.0 passes it: a native path.
pub fn resource_path() -> CString {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources");
    CString::new(format!("{}{}", dir.display(), std::path::MAIN_SEPARATOR)).unwrap()
}

/// One FMI 3.0 instance. Freed on drop.
pub struct Fmu3 {
    pub c: *mut c_void,
    pub t: f64,
    pub log: Box<Messages>,
}

unsafe impl Send for Fmu3 {}

impl Fmu3 {
    /// fmi3InstantiateCoSimulation with the token and the resources; None if it returned NULL.
    pub fn instantiate(name: &str) -> Option<Fmu3> {
        Self::instantiate_with(name, &token(), Some(&resource_path()), false)
    }

    pub fn instantiate_with(
        name: &str,
        token: &CStr,
        resources: Option<&CStr>,
        event_mode_used: bool,
    ) -> Option<Fmu3> {
        let log: Box<Messages> = Box::default();
        let name = CString::new(name).unwrap();
        // SAFETY: every pointer is valid for the call; the FMU copies what it keeps.
        let c = unsafe {
            fmi3::fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                resources.map_or(std::ptr::null(), CStr::as_ptr),
                false,
                false,
                event_mode_used,
                false,
                std::ptr::null(),
                0,
                &*log as *const Messages as *mut c_void,
                Some(capture),
                None,
            )
        };
        (!c.is_null()).then_some(Fmu3 { c, t: 0.0, log })
    }

    /// All messages logged so far, joined by newlines.
    pub fn log_text(&self) -> String {
        super::fmu::joined(&self.log)
    }

    /// Initialization from `start` s (no stop time), then Step Mode.
    pub fn initialize(&mut self, start: f64) -> i32 {
        // SAFETY: a live instance of this FMU.
        let s = unsafe { fmi3::fmi3EnterInitializationMode(self.c, false, 0.0, start, false, 0.0) };
        if s as i32 != 0 {
            return s as i32;
        }
        self.t = start;
        // SAFETY: as above.
        unsafe { fmi3::fmi3ExitInitializationMode(self.c) as i32 }
    }

    /// fmi3DoStep from the instance's time by `h` s: (status, terminateSimulation,
    /// earlyReturn, lastSuccessfulTime).
    pub fn step(&mut self, h: f64) -> (i32, bool, bool, f64) {
        let (mut ev, mut term, mut early, mut last) = (true, true, true, f64::NAN);
        // SAFETY: a live instance; the out pointers are valid for the call.
        let s = unsafe {
            fmi3::fmi3DoStep(
                self.c, self.t, h, false, &mut ev, &mut term, &mut early, &mut last,
            )
        } as i32;
        assert!(!ev, "no event handling is ever needed");
        if s == 0 {
            self.t += h;
        }
        (s, term, early, last)
    }

    /// fmi3GetFloat64 of `vrs`, `n` values in all.
    pub fn get(&self, vrs: &[u32], n: usize) -> (i32, Vec<f64>) {
        let mut out = vec![f64::NAN; n];
        (self.get_into(vrs, &mut out), out)
    }

    /// fmi3GetFloat64 of `vrs` into `out` (nValues its length; no allocation here).
    pub fn get_into(&self, vrs: &[u32], out: &mut [f64]) -> i32 {
        // SAFETY: arrays of the stated lengths.
        unsafe {
            fmi3::fmi3GetFloat64(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len())
                as i32
        }
    }

    pub fn set(&self, vrs: &[u32], values: &[f64]) -> i32 {
        // SAFETY: arrays of the stated lengths.
        unsafe {
            fmi3::fmi3SetFloat64(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            ) as i32
        }
    }
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        // SAFETY: the instance was not freed before.
        unsafe { fmi3::fmi3FreeInstance(self.c) }
    }
}
