//! The static environment: named boxes in `base` with named surfaces for contact planning
//! (thesis chapter 6: a flat table, an L-shaped and a T-shaped structure in front of the robot).
//!
//! Loaded from `config/environments/*.yaml`; unknown keys are errors.

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector2, Vector3};
use serde::{Deserialize, Serialize};

use super::error::{CollisionError, require_finite};
use super::geometry::{ParryShape, Primitive};

/// A pose in YAML: translation `[x, y, z]` (m) and rotation quaternion `[x, y, z, w]`.
///
/// Both default to the identity. The quaternion is normalised on use; a zero or non-finite one is
/// an error.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Placement {
    /// Translation, m.
    pub translation: [f64; 3],
    /// Rotation as a quaternion `[x, y, z, w]`.
    pub rotation: [f64; 4],
}

impl Default for Placement {
    fn default() -> Self {
        Self {
            translation: [0.0; 3],
            rotation: [0.0, 0.0, 0.0, 1.0],
        }
    }
}

impl Placement {
    /// The isometry, after checking that every number is finite and the quaternion non-zero.
    pub fn isometry(&self, field: &str) -> Result<Isometry3<f64>, CollisionError> {
        let values = self.translation.iter().chain(&self.rotation);
        for (index, value) in values.enumerate() {
            let name = if index < 3 { "translation" } else { "rotation" };
            require_finite(|| format!("{field}.{name}"), *value)?;
        }
        let [x, y, z, w] = self.rotation;
        let quaternion = nalgebra::Quaternion::new(w, x, y, z);
        if quaternion.norm() < 1e-9 {
            return Err(CollisionError::NonFinite {
                field: format!("{field}.rotation"),
                value: quaternion.norm(),
            });
        }
        let [tx, ty, tz] = self.translation;
        Ok(Isometry3::from_parts(
            Translation3::new(tx, ty, tz),
            UnitQuaternion::from_quaternion(quaternion),
        ))
    }
}

/// A face of a box, named by its outward normal in the box frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Face {
    /// The face whose outward normal is +x.
    #[serde(rename = "+x")]
    PosX,
    /// The face whose outward normal is -x.
    #[serde(rename = "-x")]
    NegX,
    /// The face whose outward normal is +y.
    #[serde(rename = "+y")]
    PosY,
    /// The face whose outward normal is -y.
    #[serde(rename = "-y")]
    NegY,
    /// The face whose outward normal is +z (a table top).
    #[serde(rename = "+z")]
    PosZ,
    /// The face whose outward normal is -z.
    #[serde(rename = "-z")]
    NegZ,
}

impl Face {
    /// `(normal axis, sign, in-plane axis u, in-plane axis v)`, with `u x v = sign * normal axis`
    /// so that the surface frame `(u, v, n)` is right-handed.
    fn axes(self) -> (usize, f64, usize, usize) {
        match self {
            Self::PosX => (0, 1.0, 1, 2),
            Self::NegX => (0, -1.0, 2, 1),
            Self::PosY => (1, 1.0, 2, 0),
            Self::NegY => (1, -1.0, 0, 2),
            Self::PosZ => (2, 1.0, 0, 1),
            Self::NegZ => (2, -1.0, 1, 0),
        }
    }
}

/// A named surface: one face of a box, available for environmental contacts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Surface {
    /// Unique name within the environment, e.g. `table_top`.
    pub name: String,
    /// Which face of the box.
    pub face: Face,
}

/// A surface placed in `base`: a rectangle with its frame at the face centre, +z the outward
/// normal, and half extents along the frame's x and y.
#[derive(Debug, Clone, PartialEq)]
pub struct SurfacePatch {
    /// The surface's name.
    pub name: String,
    /// The box it belongs to.
    pub box_name: String,
    /// Frame at the face centre in `base`: +z is the outward normal.
    pub pose: Isometry3<f64>,
    /// Half extents of the rectangle along the frame's x and y, m.
    pub half_extents: Vector2<f64>,
}

/// A box of the environment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnvironmentBox {
    /// Unique name within the environment, e.g. `table`.
    pub name: String,
    /// Pose of the box centre in `base`.
    #[serde(default)]
    pub pose: Placement,
    /// Edge lengths along the box's x, y, z, m.
    pub size: Vector3<f64>,
    /// The faces available for contacts (may be empty).
    #[serde(default)]
    pub surfaces: Vec<Surface>,
}

/// A static environment: named boxes in `base`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Environment {
    /// The environment's name, e.g. `flat_table`.
    pub name: String,
    /// What it is, for people.
    #[serde(default)]
    pub description: String,
    /// The boxes.
    pub boxes: Vec<EnvironmentBox>,
}

impl EnvironmentBox {
    /// The box pose in `base` (checked).
    pub fn isometry(&self, field: &str) -> Result<Isometry3<f64>, CollisionError> {
        self.pose.isometry(&format!("{field}.pose"))
    }

    /// The patch of `face` in `base`: frame at the face centre, +z outward.
    pub fn patch(&self, surface: &Surface) -> Result<SurfacePatch, CollisionError> {
        let (n, sign, u, v) = surface.face.axes();
        let box_pose = self.isometry(&self.name)?;
        let half = self.size / 2.0;
        let mut offset = Vector3::zeros();
        offset[n] = sign * half[n];
        let axis = |i: usize| Vector3::ith_axis(i).into_inner();
        let rotation =
            nalgebra::Rotation3::from_basis_unchecked(&[axis(u), axis(v), axis(n) * sign]);
        let local = Isometry3::from_parts(
            Translation3::from(offset),
            UnitQuaternion::from_rotation_matrix(&rotation),
        );
        Ok(SurfacePatch {
            name: surface.name.clone(),
            box_name: self.name.clone(),
            pose: box_pose * local,
            half_extents: Vector2::new(half[u], half[v]),
        })
    }
}

impl Environment {
    /// Parses and validates an environment from YAML text (unknown keys are errors).
    pub fn from_yaml_str(text: &str) -> Result<Self, CollisionError> {
        let environment: Self =
            serde_norway::from_str(text).map_err(|e| CollisionError::from_yaml(&e))?;
        environment.validate()?;
        Ok(environment)
    }

    /// The environment as YAML text.
    pub fn to_yaml_string(&self) -> String {
        serde_norway::to_string(self).expect("an environment always serialises")
    }

    /// Checks poses, sizes and the uniqueness of box and surface names.
    pub fn validate(&self) -> Result<(), CollisionError> {
        self.placed_boxes().map(|_| ())?;
        let mut names = std::collections::HashSet::new();
        for (index, b) in self.boxes.iter().enumerate() {
            if !names.insert(("box", b.name.as_str())) {
                return Err(duplicate(format!("boxes[{index}].name"), &b.name));
            }
            for (s_index, s) in b.surfaces.iter().enumerate() {
                if !names.insert(("surface", s.name.as_str())) {
                    let field = format!("boxes[{index}].surfaces[{s_index}].name");
                    return Err(duplicate(field, &s.name));
                }
            }
        }
        Ok(())
    }

    /// Every named surface placed in `base`, in file order.
    pub fn surfaces(&self) -> Result<Vec<SurfacePatch>, CollisionError> {
        let patches = self
            .boxes
            .iter()
            .flat_map(|b| b.surfaces.iter().map(|s| b.patch(s)));
        patches.collect()
    }

    /// The surface named `name`, if any.
    pub fn surface(&self, name: &str) -> Result<Option<SurfacePatch>, CollisionError> {
        let found = self
            .boxes
            .iter()
            .find_map(|b| b.surfaces.iter().find(|s| s.name == name).map(|s| (b, s)));
        found.map(|(b, s)| b.patch(s)).transpose()
    }

    /// The boxes as parry shapes placed in `base`, checked.
    pub(crate) fn placed_boxes(&self) -> Result<Vec<(String, ParryShape)>, CollisionError> {
        let placed = self.boxes.iter().enumerate().map(|(index, b)| {
            let field = format!("boxes[{index}]");
            let pose = b.isometry(&field)?;
            let shape = Primitive::Box { size: b.size }.to_parry(&field, &pose)?;
            Ok((b.name.clone(), shape))
        });
        placed.collect()
    }
}

fn duplicate(field: String, name: &str) -> CollisionError {
    CollisionError::DuplicateName {
        field,
        name: name.to_owned(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TABLE: &str = "
name: t
boxes:
  - name: table
    pose: {translation: [0.8, 0.0, -0.225]}
    size: [0.6, 1.2, 0.05]
    surfaces: [{name: table_top, face: '+z'}]
";

    #[test]
    fn table_top_patch_is_at_the_top_face_facing_up() {
        let environment = Environment::from_yaml_str(TABLE).unwrap();
        let top = environment.surface("table_top").unwrap().unwrap();
        assert!((top.pose.translation.z + 0.2).abs() < 1e-12);
        let normal = top.pose.rotation * Vector3::z();
        assert!((normal - Vector3::z()).norm() < 1e-12);
        assert!((top.half_extents - Vector2::new(0.3, 0.6)).norm() < 1e-12);
    }

    #[test]
    fn every_face_frame_is_right_handed_with_outward_normal() {
        let faces = [
            Face::PosX,
            Face::NegX,
            Face::PosY,
            Face::NegY,
            Face::PosZ,
            Face::NegZ,
        ];
        let b = EnvironmentBox {
            name: "b".into(),
            pose: Placement::default(),
            size: Vector3::new(1.0, 2.0, 3.0),
            surfaces: vec![],
        };
        for face in faces {
            let patch = b
                .patch(&Surface {
                    name: "s".into(),
                    face,
                })
                .unwrap();
            let normal = patch.pose.rotation * Vector3::z();
            let centre = patch.pose.translation.vector;
            assert!(normal.dot(&centre) > 0.0, "{face:?} normal points inward");
            assert!(
                (patch
                    .pose
                    .rotation
                    .to_rotation_matrix()
                    .matrix()
                    .determinant()
                    - 1.0)
                    .abs()
                    < 1e-12
            );
        }
    }

    #[test]
    fn unknown_key_is_an_error() {
        let text = TABLE.replace("size:", "sise:");
        assert!(matches!(
            Environment::from_yaml_str(&text),
            Err(CollisionError::Parse { .. })
        ));
    }

    #[test]
    fn duplicate_surface_name_is_an_error() {
        let text = TABLE.replace(
            "[{name: table_top, face: '+z'}]",
            "[{name: a, face: '+z'}, {name: a, face: '-z'}]",
        );
        assert!(matches!(
            Environment::from_yaml_str(&text),
            Err(CollisionError::DuplicateName { .. })
        ));
    }

    #[test]
    fn zero_quaternion_is_an_error() {
        let text = TABLE.replace("translation: [0.8, 0.0, -0.225]", "rotation: [0, 0, 0, 0]");
        assert!(matches!(
            Environment::from_yaml_str(&text),
            Err(CollisionError::NonFinite { .. })
        ));
    }
}
