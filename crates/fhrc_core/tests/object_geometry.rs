//! Property tests of the object geometry used to check that operations lie on the surface
//! (thesis §3.2: the object's geometric model is given).

use fhrc_core::task::{ConvexHull, ObjectShape};
use nalgebra::{Point3, Vector3};
use proptest::prelude::*;

fn point_strategy(extent: f64) -> impl Strategy<Value = Point3<f64>> {
    prop::array::uniform3(-extent..extent).prop_map(Point3::from)
}

fn box_corners(size: &Vector3<f64>) -> Vec<Point3<f64>> {
    (0..8)
        .map(|i| {
            let sign = |bit: i32| if i & bit == 0 { -0.5 } else { 0.5 };
            Point3::new(sign(1) * size.x, sign(2) * size.y, sign(4) * size.z)
        })
        .collect()
}

proptest! {
    #[test]
    fn convex_hull_of_box_corners_has_the_box_distance(
        size in prop::array::uniform3(0.01..2.0f64), p in point_strategy(2.0),
    ) {
        let size = Vector3::from(size);
        let analytic = ObjectShape::Box { size }.surface_distance(&p);
        let hull = ConvexHull::from_points(&box_corners(&size)).unwrap();
        prop_assert!((hull.surface_distance(&p) - analytic).abs() < 1e-9, "{} vs {analytic}", hull.surface_distance(&p));
    }

    #[test]
    fn convex_hull_contains_every_vertex_and_touches_the_extreme_ones(
        points in prop::collection::vec(point_strategy(1.0), 4..200),
    ) {
        let Ok(hull) = ConvexHull::from_points(&points) else { return Ok(()) };
        for p in &points {
            prop_assert!(hull.signed_distance(p) <= 1e-9, "vertex outside its hull");
        }
        for axis in 0..3 {
            let extreme = points.iter().max_by(|a, b| a[axis].total_cmp(&b[axis])).unwrap();
            prop_assert!(hull.surface_distance(extreme) < 1e-9, "extreme vertex not on the surface");
        }
    }

    #[test]
    fn outward_normal_moves_a_surface_point_outside(
        radius in 0.05..1.0f64, height in 0.005..0.5f64, angle in 0.0..std::f64::consts::TAU, r in 0.0..1.0f64,
    ) {
        let disc = ObjectShape::Cylinder { radius, height };
        let on_top = Point3::new(r * radius * angle.cos(), r * radius * angle.sin(), height / 2.0);
        prop_assert!(disc.surface_distance(&on_top) < 1e-12);
        let outside = on_top + 0.01 * disc.outward_normal_at(&on_top);
        prop_assert!((disc.surface_distance(&outside) - 0.01).abs() < 1e-9);
    }
}
