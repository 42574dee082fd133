//! The turbulence and the discrete gust through the FMI API: off by default, the same
//! turbulence bit for bit whatever the communication step, the integrator or a save/restore in
//! between, a clear error for bad parameters, and the flight responding to them.

mod support;

use support::fmu::{self, Fmu, ERROR, OK};

/// An initialized FMU with the turbulence of `seed` at `sigma_w` m/s and `integrator_method`.
fn turbulent(seed: i32, sigma_w: f64, method: i32) -> Fmu {
    turbulent_from(seed, sigma_w, method, 0.0)
}

/// [`turbulent`], initialized at `start_s`.
fn turbulent_from(seed: i32, sigma_w: f64, method: i32, start_s: f64) -> Fmu {
    let uri = fmu::resource_uri();
    let mut f = Fmu::instantiate("turbulence", Some(&uri)).expect("instantiate");
    assert_eq!(
        f.set_real(&[fmu::vr("turbulence_intensity")], &[sigma_w]),
        OK
    );
    assert_eq!(f.set_integer(&[fmu::vr("turbulence_seed")], &[seed]), OK);
    assert_eq!(
        f.set_integer(&[fmu::vr("integrator_method")], &[method]),
        OK
    );
    f.initialize(start_s);
    f
}

fn turbulence_vrs() -> [u32; 2] {
    [
        fmu::vr("turbulence_vertical_velocity"),
        fmu::vr("turbulence_longitudinal_velocity"),
    ]
}

/// The turbulence outputs' bits every 0.05 s over `steps` steps of `h` from the FMU's time.
fn record(f: &mut Fmu, h: f64, steps: usize) -> Vec<[u64; 2]> {
    let per = (0.05 / h).round() as usize;
    let vrs = turbulence_vrs();
    let mut out = Vec::new();
    for k in 1..=steps {
        assert_eq!(f.step(h), OK, "{}", f.log_text());
        if k % per == 0 {
            let (s, v) = f.get_real(&vrs);
            assert_eq!(s, OK);
            out.push([v[0].to_bits(), v[1].to_bits()]);
        }
    }
    out
}

/// Off by default: both turbulence outputs and the discrete gust are exactly 0.
#[test]
fn analytic_turbulence_off_by_default_is_zero() {
    let uri = fmu::resource_uri();
    let mut f = Fmu::instantiate("off", Some(&uri)).expect("instantiate");
    f.initialize(0.0);
    let vrs = [
        fmu::vr("turbulence_vertical_velocity"),
        fmu::vr("turbulence_longitudinal_velocity"),
        fmu::vr("discrete_gust_velocity"),
    ];
    for _ in 0..20 {
        assert_eq!(f.step(0.01), OK);
        assert_eq!(f.get_real(&vrs).1, vec![0.0; 3]);
    }
}

/// Seed 9 at 3 m/s over 1 s: the same turbulence outputs to the bit with communication steps of
/// 0.005, 0.01 and 0.05 s, with the classical Runge-Kutta integrator instead of the default
/// error-controlled exponential one, and after a get/set of the FMU state and a serialize /
/// deserialize into a new instance in the middle; they are not zero and another seed differs.
#[test]
fn regress_turbulence_bit_identical_across_steps_integrators_and_restores() {
    let reference = record(&mut turbulent(9, 3.0, 7), 0.01, 100);
    assert_eq!(reference.len(), 20);
    assert!(reference.iter().all(|r| r[0] != 0 && r[1] != 0));
    for h in [0.005f64, 0.05] {
        let steps = (1.0 / h).round() as usize;
        assert_eq!(
            record(&mut turbulent(9, 3.0, 7), h, steps),
            reference,
            "h {h}"
        );
    }
    assert_eq!(
        record(&mut turbulent(9, 3.0, 4), 0.01, 100),
        reference,
        "RK4"
    );
    // get the state at 0.45 s, fly on, come back and fly the second half again
    let mut f = turbulent(9, 3.0, 7);
    let mut first = record(&mut f, 0.005, 90);
    let (s, st) = f.get_state();
    assert_eq!(s, OK);
    let (s, bytes) = f.serialize(st);
    assert_eq!(s, OK);
    let t_saved = f.t;
    record(&mut f, 0.05, 5);
    assert_eq!(f.set_state(st), OK);
    f.t = t_saved;
    let mut again = first.clone();
    again.extend(record(&mut f, 0.05, 11));
    assert_eq!(again, reference, "after set_state");
    assert_eq!(f.free_state(st), OK);
    // a new instance from the serialized bytes
    let mut g = turbulent(9, 3.0, 7);
    let (s, st) = g.deserialize(&bytes);
    assert_eq!(s, OK);
    assert_eq!(g.set_state(st), OK);
    g.t = t_saved;
    first.extend(record(&mut g, 0.01, 55));
    assert_eq!(first, reference, "after deserialize");
    assert_eq!(g.free_state(st), OK);
    assert_ne!(record(&mut turbulent(10, 3.0, 7), 0.01, 100), reference);
}

/// The turbulence moves the flight: the angle of attack and the airspeed the aerodynamics sees
/// (Mach) leave those of the calm run; the reported Mach number is that of the air-relative
/// velocity V - u_g.
#[test]
fn analytic_turbulence_enters_the_air_relative_velocity() {
    let vrs = [
        fmu::vr("mach"),
        fmu::vr("velocity"),
        fmu::vr("turbulence_longitudinal_velocity"),
    ];
    let mut f = turbulent(4, 3.0, 7);
    record(&mut f, 0.01, 30);
    let (_, v) = f.get_real(&vrs);
    let (_, a) = f.get_real(&[fmu::vr("ambient_temperature")]);
    // a = sqrt(gamma R T) with the US76 air constants
    let sound = (1.4 * 287.053 * a[0]).sqrt();
    let m_air = (v[1] - v[2]) / sound;
    assert!((v[0] / m_air - 1.0).abs() < 1e-4, "{} vs {m_air}", v[0]);
    assert_ne!(v[2], 0.0);
}

/// The 1-cosine gust through the FMU: 0 before its start, v_m / 2 (1 - cos(pi x / d_m)) at
/// x = V0 (t - t_g) with V0 the initial airspeed (the `velocity` output at t = 0), and v_m
/// once through.
#[test]
fn analytic_discrete_gust_through_the_fmu() {
    let uri = fmu::resource_uri();
    let mut f = Fmu::instantiate("gust", Some(&uri)).expect("instantiate");
    let set = |n: &str, v: f64| assert_eq!(f.set_real(&[fmu::vr(n)], &[v]), OK);
    set("discrete_gust_amplitude", 2.0);
    set("discrete_gust_start_time", 0.1);
    set("discrete_gust_length", 600.0);
    f.initialize(0.0);
    let v0 = f.get_real(&[fmu::vr("velocity")]).1[0];
    let g = fmu::vr("discrete_gust_velocity");
    for k in 1..=50 {
        assert_eq!(f.step(0.01), OK);
        let t = k as f64 * 0.01;
        let x = v0 * (t - 0.1);
        let want = if x <= 0.0 {
            0.0
        } else if x >= 600.0 {
            2.0
        } else {
            1.0 - (std::f64::consts::PI * x / 600.0).cos()
        };
        let got = f.get_real(&[g]).1[0];
        assert!((got - want).abs() < 1e-12, "t {t}: {got} vs {want}");
    }
}

/// Bad parameters are refused (values that are not finite by fmi2SetReal, the others at
/// initialization) with a message naming them.
#[test]
fn ref_bad_disturbance_parameters_refused() {
    for (name, value) in [
        ("turbulence_intensity", -1.0),
        ("turbulence_intensity", f64::NAN),
        // at or above the airspeed (2392 m/s at the default trim)
        ("turbulence_intensity", 2500.0),
        ("turbulence_scale_length_vertical", f64::INFINITY),
        ("discrete_gust_length", 0.0),
    ] {
        let uri = fmu::resource_uri();
        let mut f = Fmu::instantiate("bad", Some(&uri)).expect("instantiate");
        if f.set_real(&[fmu::vr(name)], &[value]) == ERROR {
            // values that are not finite are refused by fmi2SetReal already
            assert!(!value.is_finite(), "{name} = {value}");
            continue;
        }
        if name == "discrete_gust_length" {
            assert_eq!(
                f.set_real(&[fmu::vr("discrete_gust_amplitude")], &[1.0]),
                OK
            );
        }
        assert_eq!(f.setup(0.0), OK);
        unsafe {
            assert_eq!(
                HypersonicVehicle::fmi2::fmi2EnterInitializationMode(f.c) as i32,
                OK
            );
            assert_eq!(
                HypersonicVehicle::fmi2::fmi2ExitInitializationMode(f.c) as i32,
                ERROR,
                "{name} = {value}"
            );
        }
        if fmu::CAPTURES_LOG {
            assert!(f.log_text().contains(name), "{}", f.log_text());
        }
    }
}

/// `turbulence_intensity` and `turbulence_seed` are tunable: set between steps, they start the
/// turbulence afresh at that communication point, as an initialization there would. After a
/// calm 0.5 s, seed 9 at 3 m/s switched on gives over the next second the turbulence outputs
/// of an FMU initialized at t = 0.5 s with them, to the bit, whatever the communication steps
/// before and after; the same after a serialize / deserialize into an instance initialized
/// calm and into one not initialized, which rebuilds the simulation for the saved parameters
/// (the state holds the new grid's origin; the initialization is calm, so the rebuild does
/// not depend on the turbulence parameters); setting the values in force again changes
/// nothing; another seed differs; a negative intensity is refused, naming it, and the
/// turbulence flies on unchanged.
#[test]
fn regress_tunable_turbulence_starts_afresh_at_the_change() {
    let intensity = fmu::vr("turbulence_intensity");
    let seed = fmu::vr("turbulence_seed");
    let switch_on = |f: &Fmu, s: i32| {
        assert_eq!(f.set_integer(&[seed], &[s]), OK);
        assert_eq!(f.set_real(&[intensity], &[3.0]), OK);
    };
    let calm = |h: f64| {
        let mut f = turbulent(9, 0.0, 7);
        let zeros = record(&mut f, h, (0.5 / h).round() as usize);
        assert!(zeros.iter().all(|r| *r == [0, 0]));
        f
    };
    let reference = record(&mut turbulent_from(9, 3.0, 7, 0.5), 0.01, 100);
    assert_eq!(reference.len(), 20);
    assert!(reference.iter().all(|r| r[0] != 0 && r[1] != 0));
    for (before, after) in [(0.01f64, 0.01f64), (0.05, 0.005), (0.005, 0.05)] {
        let mut f = calm(before);
        switch_on(&f, 9);
        let steps = (1.0 / after).round() as usize;
        assert_eq!(
            record(&mut f, after, steps),
            reference,
            "h {before}, {after}"
        );
    }
    // saved 0.4 s after the change, continued in a calm instance from the serialized bytes
    let mut f = calm(0.01);
    switch_on(&f, 9);
    let mut first = record(&mut f, 0.01, 40);
    let (s, st) = f.get_state();
    assert_eq!(s, OK);
    let (s, bytes) = f.serialize(st);
    assert_eq!(s, OK);
    assert_eq!(f.free_state(st), OK);
    let uri = fmu::resource_uri();
    let fresh = Fmu::instantiate("fresh", Some(&uri)).expect("instantiate");
    let flight = [fmu::vr("alpha"), fmu::vr("altitude"), fmu::vr("eta_1")];
    let mut flights = Vec::new();
    for (name, mut g) in [("calm", turbulent(1, 0.0, 7)), ("uninitialized", fresh)] {
        let (s, st) = g.deserialize(&bytes);
        assert_eq!(s, OK);
        assert_eq!(g.set_state(st), OK, "{}", g.log_text());
        assert_eq!(g.free_state(st), OK);
        g.t = f.t;
        let mut again = first.clone();
        again.extend(record(&mut g, 0.01, 60));
        assert_eq!(
            again, reference,
            "after deserialize into the {name} instance"
        );
        flights.push((name, g.get_real(&flight).1));
    }
    // the values in force set again: no change; a bad intensity: refused, no change
    switch_on(&f, 9);
    assert_eq!(f.set_real(&[intensity], &[-1.0]), ERROR);
    if fmu::CAPTURES_LOG {
        assert!(
            f.log_text().contains("turbulence_intensity"),
            "{}",
            f.log_text()
        );
    }
    assert_eq!(f.get_real(&[intensity]).1, vec![3.0]);
    first.extend(record(&mut f, 0.01, 60));
    assert_eq!(first, reference, "after setting the same values");
    // the flight itself, not only the turbulence, continues to the bit
    let flown = f.get_real(&flight).1;
    for (name, g) in flights {
        assert_eq!(
            g, flown,
            "flight after deserialize into the {name} instance"
        );
    }
    let mut other = calm(0.01);
    switch_on(&other, 10);
    assert_ne!(record(&mut other, 0.01, 100), reference);
}

/// A retune leaves no derivative kept from the air before it: after a calm 0.5 s, seed 9 at
/// 3 m/s switched on and flown for 0.2 s gives the flight, to the bit at every step, of the same
/// instance saved and restored right after the change (the restore evaluates the first stage
/// afresh under the new turbulence). A first stage kept from the calm air would start the
/// first step after the change with the wrong derivative (checked: it fails when the
/// turbulence is left out of the kept derivative's key).
#[test]
fn regress_retune_refuses_the_first_stage_kept_from_the_calm_air() {
    let flight = [
        fmu::vr("alpha"),
        fmu::vr("altitude"),
        fmu::vr("pitch_rate"),
        fmu::vr("eta_1"),
    ];
    let fly = |restore: bool| {
        let mut f = turbulent(9, 0.0, 7);
        for _ in 0..50 {
            assert_eq!(f.step(0.01), OK, "{}", f.log_text());
        }
        assert_eq!(f.set_integer(&[fmu::vr("turbulence_seed")], &[9]), OK);
        assert_eq!(f.set_real(&[fmu::vr("turbulence_intensity")], &[3.0]), OK);
        if restore {
            let (s, st) = f.get_state();
            assert_eq!(s, OK);
            assert_eq!(f.set_state(st), OK, "{}", f.log_text());
            assert_eq!(f.free_state(st), OK);
        }
        (0..20)
            .map(|_| {
                assert_eq!(f.step(0.01), OK, "{}", f.log_text());
                let (s, v) = f.get_real(&flight);
                assert_eq!(s, OK);
                v.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
            })
            .collect::<Vec<_>>()
    };
    assert_eq!(fly(false), fly(true));
}
