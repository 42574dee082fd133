//! The two macros [`export_fmi3!`](crate::export_fmi3) uses for what the FMU does not have: the
//! functions of a missing capability, and the getters and setters of a missing type (exported at
//! the crate's root, as `#[macro_export]` puts them).

/// Exports, for the model type `$m`, the functions of a capability the FMU does not have (given
/// as `name(arguments);`): each answers fmi3Error with the message `$why` (for [`export_fmi3!`]).
#[doc(hidden)]
#[macro_export]
macro_rules! not_provided {
    ($m:ty, $why:expr; $( $name:ident ( $( $arg:ident : $t:ty ),* ); )* ) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $name(
                c: $crate::types::fmi3Instance,
                $( $arg: $t ),*
            ) -> $crate::types::fmi3Status {
                let _ = ($( $arg, )*);
                $crate::entry::not_provided::<$m>(c, stringify!($name), $why)
            }
        )*
    };
}

/// Exports, for the model type `$m`, the getter and setter of each FMI 3.0 type (name, Rust type,
/// the two functions) the FMU has no variable of: an error for any value reference (for
/// [`export_fmi3!`]).
#[doc(hidden)]
#[macro_export]
macro_rules! no_such_type {
    ($m:ty; $( $ty:ident $rust:ty, $get:ident $set:ident; )* ) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $get(
                c: $crate::types::fmi3Instance,
                vr: *const $crate::types::fmi3ValueReference,
                nvr: $crate::libc::size_t,
                values: *mut $rust,
                nValues: $crate::libc::size_t,
            ) -> $crate::types::fmi3Status {
                let _ = (vr, values, nValues);
                $crate::entry::no_such_type::<$m>(c, stringify!($get), stringify!($ty), nvr)
            }

            #[no_mangle]
            pub unsafe extern "C" fn $set(
                c: $crate::types::fmi3Instance,
                vr: *const $crate::types::fmi3ValueReference,
                nvr: $crate::libc::size_t,
                values: *const $rust,
                nValues: $crate::libc::size_t,
            ) -> $crate::types::fmi3Status {
                let _ = (vr, values, nValues);
                $crate::entry::no_such_type::<$m>(c, stringify!($set), stringify!($ty), nvr)
            }
        )*
    };
}
