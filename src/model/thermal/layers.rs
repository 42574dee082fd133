//! The finite-volume grid through the wall: the layers, outermost first, each cut into cells.
//!
//! The outermost cell is a half cell whose node lies on the outer face, so the node temperature
//! *is* the surface temperature the convective and radiative fluxes depend on. Every other cell
//! has its node at its centre. Material interfaces fall on cell faces, where the conductance is the
//! series (harmonic-mean) combination of the two half cells: `G = 1 / (d_a/k_a + d_b/k_b)`.

use super::material::Material;
use crate::model::error::{ModelError, ModelResult};
use std::ops::Range;

/// One layer of the wall as configured.
#[derive(Debug, Clone, PartialEq)]
pub struct LayerSpec {
    /// Name for messages ("outer skin", ...).
    pub name: String,
    /// Index into the material list.
    pub material: usize,
    /// Thickness (m).
    pub thickness_m: f64,
    /// Number of cells (nodes) in the layer.
    pub nodes: usize,
}

/// One control volume.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cell {
    /// Index into the material list.
    pub material: usize,
    /// Index of the layer it belongs to.
    pub layer: usize,
    /// Thickness (m).
    pub thickness_m: f64,
    /// Distance from the node to the cell's outer face (m).
    pub d_out_m: f64,
    /// Distance from the node to the cell's inner face (m).
    pub d_in_m: f64,
    /// Mass per unit area rho * thickness (kg/m^2).
    pub mass_kg_m2: f64,
}

/// The wall build-up shared by every station: materials, cells and where the structure is.
#[derive(Debug, Clone, PartialEq)]
pub struct Layup {
    materials: Vec<Material>,
    layers: Vec<LayerSpec>,
    cells: Vec<Cell>,
    structure: Range<usize>,
    /// Mass per unit area of the structure's cells (kg/m^2), summed outermost first.
    structure_mass_kg_m2: f64,
}

/// Upper bound on the cells of one layer (keeps a mistyped configuration from allocating wildly).
pub const MAX_NODES_PER_LAYER: usize = 1000;

impl Layup {
    /// Builds the grid. Errors if there is no layer, a thickness is not positive, a node count is
    /// zero or above [`MAX_NODES_PER_LAYER`], or a material index is out of range.
    pub fn new(materials: Vec<Material>, layers: Vec<LayerSpec>) -> ModelResult<Self> {
        if layers.is_empty() {
            return Err(ModelError::Config(
                "thermal: the wall needs at least one layer".into(),
            ));
        }
        let mut cells = Vec::new();
        for (li, layer) in layers.iter().enumerate() {
            let mat = materials.get(layer.material).ok_or_else(|| {
                ModelError::Config(format!(
                    "thermal layer \"{}\": unknown material",
                    layer.name
                ))
            })?;
            if !(layer.thickness_m.is_finite() && layer.thickness_m > 0.0) {
                return Err(ModelError::Config(format!(
                    "thermal layer \"{}\": thickness must be > 0",
                    layer.name
                )));
            }
            if layer.nodes == 0 || layer.nodes > MAX_NODES_PER_LAYER {
                return Err(ModelError::Config(format!(
                    "thermal layer \"{}\": nodes must be 1..={MAX_NODES_PER_LAYER}, got {}",
                    layer.name, layer.nodes
                )));
            }
            let n = layer.nodes as f64;
            // The outer layer starts with a half cell: L = (n - 1/2) dx there, L = n dx elsewhere.
            let dx = if li == 0 {
                layer.thickness_m / (n - 0.5)
            } else {
                layer.thickness_m / n
            };
            for j in 0..layer.nodes {
                let surface_cell = li == 0 && j == 0;
                let thickness_m = if surface_cell { 0.5 * dx } else { dx };
                cells.push(Cell {
                    material: layer.material,
                    layer: li,
                    thickness_m,
                    d_out_m: if surface_cell { 0.0 } else { 0.5 * dx },
                    d_in_m: 0.5 * dx,
                    mass_kg_m2: mat.density_kg_m3 * thickness_m,
                });
            }
        }
        let inner = layers.len() - 1;
        let start = cells.iter().position(|c| c.layer == inner).unwrap_or(0);
        let structure = start..cells.len();
        let structure_mass_kg_m2 = cells[structure.clone()]
            .iter()
            .fold(0.0, |m, c| m + c.mass_kg_m2);
        Ok(Layup {
            materials,
            layers,
            cells,
            structure,
            structure_mass_kg_m2,
        })
    }

    /// Materials referenced by the cells.
    pub fn materials(&self) -> &[Material] {
        &self.materials
    }

    /// Layers, outermost first.
    pub fn layers(&self) -> &[LayerSpec] {
        &self.layers
    }

    /// Cells, outermost first.
    pub fn cells(&self) -> &[Cell] {
        &self.cells
    }

    /// Cell indices of layer `layer` (0 = outermost; the cells of a layer are contiguous, in
    /// the order of the layers); empty past the last layer.
    pub fn layer_cells(&self, layer: usize) -> Range<usize> {
        let start: usize = self.layers.iter().take(layer).map(|l| l.nodes).sum();
        let n = self.layers.get(layer).map_or(0, |l| l.nodes);
        start..start + n
    }

    /// Cell indices of the innermost layer: the load-bearing structure.
    pub fn structure(&self) -> Range<usize> {
        self.structure.clone()
    }

    /// Mass per unit area of the structure (kg/m^2): the cells of [`Layup::structure`] summed
    /// in order.
    pub fn structure_mass_kg_m2(&self) -> f64 {
        self.structure_mass_kg_m2
    }

    /// Number of nodes through the wall.
    pub fn node_count(&self) -> usize {
        self.cells.len()
    }

    /// Material of a cell of this layup (indices were validated in [`Layup::new`] and the
    /// fields are private, so the index is always in range).
    pub(crate) fn material_of(&self, cell: &Cell) -> &Material {
        &self.materials[cell.material]
    }

    /// Total thickness (m).
    pub fn thickness_m(&self) -> f64 {
        self.cells.iter().map(|c| c.thickness_m).sum()
    }

    /// Depth of the node of each cell below the outer face (m), written into `out`.
    pub fn node_depths_m(&self, out: &mut [f64]) {
        let mut face = 0.0;
        for (c, o) in self.cells.iter().zip(out.iter_mut()) {
            *o = face + c.d_out_m;
            face += c.thickness_m;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::material::PiecewiseLinear;
    use super::*;

    /// Round-off allowed on sums of a few cell thicknesses (m).
    const SUM_TOL_M: f64 = 1e-15;

    fn mat(name: &str, rho: f64) -> Material {
        let k = PiecewiseLinear::constant(1.0, "k").unwrap();
        let cp = PiecewiseLinear::constant(1000.0, "cp").unwrap();
        Material::homogenised(name, rho, 1.0, k, cp).unwrap()
    }

    fn layup() -> Layup {
        let layers = vec![
            LayerSpec {
                name: "a".into(),
                material: 0,
                thickness_m: 0.01,
                nodes: 4,
            },
            LayerSpec {
                name: "b".into(),
                material: 1,
                thickness_m: 0.05,
                nodes: 5,
            },
            LayerSpec {
                name: "c".into(),
                material: 0,
                thickness_m: 0.005,
                nodes: 2,
            },
        ];
        Layup::new(vec![mat("m0", 7000.0), mat("m1", 50.0)], layers).unwrap()
    }

    /// Cell thicknesses add up to each layer's thickness; the surface half cell has its node on
    /// the face (definition of the grid).
    #[test]
    fn analytic_grid_thicknesses() {
        let l = layup();
        assert_eq!(l.node_count(), 11);
        for (li, spec) in l.layers.iter().enumerate() {
            let sum: f64 = l
                .cells
                .iter()
                .filter(|c| c.layer == li)
                .map(|c| c.thickness_m)
                .sum();
            assert!((sum - spec.thickness_m).abs() < SUM_TOL_M);
        }
        assert_eq!(l.cells[0].d_out_m, 0.0);
        assert!((l.cells[0].thickness_m - 0.5 * l.cells[1].thickness_m).abs() < SUM_TOL_M);
        assert_eq!(l.structure, 9..11);
        // each layer's cells are one contiguous range, the structure the last
        let mut covered = 0;
        for li in 0..l.layers.len() {
            let r = l.layer_cells(li);
            assert_eq!(r.start, covered);
            assert!(l.cells[r.clone()].iter().all(|c| c.layer == li));
            covered = r.end;
        }
        assert_eq!(covered, l.node_count());
        assert_eq!(l.layer_cells(l.layers.len() - 1), l.structure);
        assert!(l.layer_cells(l.layers.len()).is_empty());
        let mut depth = [0.0; 11];
        l.node_depths_m(&mut depth);
        assert_eq!(depth[0], 0.0);
        // Node 1 sits one full outer-layer cell (0.01 / 3.5 m) below the surface.
        assert!((depth[1] - 0.01 / 3.5).abs() < SUM_TOL_M);
    }

    #[test]
    fn bad_layers_are_refused() {
        let bad = |t: f64, n: usize, m: usize| {
            Layup::new(
                vec![mat("m", 1.0)],
                vec![LayerSpec {
                    name: "x".into(),
                    material: m,
                    thickness_m: t,
                    nodes: n,
                }],
            )
        };
        assert!(bad(0.0, 3, 0).is_err());
        assert!(bad(0.01, 0, 0).is_err());
        assert!(bad(0.01, MAX_NODES_PER_LAYER + 1, 0).is_err());
        assert!(bad(0.01, 3, 1).is_err());
        assert!(Layup::new(vec![mat("m", 1.0)], vec![]).is_err());
    }
}
