//! Unit tests of the executive: re-evaluations with changed control surfaces or at a moved point
//! against full evaluations, to the bit.

use super::*;
use crate::model::config::DEFAULT_VEHICLE_JSON;
use crate::model::vehicle::default_scenario;

/// The derivative at the current state with `inputs`, taking from the evaluation before
/// what it shares, as an input change at the start of a step does (the bits).
fn after(sim: &mut Simulation, inputs: &Inputs) -> Vec<u64> {
    rhs!(sim, inputs)
        .eval(
            sim.state.fast.t_s,
            &sim.state.fast.x,
            &mut sim.ws.dx,
            &mut sim.ws.scratch,
        )
        .unwrap();
    sim.ws.dx.iter().map(|v| v.to_bits()).collect()
}

/// An evaluation after one at the same state that differs only in the elevator takes the
/// fuselage, engine and forebody from the first (only the plates and the equations of
/// motion are evaluated again); one that differs in the engine's controls as well takes the
/// forebody and the fuselage ahead of the aftbody; a gust is evaluated in full. Each
/// derivative has the bits of a full evaluation (`regress_*`: the model's own full
/// evaluation is the reference).
#[test]
fn regress_control_surface_reevaluation_is_bit_identical() {
    let doublet = Inputs {
        delta_elevator: 0.5f64.to_radians(),
        ..Inputs::default()
    };
    // away from the trim: elastic deflections, pitch rate and a flow off the trim's
    let mut base = Simulation::new(DEFAULT_VEHICLE_JSON, &default_scenario(), 0.0).unwrap();
    for k in 0..40 {
        base.do_step(k as f64 * 0.01, 0.01, &doublet).unwrap();
    }
    let elevator = Inputs {
        delta_elevator: 0.3f64.to_radians(),
        ..Inputs::default()
    };
    let phi = Inputs {
        delta_equivalence_ratio: 0.01,
        ..elevator
    };
    let gust = Inputs {
        gust_vertical_velocity: 1.0,
        ..elevator
    };
    let diffuser = Inputs {
        delta_diffuser_area_ratio: 0.02,
        ..phi
    };
    for (first, second) in [
        (doublet, elevator),
        (elevator, phi),
        (elevator, gust),
        (phi, elevator),
        (phi, diffuser),
    ] {
        let mut sim = base.clone();
        after(&mut sim, &first);
        let reused = after(&mut sim, &second);
        let mut full = base.clone();
        full.ws.scratch.forget_kept();
        assert_eq!(
            reused,
            after(&mut full, &second),
            "{second:?} after {first:?}"
        );
    }
}

/// What an evaluation keeps for the next ([`super::super::plant`]'s `Kept`, and the
/// aerodynamics' fuselage stage behind it) is refused at another point: after an evaluation
/// at the present state, one with the angle of attack moved by 1e-3 rad, one 0.3 s later (the
/// wall moves with time within a thermal interval) and one after the slow submodels' contents
/// changed (a new epoch) each have the bits of a full evaluation with nothing kept (`regress_*`:
/// the model's own full evaluation is the reference); a reuse of the kept forebody or fuselage
/// at the moved state would not.
#[test]
fn regress_kept_evaluation_is_refused_at_another_point() {
    let inputs = Inputs::default();
    let mut base = Simulation::new(DEFAULT_VEHICLE_JSON, &default_scenario(), 0.0).unwrap();
    for k in 0..40 {
        base.do_step(k as f64 * 0.01, 0.01, &inputs).unwrap();
    }
    let moves: [fn(&mut Simulation); 3] = [
        |s| s.state.fast.x[Layout::ALPHA] += 1e-3,
        |s| s.state.fast.t_s += 0.3,
        |s| {
            let modes = s.slow.modes().clone();
            s.slow.set_modes(modes);
        },
    ];
    for (k, moved) in moves.iter().enumerate() {
        let mut sim = base.clone();
        after(&mut sim, &inputs);
        moved(&mut sim);
        let kept = after(&mut sim, &inputs);
        let mut full = base.clone();
        moved(&mut full);
        full.ws.scratch.forget_kept();
        assert_eq!(kept, after(&mut full, &inputs), "move {k}");
    }
}
