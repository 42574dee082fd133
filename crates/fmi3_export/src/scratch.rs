//! The scratch arrays of one FMI 3.0 call (the FMI 2.0 value references of its arrays, values
//! converted between the standards' types): on the stack up to [`STACK_VALUES`] values, so that
//! the getters and setters of Float64, Int32 and Boolean allocate nothing for the calls an
//! importer makes, on the heap beyond.

use std::ops::{Deref, DerefMut};

/// The values a call holds on the stack (the vehicle has fewer than 200 Float64 values in all).
pub const STACK_VALUES: usize = 256;

/// `len` values of `T`, on the stack when they fit.
pub struct Scratch<T> {
    stack: [T; STACK_VALUES],
    heap: Vec<T>,
    len: usize,
}

impl<T: Copy + Default> Scratch<T> {
    /// `len` default values (no allocation up to [`STACK_VALUES`]).
    pub fn new(len: usize) -> Self {
        Scratch {
            stack: [T::default(); STACK_VALUES],
            heap: if len > STACK_VALUES {
                vec![T::default(); len]
            } else {
                Vec::new()
            },
            len,
        }
    }
}

impl<T> Deref for Scratch<T> {
    type Target = [T];
    fn deref(&self) -> &[T] {
        if self.len > STACK_VALUES {
            &self.heap
        } else {
            &self.stack[..self.len]
        }
    }
}

impl<T> DerefMut for Scratch<T> {
    fn deref_mut(&mut self) -> &mut [T] {
        if self.len > STACK_VALUES {
            &mut self.heap
        } else {
            &mut self.stack[..self.len]
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn contract_scratch_holds_its_length_on_the_stack_and_beyond() {
        for len in [0, 1, STACK_VALUES, STACK_VALUES + 1, 3 * STACK_VALUES] {
            let mut s = Scratch::<u32>::new(len);
            assert_eq!(s.len(), len);
            for (i, x) in s.iter_mut().enumerate() {
                *x = i as u32;
            }
            assert!(s.iter().enumerate().all(|(i, x)| *x == i as u32));
            assert_eq!(s.heap.is_empty(), len <= STACK_VALUES);
        }
    }
}
