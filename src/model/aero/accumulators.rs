//! Sums of panel forces about the cg and length-weighted mean pressures per region.

use super::{ForceSplit, RegionPressures};

/// Force (s, z components, N/m) on one panel in three parts, and its total pressure (Pa).
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct PanelForce {
    pub steady: (f64, f64),
    pub unsteady: (f64, f64),
    pub viscous: (f64, f64),
    pub p_total: f64,
}

impl PanelForce {
    /// z-force of all three parts (N/m, down).
    pub fn fz(&self) -> f64 {
        self.steady.1 + self.unsteady.1 + self.viscous.1
    }
}

/// Body-axis sums of one contribution.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Sum {
    pub fx: f64,
    pub fz: f64,
    pub m: f64,
}

impl Sum {
    /// Adds the force (f_s, f_z) acting at (s, z) about the cg: M = r_z F_x - r_x F_z with
    /// F_x = -f_s, r_x = -(s - s_cg), r_z = z - z_cg.
    fn add(&mut self, f: (f64, f64), s: f64, z: f64, cg: (f64, f64)) {
        let fx = -f.0;
        self.fx += fx;
        self.fz += f.1;
        self.m += (z - cg.1) * fx + (s - cg.0) * f.1;
    }

    /// Lift, drag and moment in wind axes at angle of attack `alpha` (rad).
    pub fn wind(&self, alpha: f64) -> ForceSplit {
        let (sa, ca) = alpha.sin_cos();
        ForceSplit {
            lift_n_per_m: self.fx * sa - self.fz * ca,
            drag_n_per_m: -(self.fx * ca + self.fz * sa),
            moment_nm_per_m: self.m,
        }
    }
}

/// The three contributions summed separately.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Sums {
    pub steady: Sum,
    pub unsteady: Sum,
    pub viscous: Sum,
}

impl Sums {
    /// Adds the panel force `f` acting at (s, z) about the cg.
    pub fn add(&mut self, f: &PanelForce, at: (f64, f64), cg: (f64, f64)) {
        self.steady.add(f.steady, at.0, at.1, cg);
        self.unsteady.add(f.unsteady, at.0, at.1, cg);
        self.viscous.add(f.viscous, at.0, at.1, cg);
    }

    /// Total body-axis sum.
    pub fn total(&self) -> Sum {
        Sum {
            fx: self.steady.fx + self.unsteady.fx + self.viscous.fx,
            fz: self.steady.fz + self.unsteady.fz + self.viscous.fz,
            m: self.steady.m + self.unsteady.m + self.viscous.m,
        }
    }
}

/// Length-weighted mean accumulator.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Mean {
    pl: f64,
    l: f64,
}

impl Mean {
    pub fn add(&mut self, p: f64, l: f64) {
        self.pl += p * l;
        self.l += l;
    }
    fn get(&self) -> f64 {
        if self.l > 0.0 {
            self.pl / self.l
        } else {
            0.0
        }
    }
}

/// One mean per region of [`RegionPressures`].
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Means {
    pub upper_fore: Mean,
    pub upper_aft: Mean,
    pub lower_fore: Mean,
    pub nacelle: Mean,
    pub aftbody: Mean,
    pub elev_lower: Mean,
    pub elev_upper: Mean,
    pub can_lower: Mean,
    pub can_upper: Mean,
}

impl Means {
    pub fn get(&self) -> RegionPressures {
        RegionPressures {
            upper_forebody_pa: self.upper_fore.get(),
            upper_aft_pa: self.upper_aft.get(),
            lower_forebody_pa: self.lower_fore.get(),
            nacelle_pa: self.nacelle.get(),
            aftbody_pa: self.aftbody.get(),
            elevator_lower_pa: self.elev_lower.get(),
            elevator_upper_pa: self.elev_upper.get(),
            canard_lower_pa: self.can_lower.get(),
            canard_upper_pa: self.can_upper.get(),
        }
    }
}
