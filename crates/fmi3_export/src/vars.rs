//! The FMI 3.0 variables of an FMU as `fmi_vars::fmi3` generates them from its FMI 2.0
//! modelDescription.xml, and the map of FMI 3.0 value references (scalars and arrays) onto the
//! FMI 2.0 ones its model answers.

use crate::scratch::Scratch;

/// What an FMI 3.0 variable is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Float64,
    Int32,
    Boolean,
    String,
    /// The independent variable: the FMU's time, kept by the export layer.
    Time,
}

impl Kind {
    pub fn name(self) -> &'static str {
        match self {
            Kind::Float64 | Kind::Time => "Float64",
            Kind::Int32 => "Int32",
            Kind::Boolean => "Boolean",
            Kind::String => "String",
        }
    }
}

/// One row of the generated table: FMI 3.0 value reference `vr` is `len` FMI 2.0 variables of
/// its type from value reference `first` on (an array when `len` > 1).
#[derive(Debug, Clone, Copy)]
pub struct Var3 {
    pub vr: u32,
    pub kind: Kind,
    pub first: u32,
    pub len: u32,
    pub name: &'static str,
    /// Whether it has a start value (what an importer may read in Instantiated).
    pub start: bool,
}

/// The row of value reference `vr` in a table sorted by value reference.
pub fn find(table: &[Var3], vr: u32) -> Option<&Var3> {
    table
        .binary_search_by_key(&vr, |v| v.vr)
        .ok()
        .map(|i| &table[i])
}

/// The FMI 2.0 value references an FMI 3.0 call reads or writes, in order (an array's
/// reference stands for all its elements), and how many of its values are `time` (which the
/// export layer gives, not the model).
pub struct Refs {
    pub model: Scratch<u32>,
    pub times: usize,
}

impl Refs {
    /// The number of values the call's references stand for.
    pub fn values(&self) -> usize {
        self.model.len() + self.times
    }
}

/// The row of `vr` if it is of `kind` (Float64 also takes `time` when `with_time`); the
/// reason when it is unknown or of another type.
fn row(table: &[Var3], vr: u32, kind: Kind, with_time: bool) -> Result<&Var3, String> {
    let Some(v) = find(table, vr) else {
        return Err(format!("unknown value reference {vr}"));
    };
    match v.kind {
        Kind::Time if kind == Kind::Float64 && with_time => Ok(v),
        Kind::Time if kind == Kind::Float64 => Err(format!(
            "value reference {vr} is the independent variable time"
        )),
        k if k == kind => Ok(v),
        k => Err(format!(
            "value reference {vr} ({}) is of type {}, not {}",
            v.name,
            k.name(),
            kind.name()
        )),
    }
}

/// The model's value references of `vrs`, all of `kind` (see [`row`]); no allocation up to
/// [`STACK_VALUES`](crate::scratch::STACK_VALUES) references.
pub fn model_refs(
    table: &[Var3],
    vrs: &[u32],
    kind: Kind,
    with_time: bool,
) -> Result<Refs, String> {
    let (mut n, mut times) = (0, 0);
    for &vr in vrs {
        match row(table, vr, kind, with_time)? {
            v if v.kind == Kind::Time => times += 1,
            v => n += v.len as usize,
        }
    }
    let mut model = Scratch::new(n);
    let mut at = 0;
    for &vr in vrs {
        if let Some(v) = find(table, vr).filter(|v| v.kind != Kind::Time) {
            for (slot, r) in model[at..at + v.len as usize].iter_mut().zip(v.first..) {
                *slot = r;
            }
            at += v.len as usize;
        }
    }
    Ok(Refs { model, times })
}

/// Puts the values of `time` where `vrs` ask for it in `out`, whose first values are the model's
/// ones for the other references, in order (moved back to their places, from the end).
pub fn place_times(table: &[Var3], vrs: &[u32], out: &mut [f64], time: f64) {
    let times = vrs
        .iter()
        .filter(|&&vr| find(table, vr).is_some_and(|v| v.kind == Kind::Time))
        .count();
    let (mut src, mut dst) = (out.len() - times, out.len());
    for &vr in vrs.iter().rev() {
        match find(table, vr) {
            Some(v) if v.kind == Kind::Time => {
                dst -= 1;
                out[dst] = time;
            }
            Some(v) => {
                for _ in 0..v.len {
                    dst -= 1;
                    src -= 1;
                    out[dst] = out[src];
                }
            }
            None => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const T: [Var3; 3] = [
        Var3 {
            vr: 0,
            kind: Kind::Float64,
            first: 0,
            len: 1,
            name: "a",
            start: true,
        },
        Var3 {
            vr: 1,
            kind: Kind::Float64,
            first: 1,
            len: 3,
            name: "b",
            start: false,
        },
        Var3 {
            vr: 9,
            kind: Kind::Time,
            first: 0,
            len: 1,
            name: "time",
            start: false,
        },
    ];

    /// FMI 3.0 section 2.2.7.1: an array's value reference stands for all its elements, in
    /// order; references of another type or unknown ones are refused; `time` comes from the
    /// export layer, at its place among the model's values.
    #[test]
    fn ref_fmi3_array_references_expand_to_their_elements() {
        let r = model_refs(&T, &[1, 0, 9], Kind::Float64, true).unwrap();
        assert_eq!(
            (&r.model[..], r.times, r.values()),
            (&[1, 2, 3, 0][..], 1, 5)
        );
        assert!(model_refs(&T, &[9], Kind::Float64, false).is_err());
        assert!(model_refs(&T, &[2], Kind::Float64, true)
            .err()
            .unwrap()
            .contains("unknown"));
        assert!(model_refs(&T, &[0], Kind::Int32, true)
            .err()
            .unwrap()
            .contains("not Int32"));
        let mut out = [10.0, 11.0, 12.0, 13.0, f64::NAN, f64::NAN];
        place_times(&T, &[9, 1, 9, 0], &mut out, 7.5);
        assert_eq!(out, [7.5, 10.0, 11.0, 12.0, 7.5, 13.0]);
    }
}
