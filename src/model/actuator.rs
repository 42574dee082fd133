//! Actuator dynamics, physics only (not yet part of the vehicle's state): a second-order
//! control-surface actuator with rate and position limits, and a first-order lag for the fuel
//! valve.
//!
//! The surface actuator is the linear second-order system
//! `delta'' = omega^2 (delta_c - delta) - 2 zeta omega delta'`, transfer function
//! `omega^2 / (s^2 + 2 zeta omega s + omega^2)`, written as a rate loop so that the rate limit
//! is an exact saturation of the commanded rate: `r_c = omega / (2 zeta) (delta_c - delta)`,
//! clamped to `+-rate_limit`, and `delta'' = 2 zeta omega (r_c - delta')`. Inside the limits the
//! two forms are the same system; at the limit the rate settles exponentially (time constant
//! 1 / (2 zeta omega)) onto the limit, so the deflection ramps at the limited rate. The
//! right-hand side is continuous in the state (piecewise linear), which an error-controlled
//! integrator steps through. The command is held within the position limits first (the
//! deflection itself may overshoot a limit by the step response's overshoot,
//! exp(-pi zeta / sqrt(1 - zeta^2)): 4.6 % of the step at zeta = 0.7).
//!
//! Doman's conclusions on the flexible vehicle put the actuator bandwidth at 20 rad/s, with the
//! low-frequency flexible mode (18 rad/s fully fuelled) below it: "possible interactions between
//! structural dynamics and control system" (D. B. Doman, "Modeling and Control Challenges for
//! Airbreathing Hypersonic Vehicles", slides, SAE Aerospace Guidance & Control Committee
//! meeting, Air Force Research Laboratory, 2007).

/// A second-order actuator with rate and position limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SecondOrder {
    /// Natural frequency omega (rad/s).
    pub omega_rad_s: f64,
    /// Damping ratio zeta (-), positive.
    pub zeta: f64,
    /// Largest deflection rate (rad/s), positive (infinite: no limit).
    pub rate_limit: f64,
    /// Deflection limits (rad), `min < max`.
    pub min: f64,
    pub max: f64,
}

/// Which limit of an actuator is active at one evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Limits {
    pub position: bool,
    pub rate: bool,
}

impl SecondOrder {
    /// `[delta', delta'']` at the deflection `delta` (rad) and rate `rate` (rad/s) for the
    /// command `command` (rad), and the limits that act.
    pub fn derivative(&self, delta: f64, rate: f64, command: f64) -> ([f64; 2], Limits) {
        let held = command.clamp(self.min, self.max);
        let r_c = self.omega_rad_s / (2.0 * self.zeta) * (held - delta);
        let r = r_c.clamp(-self.rate_limit, self.rate_limit);
        let limits = Limits {
            position: held != command,
            rate: r != r_c,
        };
        (
            [rate, 2.0 * self.zeta * self.omega_rad_s * (r - rate)],
            limits,
        )
    }
}

/// A first-order lag `x' = (x_c - x) / tau`, transfer function `1 / (tau s + 1)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FirstOrder {
    /// Time constant tau (s), positive.
    pub tau_s: f64,
}

impl FirstOrder {
    /// `x'` at `x` for the command `command`.
    pub fn derivative(&self, x: f64, command: f64) -> f64 {
        (command - x) / self.tau_s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SURFACE: SecondOrder = SecondOrder {
        omega_rad_s: 20.0,
        zeta: 0.7,
        rate_limit: f64::INFINITY,
        min: -0.5,
        max: 0.5,
    };

    /// Classical fourth-order Runge-Kutta over `n` steps of `h` of the second-order actuator
    /// with the command `u(t)`; calls `each(t, delta, rate)` after every step.
    fn fly(
        a: &SecondOrder,
        h: f64,
        n: usize,
        u: impl Fn(f64) -> f64,
        mut each: impl FnMut(f64, f64, f64),
    ) {
        let mut s = [0.0f64; 2];
        let f = |t: f64, s: [f64; 2]| a.derivative(s[0], s[1], u(t)).0;
        for k in 0..n {
            let t = k as f64 * h;
            let k1 = f(t, s);
            let k2 = f(
                t + h / 2.0,
                [s[0] + h / 2.0 * k1[0], s[1] + h / 2.0 * k1[1]],
            );
            let k3 = f(
                t + h / 2.0,
                [s[0] + h / 2.0 * k2[0], s[1] + h / 2.0 * k2[1]],
            );
            let k4 = f(t + h, [s[0] + h * k3[0], s[1] + h * k3[1]]);
            for i in 0..2 {
                s[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            each(t + h, s[0], s[1]);
        }
    }

    /// The unit step response of omega^2 / (s^2 + 2 zeta omega s + omega^2) (underdamped):
    /// 1 - exp(-zeta omega t) (cos(omega_d t) + zeta / sqrt(1 - zeta^2) sin(omega_d t)),
    /// omega_d = omega sqrt(1 - zeta^2); a step of 0.1 rad, within 1e-9 rad at every step of
    /// 1e-4 s (RK4's error is about (omega h)^4 / 120 of the step).
    #[test]
    fn analytic_second_order_step_response() {
        let (w, z) = (SURFACE.omega_rad_s, SURFACE.zeta);
        let wd = w * (1.0 - z * z).sqrt();
        let mut worst: f64 = 0.0;
        fly(
            &SURFACE,
            1e-4,
            10_000,
            |_| 0.1,
            |t, d, _| {
                let e = (-z * w * t).exp();
                let want =
                    0.1 * (1.0 - e * ((wd * t).cos() + z / (1.0 - z * z).sqrt() * (wd * t).sin()));
                worst = worst.max((d - want).abs());
            },
        );
        assert!(worst < 1e-9, "{worst}");
    }

    /// Sinusoidal commands at 2, 20 and 60 rad/s: after the transient (6 s, 84 time constants
    /// 1 / (zeta omega)), the gain and phase of the response are those of the transfer
    /// function, |H| = omega^2 / sqrt((omega^2 - W^2)^2 + (2 zeta omega W)^2),
    /// phase = -atan2(2 zeta omega W, omega^2 - W^2), from a least-squares fit of
    /// a sin(W t) + b cos(W t) over whole periods.
    #[test]
    fn analytic_second_order_frequency_response() {
        let (w, z) = (SURFACE.omega_rad_s, SURFACE.zeta);
        for big_w in [2.0, 20.0, 60.0] {
            let (h, n) = (2e-4, 50_000);
            let t_fit = 6.0;
            let (mut ss, mut sc) = (0.0, 0.0);
            let mut count = 0.0;
            let periods = ((10.0 - t_fit) * big_w / std::f64::consts::TAU).floor();
            let t_end = t_fit + periods * std::f64::consts::TAU / big_w;
            fly(
                &SURFACE,
                h,
                n,
                |t| 0.01 * (big_w * t).sin(),
                |t, d, _| {
                    if t > t_fit && t <= t_end + 1e-12 {
                        ss += d * (big_w * t).sin();
                        sc += d * (big_w * t).cos();
                        count += 1.0;
                    }
                },
            );
            let (a, b) = (2.0 * ss / count / 0.01, 2.0 * sc / count / 0.01);
            let gain = a.hypot(b);
            let phase = b.atan2(a);
            let want_gain =
                w * w / ((w * w - big_w * big_w).powi(2) + (2.0 * z * w * big_w).powi(2)).sqrt();
            let want_phase = -(2.0 * z * w * big_w).atan2(w * w - big_w * big_w);
            assert!(
                (gain / want_gain - 1.0).abs() < 1e-3,
                "W {big_w}: gain {gain} vs {want_gain}"
            );
            assert!(
                (phase - want_phase).abs() < 1e-3,
                "W {big_w}: phase {phase} vs {want_phase}"
            );
        }
    }

    /// A step far beyond what the rate limit lets the actuator follow at once: the rate settles
    /// onto the limit as 0.5 exp(-2 zeta omega t) (below 1e-6 from 0.47 s on), and until the
    /// deflection comes within rate_limit 2 zeta / omega of the command (0.465 rad, near
    /// 0.95 s) it ramps at the limit; the flags say so; the command beyond the position limit
    /// is held at the limit, which the deflection then settles on.
    #[test]
    fn analytic_rate_limited_ramp() {
        let a = SecondOrder {
            rate_limit: 0.5,
            ..SURFACE
        };
        let mut samples = Vec::new();
        fly(&a, 1e-4, 20_000, |_| 0.8, |t, d, r| samples.push((t, d, r)));
        let ramp: Vec<_> = samples
            .iter()
            .filter(|(t, _, _)| (0.5..0.85).contains(t))
            .collect();
        for &&(t, _, r) in &ramp {
            assert!((r - 0.5).abs() < 1e-6, "t {t}: rate {r}");
        }
        let (t0, d0, _) = *ramp[0];
        let (t1, d1, _) = *ramp[ramp.len() - 1];
        assert!(((d1 - d0) / (t1 - t0) - 0.5).abs() < 1e-6);
        let (_, lim) = a.derivative(d0, 0.5, 0.8);
        assert!(lim.rate && lim.position);
        let (_, d_end, _) = samples[samples.len() - 1];
        assert!((d_end - 0.5).abs() < 1e-4, "{d_end}");
        let (_, lim) = a.derivative(0.1, 0.0, 0.11);
        assert_eq!(lim, Limits::default());
    }

    /// The first-order lag's step response 1 - exp(-t / tau), within 1e-10 with RK4 steps of
    /// tau / 1000 (a tenth-of-a-second valve).
    #[test]
    fn analytic_first_order_step_response() {
        let v = FirstOrder { tau_s: 0.1 };
        let (h, mut x) = (1e-4, 0.0);
        for k in 0..3000 {
            let f = |x: f64| v.derivative(x, 1.0);
            let k1 = f(x);
            let k2 = f(x + h / 2.0 * k1);
            let k3 = f(x + h / 2.0 * k2);
            let k4 = f(x + h * k3);
            x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            let t = (k + 1) as f64 * h;
            assert!((x - (1.0 - (-t / 0.1).exp())).abs() < 1e-10, "t {t}");
        }
    }
}
