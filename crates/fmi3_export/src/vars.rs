//! The FMI 3.0 variables of an FMU as `fmi_vars::fmi3` generates them from its FMI 2.0
//! modelDescription.xml, and the map of FMI 3.0 value references (scalars and arrays) onto the
//! FMI 2.0 ones its model answers.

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
}

/// Where one FMI 3.0 value goes: an FMI 2.0 value reference, or the FMU's time.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Slot {
    Model(u32),
    Time,
}

/// The row of value reference `vr` in a table sorted by value reference.
pub fn find(table: &[Var3], vr: u32) -> Option<&Var3> {
    table
        .binary_search_by_key(&vr, |v| v.vr)
        .ok()
        .map(|i| &table[i])
}

/// The values of `vrs`, in order, as slots of `kind` (Float64 also takes `time` when
/// `with_time`); the reason when a reference is unknown or of another type.
pub fn expand(
    table: &[Var3],
    vrs: &[u32],
    kind: Kind,
    with_time: bool,
) -> Result<Vec<Slot>, String> {
    let mut out = Vec::with_capacity(vrs.len());
    for &vr in vrs {
        let Some(v) = find(table, vr) else {
            return Err(format!("unknown value reference {vr}"));
        };
        match v.kind {
            Kind::Time if kind == Kind::Float64 && with_time => out.push(Slot::Time),
            Kind::Time if kind == Kind::Float64 => {
                return Err(format!(
                    "value reference {vr} is the independent variable time"
                ))
            }
            k if k == kind => out.extend((v.first..v.first + v.len).map(Slot::Model)),
            k => {
                return Err(format!(
                    "value reference {vr} ({}) is of type {}, not {}",
                    v.name,
                    k.name(),
                    kind.name()
                ))
            }
        }
    }
    Ok(out)
}

/// The FMI 2.0 value references of slots without time.
pub fn model_refs(slots: &[Slot]) -> Vec<u32> {
    slots
        .iter()
        .filter_map(|s| match s {
            Slot::Model(vr) => Some(*vr),
            Slot::Time => None,
        })
        .collect()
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
        },
        Var3 {
            vr: 1,
            kind: Kind::Float64,
            first: 1,
            len: 3,
            name: "b",
        },
        Var3 {
            vr: 9,
            kind: Kind::Time,
            first: 0,
            len: 1,
            name: "time",
        },
    ];

    /// FMI 3.0 section 2.2.7.1: an array's value reference stands for all its elements, in
    /// order; references of another type or unknown ones are refused.
    #[test]
    fn ref_fmi3_array_references_expand_to_their_elements() {
        let s = expand(&T, &[1, 0, 9], Kind::Float64, true).unwrap();
        use Slot::*;
        assert_eq!(s, vec![Model(1), Model(2), Model(3), Model(0), Time]);
        assert_eq!(model_refs(&s), vec![1, 2, 3, 0]);
        assert!(expand(&T, &[9], Kind::Float64, false).is_err());
        assert!(expand(&T, &[2], Kind::Float64, true)
            .unwrap_err()
            .contains("unknown"));
        assert!(expand(&T, &[0], Kind::Int32, true)
            .unwrap_err()
            .contains("not Int32"));
    }
}
