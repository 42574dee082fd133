//! A small safe wrapper over the exported FMI 2.0 functions for the Rust integration tests
//! (`tests/fmi_api.rs`) and the FMU benchmark (`benches/fmu.rs`): the value references and GUID
//! come from `modelDescription.xml`, an instance frees itself on drop, and the logger's messages
//! are captured per instance.
#![allow(dead_code)]

use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::Mutex;

use HypersonicVehicle::fmi2::{self, fmi2CallbackFunctions, fmi2Component};

// fmi2Status values (FMI 2.0.4 fmi2FunctionTypes.h). The crate's `fmi2::fmi2Status` cannot be
// named from outside (a private import shadows its re-export), so statuses compare as integers.
pub const OK: i32 = 0;
pub const WARNING: i32 = 1;
pub const DISCARD: i32 = 2;
pub const ERROR: i32 = 3;

/// The default experiment's communication step, s: modelDescription.xml's `DefaultExperiment`
/// `stepSize` (`tests/fmi_api.rs` checks the two agree). The one definition the Rust tests and
/// benchmarks read.
pub const H: f64 = 0.01;

/// The interface description, as shipped in the FMU.
pub const XML: &str = include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription.xml"));

/// One `<ScalarVariable>` of the XML: name, value reference, type element, causality.
#[derive(Debug, Clone)]
pub struct Var {
    pub name: String,
    pub vr: u32,
    pub ty: String,
    pub causality: String,
    pub variability: String,
    pub start: Option<String>,
}

fn attribute(tag: &str, key: &str) -> Option<String> {
    let pat = format!(" {key}=\"");
    let i = tag.find(&pat)? + pat.len();
    let j = tag.get(i..)?.find('"')?;
    tag.get(i..i + j).map(str::to_string)
}

/// The default experiment's elevator doublet at time `t_s` (s): +1 deg from 2 to 3 s, -1 deg from
/// 3 to 4 s, 0 otherwise (rad; the edges taken 1e-9 s early, so that communication points
/// computed as k h, which may fall just below 3.0, land on the step they name).
pub fn doublet_elevator_rad(t_s: f64) -> f64 {
    if (2.0..3.0).contains(&(t_s + 1e-9)) {
        1f64.to_radians()
    } else if (3.0..4.0).contains(&(t_s + 1e-9)) {
        -1f64.to_radians()
    } else {
        0.0
    }
}

/// Every variable of the XML, in document order.
pub fn variables() -> Vec<Var> {
    let mut out = Vec::new();
    let mut rest = XML;
    while let Some(i) = rest.find("<ScalarVariable ") {
        rest = &rest[i..];
        let head_end = rest.find('>').expect("ScalarVariable tag is closed");
        let head = &rest[..head_end];
        let body = &rest[head_end + 1..];
        let ty_start = body.find('<').expect("type element") + 1;
        let ty_tag_end = body[ty_start..].find('>').expect("type tag") + ty_start;
        let ty_tag = body[ty_start..ty_tag_end].trim_end_matches('/');
        let ty = ty_tag
            .split_whitespace()
            .next()
            .expect("type name")
            .to_string();
        out.push(Var {
            name: attribute(head, "name").expect("name"),
            vr: attribute(head, "valueReference")
                .expect("valueReference")
                .parse()
                .expect("vr"),
            causality: attribute(head, "causality").unwrap_or_else(|| "local".into()),
            variability: attribute(head, "variability").unwrap_or_default(),
            start: attribute(&format!(" {ty_tag}"), "start"),
            ty,
        });
        rest = &rest[head_end..];
    }
    out
}

/// The value reference of the variable `name`.
pub fn vr(name: &str) -> u32 {
    variables()
        .into_iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name} in modelDescription.xml"))
        .vr
}

/// Value references of the Real variables with the given causality ("" = all).
pub fn real_vrs(causality: &str) -> Vec<u32> {
    variables()
        .into_iter()
        .filter(|v| v.ty == "Real" && (causality.is_empty() || v.causality == causality))
        .map(|v| v.vr)
        .collect()
}

/// The GUID attribute of the XML.
pub fn guid() -> CString {
    let root = &XML[XML.find("<fmiModelDescription").expect("root element")..];
    CString::new(attribute(root, "guid").expect("guid")).unwrap()
}

/// The `file:` URI of the crate's `resources/` directory.
pub fn resource_uri() -> CString {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources");
    CString::new(format!("file://{}", dir.display())).unwrap()
}

/// Messages received by one instance's logger: (status, message).
pub type Messages = Mutex<Vec<(i32, String)>>;

/// All messages of `log` so far, joined by newlines.
pub fn joined(log: &Messages) -> String {
    let m = log.lock().unwrap();
    m.iter()
        .map(|(_, s)| s.as_str())
        .collect::<Vec<_>>()
        .join("\n")
}

/// The logger: the FMU always calls it with the format "%s" and one string argument. Rust (stable)
/// cannot define a variadic function; on the x86-64 ABIs of SysV and of Windows a variadic caller
/// passes that first variadic `char *` exactly as a sixth fixed pointer argument, which this
/// function reads.
#[cfg(all(target_arch = "x86_64", any(unix, windows)))]
unsafe extern "C" fn capture(
    env: *mut c_void,
    _name: *const c_char,
    status: i32,
    _category: *const c_char,
    fmt: *const c_char,
    arg: *const c_char,
) {
    let messages = &*(env as *const Messages);
    let text = if !fmt.is_null() && CStr::from_ptr(fmt).to_bytes() == b"%s" && !arg.is_null() {
        CStr::from_ptr(arg).to_string_lossy().into_owned()
    } else if fmt.is_null() {
        String::new()
    } else {
        CStr::from_ptr(fmt).to_string_lossy().into_owned()
    };
    if let Ok(mut m) = messages.lock() {
        m.push((status, text));
    }
}

/// The crate's logger callback type without its Option.
type Logger = <fmi2::fmi2CallbackLogger as IntoIterator>::Item;

#[cfg(all(target_arch = "x86_64", any(unix, windows)))]
fn capturing_logger() -> Option<Logger> {
    // SAFETY: see `capture`: same calling convention for the arguments the FMU passes.
    Some(unsafe { std::mem::transmute::<*const (), Logger>(capture as *const ()) })
}

#[cfg(not(all(target_arch = "x86_64", any(unix, windows))))]
fn capturing_logger() -> Option<Logger> {
    None
}

/// Whether logger messages are captured on this platform.
pub const CAPTURES_LOG: bool = cfg!(all(target_arch = "x86_64", any(unix, windows)));

/// One FMU instance through the C API. Freed on drop.
pub struct Fmu {
    pub c: fmi2Component,
    pub t: f64,
    // Boxed so the addresses handed to the FMU stay fixed while the instance lives.
    pub log: Box<Messages>,
    _callbacks: Box<fmi2CallbackFunctions>,
}

// The component is used from one thread at a time (the test moves it into its thread).
unsafe impl Send for Fmu {}

impl Fmu {
    /// fmi2Instantiate (Co-Simulation) with the XML's GUID; None if it returned NULL.
    pub fn instantiate(name: &str, resources: Option<&CStr>) -> Option<Fmu> {
        Self::instantiate_with(name, &guid(), 1, resources)
    }

    pub fn instantiate_with(
        name: &str,
        guid: &CStr,
        fmu_type: i32,
        resources: Option<&CStr>,
    ) -> Option<Fmu> {
        let log: Box<Messages> = Box::default();
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: capturing_logger(),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*log as *const Messages as *mut c_void,
        });
        let name = CString::new(name).unwrap();
        // SAFETY: every pointer is valid for the call; the FMU copies what it keeps.
        let c = unsafe {
            fmi2::fmi2Instantiate(
                name.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                resources.map_or(std::ptr::null(), CStr::as_ptr),
                &*callbacks,
                0,
                0,
            )
        };
        if c.is_null() {
            None
        } else {
            Some(Fmu {
                c,
                t: 0.0,
                log,
                _callbacks: callbacks,
            })
        }
    }

    /// All messages logged so far, joined by newlines.
    pub fn log_text(&self) -> String {
        joined(&self.log)
    }

    pub fn setup(&mut self, start: f64) -> i32 {
        let s = unsafe { fmi2::fmi2SetupExperiment(self.c, 0, 0.0, start, 0, 0.0) as i32 };
        if s == OK {
            self.t = start;
        }
        s
    }

    /// setupExperiment, enter and exit initialization mode; panics unless each is fmi2OK.
    pub fn initialize(&mut self, start: f64) -> &mut Self {
        assert_eq!(self.setup(start), OK, "{}", self.log_text());
        assert_eq!(
            unsafe { fmi2::fmi2EnterInitializationMode(self.c) as i32 },
            OK
        );
        assert_eq!(
            unsafe { fmi2::fmi2ExitInitializationMode(self.c) as i32 },
            OK
        );
        self
    }

    /// fmi2DoStep from the tracked time by `h`; the tracked time advances on fmi2OK.
    pub fn step(&mut self, h: f64) -> i32 {
        let s = unsafe { fmi2::fmi2DoStep(self.c, self.t, h, 1) as i32 };
        if s == OK {
            self.t += h;
        }
        s
    }

    /// fmi2GetReal into a caller-provided buffer.
    pub fn get_real_into(&self, vrs: &[u32], out: &mut [f64]) -> i32 {
        assert_eq!(vrs.len(), out.len());
        unsafe { fmi2::fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) as i32 }
    }

    pub fn get_real(&self, vrs: &[u32]) -> (i32, Vec<f64>) {
        let mut out = vec![0.0; vrs.len()];
        let s = self.get_real_into(vrs, &mut out);
        (s, out)
    }

    pub fn set_real(&self, vrs: &[u32], values: &[f64]) -> i32 {
        assert_eq!(vrs.len(), values.len());
        unsafe { fmi2::fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) as i32 }
    }

    pub fn set_boolean(&self, vrs: &[u32], values: &[bool]) -> i32 {
        assert_eq!(vrs.len(), values.len());
        let v: Vec<i32> = values.iter().map(|&b| i32::from(b)).collect();
        unsafe { fmi2::fmi2SetBoolean(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr()) as i32 }
    }

    pub fn set_integer(&self, vrs: &[u32], values: &[i32]) -> i32 {
        assert_eq!(vrs.len(), values.len());
        unsafe { fmi2::fmi2SetInteger(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) as i32 }
    }

    /// fmi2GetFMUstate into a new state.
    pub fn get_state(&self) -> (i32, fmi2::fmi2FMUstate) {
        let mut st: fmi2::fmi2FMUstate = std::ptr::null_mut();
        let s = unsafe { fmi2::fmi2GetFMUstate(self.c, &mut st) as i32 };
        (s, st)
    }

    pub fn set_state(&self, st: fmi2::fmi2FMUstate) -> i32 {
        unsafe { fmi2::fmi2SetFMUstate(self.c, st) as i32 }
    }

    pub fn free_state(&self, mut st: fmi2::fmi2FMUstate) -> i32 {
        unsafe { fmi2::fmi2FreeFMUstate(self.c, &mut st) as i32 }
    }

    /// The serialized bytes of a state.
    pub fn serialize(&self, st: fmi2::fmi2FMUstate) -> (i32, Vec<u8>) {
        let mut n = 0usize;
        let s = unsafe { fmi2::fmi2SerializedFMUstateSize(self.c, st, &mut n) as i32 };
        if s != OK {
            return (s, Vec::new());
        }
        let mut buf = vec![0u8; n];
        let s =
            unsafe { fmi2::fmi2SerializeFMUstate(self.c, st, buf.as_mut_ptr().cast(), n) as i32 };
        (s, buf)
    }

    pub fn deserialize(&self, bytes: &[u8]) -> (i32, fmi2::fmi2FMUstate) {
        let mut st: fmi2::fmi2FMUstate = std::ptr::null_mut();
        let s = unsafe {
            fmi2::fmi2DeSerializeFMUstate(self.c, bytes.as_ptr().cast(), bytes.len(), &mut st)
                as i32
        };
        (s, st)
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2::fmi2FreeInstance(self.c) };
    }
}
