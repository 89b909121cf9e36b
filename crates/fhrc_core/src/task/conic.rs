//! Operation force models: the idealized model (thesis §4.1.1) and the conic model with its
//! circumscribed `nF`-edged pyramid of primitive forces (thesis §4.1.2, Fig. 4.3; ARCHITECTURE §4).

use std::f64::consts::PI;

use nalgebra::Vector6;
use serde::{Deserialize, Serialize};

use super::operation::{MIN_PRIMITIVES, OperationModel};

/// The primitive forces of the conic model (thesis §4.1.2, Fig. 4.3): the `nF` edges of the pyramid
/// circumscribed about the elliptic force cone, as wrenches `[fx, fy, fz, tx, ty, tz]` in the tool
/// frame.
///
/// The cone has its axis along tool +z with axis force `fz` and, at height `fz`, an ellipse with
/// semi-axes `fx` (tool x) and `fy` (tool y). The pyramid is the affine image of the regular
/// `nF`-gon circumscribed about the unit circle: edge k points to
/// `(fx r cos phi_k, fy r sin phi_k, fz)` with `phi_k = pi/nF + 2 pi k/nF` and `r = 1/cos(pi/nF)`,
/// so each facet touches the cone along the ray through `phi = 2 pi (k+1)/nF`, and `nF = 4` gives
/// exactly `(+-fx, +-fy, fz)`. Every edge carries the axis torque `tz`. Any force of the cone is a
/// non-negative combination of the edges, so checking stability for the edges suffices (§4.1.2).
///
/// Edges are ordered counter-clockwise about +z. Expects a validated model; `nF < 3` is treated as 3.
///
/// # Complexity
/// O(nF).
pub fn primitive_wrenches(model: &OperationModel) -> Vec<Vector6<f64>> {
    let n = model.n_primitives.max(MIN_PRIMITIVES);
    let half_step = PI / n as f64;
    let radius = 1.0 / half_step.cos();
    (0..n)
        .map(|k| {
            let phi = half_step + 2.0 * half_step * k as f64;
            let (sin, cos) = phi.sin_cos();
            Vector6::new(
                model.fx * radius * cos,
                model.fy * radius * sin,
                model.fz,
                0.0,
                0.0,
                model.tz,
            )
        })
        .collect()
}

/// The single wrench of the idealized operation model (thesis §4.1.1): `[0, 0, fz, 0, 0, tz]` in the
/// tool frame, the force along and the torque about the operation axis.
pub fn idealized_wrench(model: &OperationModel) -> Vector6<f64> {
    Vector6::new(0.0, 0.0, model.fz, 0.0, 0.0, model.tz)
}

/// Which operation model turns an [`OperationModel`] into the wrenches a stability check must
/// resist (thesis §4.1; §4.4.2 compares both).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ForceModel {
    /// One wrench along/about the axis (thesis §4.1.1).
    Idealized,
    /// The `nF` pyramid edges (thesis §4.1.2); the thesis' choice for its experiments (§4.4.2).
    #[default]
    Conic,
}

impl ForceModel {
    /// The wrenches of `model` under this force model, in the tool frame.
    pub fn expand(&self, model: &OperationModel) -> Vec<Vector6<f64>> {
        match self {
            Self::Idealized => vec![idealized_wrench(model)],
            Self::Conic => primitive_wrenches(model),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn four_edges_are_plus_minus_fx_fy() {
        let edges = primitive_wrenches(&OperationModel::new(45.0, 4.0, 6.0));
        let expected = [(4.0, 6.0), (-4.0, 6.0), (-4.0, -6.0), (4.0, -6.0)];
        assert_eq!(edges.len(), 4);
        for (edge, (fx, fy)) in edges.iter().zip(expected) {
            assert!(
                (edge - Vector6::new(fx, fy, 45.0, 0.0, 0.0, 0.0)).norm() < 1e-12,
                "{edge}"
            );
        }
    }

    #[test]
    fn every_edge_carries_the_axis_torque() {
        let model = OperationModel {
            tz: 0.3,
            n_primitives: 6,
            ..OperationModel::new(19.0, 6.0, 6.0)
        };
        assert!(
            primitive_wrenches(&model)
                .iter()
                .all(|w| w[5] == 0.3 && w[3] == 0.0 && w[4] == 0.0)
        );
    }

    #[test]
    fn idealized_wrench_is_axis_force_and_torque() {
        let model = OperationModel {
            tz: 0.2,
            ..OperationModel::new(19.0, 6.0, 6.0)
        };
        assert_eq!(
            idealized_wrench(&model),
            Vector6::new(0.0, 0.0, 19.0, 0.0, 0.0, 0.2)
        );
    }

    #[test]
    fn force_model_expands_to_one_or_nf_wrenches() {
        let model = OperationModel {
            n_primitives: 8,
            ..OperationModel::new(16.0, 2.0, 2.0)
        };
        assert_eq!(ForceModel::Idealized.expand(&model).len(), 1);
        assert_eq!(ForceModel::Conic.expand(&model).len(), 8);
    }

    #[test]
    fn force_model_serde_is_snake_case() {
        assert_eq!(
            serde_norway::from_str::<ForceModel>("idealized").unwrap(),
            ForceModel::Idealized
        );
    }
}
