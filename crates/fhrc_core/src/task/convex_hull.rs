//! Convex hull of a vertex set as outward triangles, for exact point-to-surface distances of convex
//! objects (thesis §3.2 assumes the object's geometric model is given).
//!
//! Incremental (beneath-beyond) construction: start from a tetrahedron of extreme vertices, then add
//! the other vertices farthest first, replacing the triangles a vertex sees by a fan from the vertex
//! to the horizon. Vertices within a tolerance of the current hull are dropped, which moves the
//! surface by at most that tolerance (1e-10 of the bounding-box diagonal).

use std::collections::HashSet;

use nalgebra::{Point3, Vector3};

use super::error::{TaskError, require_finite_components};

/// Most vertices accepted for a convex object (matches the ROS conversion's limit).
pub const MAX_HULL_VERTICES: usize = 10_000;

/// Relative tolerance (times the bounding-box diagonal) for "on the hull".
const RELATIVE_TOLERANCE: f64 = 1e-10;

/// A convex polyhedron as outward-oriented triangles.
#[derive(Debug, Clone, PartialEq)]
pub struct ConvexHull {
    triangles: Vec<Triangle>,
    tolerance: f64,
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Triangle {
    /// Indices into the vertex set, counter-clockwise seen from outside.
    corners: [usize; 3],
    /// The corner points.
    points: [Point3<f64>; 3],
    /// Outward unit normal.
    normal: Vector3<f64>,
    /// `normal . x = offset` on the triangle's plane.
    offset: f64,
}

/// The closest point of the hull's surface to a query point.
#[derive(Debug, Clone, Copy, PartialEq)]
struct SurfacePoint {
    distance: f64,
    point: Point3<f64>,
}

impl ConvexHull {
    /// Computes the hull of `points` (4 to [`MAX_HULL_VERTICES`], not all coplanar, all finite).
    ///
    /// # Complexity
    /// O(n h) for n vertices and h hull triangles (O(n^2) when every vertex is on the hull).
    pub fn from_points(points: &[Point3<f64>]) -> Result<Self, TaskError> {
        check_vertex_set(points)?;
        let tolerance = RELATIVE_TOLERANCE * bounding_diagonal(points);
        let seed = initial_tetrahedron(points, tolerance)?;
        let interior =
            Point3::from(seed.iter().map(|&i| points[i].coords).sum::<Vector3<f64>>() / 4.0);
        let mut builder = HullBuilder {
            points,
            interior,
            tolerance,
            triangles: seed_triangles(points, seed, &interior),
        };
        for index in farthest_first(points, &interior, &seed) {
            builder.add(index)?;
        }
        Ok(Self {
            triangles: builder.triangles,
            tolerance,
        })
    }

    /// Number of hull triangles (a coplanar facet counts once per triangle).
    pub fn triangle_count(&self) -> usize {
        self.triangles.len()
    }

    /// Unsigned distance from `p` to the hull's surface (exact: minimum over the triangles).
    ///
    /// # Complexity
    /// O(h).
    pub fn surface_distance(&self, p: &Point3<f64>) -> f64 {
        self.closest_surface_point(p).distance
    }

    /// Signed distance from `p` to the surface: negative inside, positive outside.
    pub fn signed_distance(&self, p: &Point3<f64>) -> f64 {
        let deepest = self.highest_plane(p).map_or(f64::INFINITY, |t| t.height(p));
        if deepest <= 0.0 {
            deepest
        } else {
            self.surface_distance(p)
        }
    }

    /// Outward unit normal of the surface nearest to `p` (the facet normal on or inside the hull, the
    /// direction from the closest surface point outside).
    pub fn outward_normal_at(&self, p: &Point3<f64>) -> Vector3<f64> {
        let closest = self.closest_surface_point(p);
        let outside = self
            .highest_plane(p)
            .is_some_and(|t| t.height(p) > self.tolerance);
        match (p - closest.point).try_normalize(self.tolerance) {
            Some(direction) if outside => direction,
            _ => self.highest_plane(p).map_or_else(Vector3::z, |t| t.normal),
        }
    }

    fn highest_plane(&self, p: &Point3<f64>) -> Option<&Triangle> {
        self.triangles
            .iter()
            .max_by(|a, b| a.height(p).total_cmp(&b.height(p)))
    }

    fn closest_surface_point(&self, p: &Point3<f64>) -> SurfacePoint {
        let candidates = self.triangles.iter().map(|t| {
            let point = t.closest_point(p, self.tolerance);
            SurfacePoint {
                distance: (p - point).norm(),
                point,
            }
        });
        let none = SurfacePoint {
            distance: f64::INFINITY,
            point: *p,
        };
        candidates.fold(
            none,
            |best, c| if c.distance < best.distance { c } else { best },
        )
    }
}

impl Triangle {
    fn new(points: &[Point3<f64>], corners: [usize; 3]) -> Self {
        let [a, b, c] = corners.map(|i| points[i]);
        let normal = (b - a)
            .cross(&(c - a))
            .try_normalize(0.0)
            .unwrap_or_else(Vector3::z);
        Self {
            corners,
            points: [a, b, c],
            normal,
            offset: normal.dot(&a.coords),
        }
    }

    fn height(&self, p: &Point3<f64>) -> f64 {
        self.normal.dot(&p.coords) - self.offset
    }

    fn edges(&self) -> [(usize, usize); 3] {
        let [a, b, c] = self.corners;
        [(a, b), (b, c), (c, a)]
    }

    /// Closest point of the triangle to `p`.
    fn closest_point(&self, p: &Point3<f64>, tolerance: f64) -> Point3<f64> {
        let projected = p - self.height(p) * self.normal;
        if self.contains_projection(&projected, tolerance) {
            return projected;
        }
        let [a, b, c] = self.points;
        let on_edges = [
            closest_on_segment(p, &a, &b),
            closest_on_segment(p, &b, &c),
            closest_on_segment(p, &c, &a),
        ];
        let distance = |q: &Point3<f64>| (p - q).norm_squared();
        on_edges
            .into_iter()
            .min_by(|x, y| distance(x).total_cmp(&distance(y)))
            .unwrap_or(projected)
    }

    fn contains_projection(&self, q: &Point3<f64>, tolerance: f64) -> bool {
        let [a, b, c] = self.points;
        [(a, b), (b, c), (c, a)].iter().all(|(from, to)| {
            let edge = to - from;
            self.normal.dot(&edge.cross(&(q - from))) >= -tolerance * edge.norm()
        })
    }
}

/// The hull under construction.
struct HullBuilder<'a> {
    points: &'a [Point3<f64>],
    /// A point strictly inside every hull built from the seed tetrahedron.
    interior: Point3<f64>,
    tolerance: f64,
    triangles: Vec<Triangle>,
}

impl HullBuilder<'_> {
    /// Adds vertex `index`: drops it if it is inside, else replaces the triangles it sees by a fan.
    fn add(&mut self, index: usize) -> Result<(), TaskError> {
        let p = self.points[index];
        let (visible, kept): (Vec<Triangle>, Vec<Triangle>) = self
            .triangles
            .iter()
            .partition(|t| t.height(&p) > self.tolerance);
        if visible.is_empty() {
            return Ok(());
        }
        let horizon = horizon_edges(&visible)?;
        let fan: Vec<Triangle> = horizon
            .iter()
            .map(|&(u, v)| Triangle::new(self.points, [u, v, index]))
            .collect();
        if fan.iter().any(|t| t.height(&self.interior) >= 0.0) {
            return Err(degenerate());
        }
        self.triangles = kept;
        self.triangles.extend(fan);
        Ok(())
    }
}

/// The boundary of the visible region: directed edges of visible triangles whose reverse is not one.
/// It must be one closed loop; anything else means rounding broke the topology.
fn horizon_edges(visible: &[Triangle]) -> Result<Vec<(usize, usize)>, TaskError> {
    let inner: HashSet<(usize, usize)> = visible.iter().flat_map(Triangle::edges).collect();
    let horizon: Vec<(usize, usize)> = visible
        .iter()
        .flat_map(Triangle::edges)
        .filter(|&(u, v)| !inner.contains(&(v, u)))
        .collect();
    let starts: HashSet<usize> = horizon.iter().map(|e| e.0).collect();
    let ends: HashSet<usize> = horizon.iter().map(|e| e.1).collect();
    if horizon.len() < 3 || starts.len() != horizon.len() || starts != ends {
        return Err(degenerate());
    }
    Ok(horizon)
}

fn degenerate() -> TaskError {
    bad_vertices(
        "the vertex set is numerically degenerate (nearly coincident or coplanar vertices)",
    )
}

/// Four vertices spanning the largest simplex found greedily: min-x vertex, the farthest from it,
/// the farthest from their line, the farthest from their plane.
fn initial_tetrahedron(points: &[Point3<f64>], tolerance: f64) -> Result<[usize; 4], TaskError> {
    let argmax = |score: &dyn Fn(&Point3<f64>) -> f64| {
        let scored = points.iter().enumerate().map(|(i, p)| (i, score(p)));
        scored.fold(
            (0, f64::NEG_INFINITY),
            |best, c| if c.1 > best.1 { c } else { best },
        )
    };
    let (a, _) = argmax(&|p| -p.x);
    let (b, spread) = argmax(&|p| (p - points[a]).norm());
    let axis = (points[b] - points[a]) / spread.max(f64::MIN_POSITIVE);
    let (c, off_line) = argmax(&|p| (p - points[a]).cross(&axis).norm());
    let normal = (points[b] - points[a])
        .cross(&(points[c] - points[a]))
        .try_normalize(0.0)
        .unwrap_or_else(Vector3::z);
    let (d, off_plane) = argmax(&|p| normal.dot(&(p - points[a])).abs());
    if spread <= tolerance || off_line <= tolerance || off_plane <= tolerance {
        return Err(bad_vertices(
            "the vertices are coplanar: a convex object needs volume",
        ));
    }
    Ok([a, b, c, d])
}

/// The tetrahedron's four triangles, each wound so that `interior` is below it.
fn seed_triangles(
    points: &[Point3<f64>],
    [a, b, c, d]: [usize; 4],
    interior: &Point3<f64>,
) -> Vec<Triangle> {
    [[a, b, c], [a, d, b], [b, d, c], [c, d, a]]
        .into_iter()
        .map(|corners| {
            let triangle = Triangle::new(points, corners);
            if triangle.height(interior) > 0.0 {
                Triangle::new(points, [corners[0], corners[2], corners[1]])
            } else {
                triangle
            }
        })
        .collect()
}

/// The vertices other than the seed, farthest from `interior` first (so later ones tend to be inside).
fn farthest_first(points: &[Point3<f64>], interior: &Point3<f64>, seed: &[usize; 4]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..points.len()).filter(|i| !seed.contains(i)).collect();
    let distance = |i: usize| (points[i] - interior).norm_squared();
    order.sort_by(|&x, &y| distance(y).total_cmp(&distance(x)));
    order
}

fn check_vertex_set(points: &[Point3<f64>]) -> Result<(), TaskError> {
    if points.len() < 4 {
        return Err(bad_vertices("a convex object needs at least 4 vertices"));
    }
    if points.len() > MAX_HULL_VERTICES {
        return Err(bad_vertices(&format!(
            "at most {MAX_HULL_VERTICES} vertices are accepted"
        )));
    }
    match points.iter().position(|p| !p.iter().all(|v| v.is_finite())) {
        Some(i) => {
            let components = points[i].iter().copied();
            require_finite_components(&format!("vertices[{i}]"), ["x", "y", "z"], components)
        }
        None => Ok(()),
    }
}

fn bad_vertices(reason: &str) -> TaskError {
    TaskError::BadObject {
        field: "vertices".to_owned(),
        reason: reason.to_owned(),
    }
}

fn bounding_diagonal(points: &[Point3<f64>]) -> f64 {
    let (lo, hi) = bounding_box(points);
    (hi - lo).norm()
}

/// Lower and upper corners of the axis-aligned bounding box of `points` (the origin when empty).
pub(crate) fn bounding_box(points: &[Point3<f64>]) -> (Point3<f64>, Point3<f64>) {
    let first = points.first().copied().unwrap_or_else(Point3::origin);
    points
        .iter()
        .fold((first, first), |(lo, hi), p| (lo.inf(p), hi.sup(p)))
}

fn closest_on_segment(p: &Point3<f64>, a: &Point3<f64>, b: &Point3<f64>) -> Point3<f64> {
    let edge = b - a;
    let length_squared = edge.norm_squared();
    if length_squared == 0.0 {
        return *a;
    }
    let t = ((p - a).dot(&edge) / length_squared).clamp(0.0, 1.0);
    a + t * edge
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_cube() -> Vec<Point3<f64>> {
        let mut corners: Vec<Point3<f64>> = (0..8)
            .map(|i| {
                Point3::new(
                    f64::from(i & 1) - 0.5,
                    f64::from((i >> 1) & 1) - 0.5,
                    f64::from((i >> 2) & 1) - 0.5,
                )
            })
            .collect();
        corners.push(Point3::new(0.0, 0.0, 0.5)); // coplanar with the top facet
        corners.push(Point3::origin()); // interior
        corners
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-12
    }

    #[test]
    fn cube_has_twelve_triangles() {
        assert_eq!(
            ConvexHull::from_points(&unit_cube())
                .unwrap()
                .triangle_count(),
            12
        );
    }

    #[test]
    fn inside_distance_is_to_nearest_facet() {
        let hull = ConvexHull::from_points(&unit_cube()).unwrap();
        let p = Point3::new(0.1, 0.2, 0.4);
        assert!(close(hull.surface_distance(&p), 0.1));
        assert!(close(hull.signed_distance(&p), -0.1));
    }

    #[test]
    fn outside_distance_to_a_corner_is_euclidean() {
        let hull = ConvexHull::from_points(&unit_cube()).unwrap();
        let p = Point3::new(1.5, 1.5, 1.5);
        assert!(close(hull.surface_distance(&p), 3.0_f64.sqrt()));
        assert!((hull.outward_normal_at(&p) - Vector3::repeat(1.0).normalize()).norm() < 1e-12);
    }

    #[test]
    fn normal_on_top_facet_is_up() {
        let hull = ConvexHull::from_points(&unit_cube()).unwrap();
        assert!(
            (hull.outward_normal_at(&Point3::new(0.2, -0.1, 0.5)) - Vector3::z()).norm() < 1e-12
        );
    }

    #[test]
    fn tetrahedron_distance_outside_an_edge() {
        let tetra = [
            Point3::origin(),
            Point3::new(1.0, 0.0, 0.0),
            Point3::new(0.0, 1.0, 0.0),
            Point3::new(0.0, 0.0, 1.0),
        ];
        let hull = ConvexHull::from_points(&tetra).unwrap();
        assert_eq!(hull.triangle_count(), 4);
        assert!(close(
            hull.surface_distance(&Point3::new(0.5, -1.0, -1.0)),
            2.0_f64.sqrt()
        ));
    }

    #[test]
    fn sphere_points_all_lie_on_the_hull() {
        // A Fibonacci sphere: every vertex is extreme, the worst case for the construction.
        let n = 2000;
        let golden = std::f64::consts::PI * (3.0 - 5.0_f64.sqrt());
        let points: Vec<Point3<f64>> = (0..n)
            .map(|i| {
                let z = 1.0 - 2.0 * (f64::from(i) + 0.5) / f64::from(n);
                let (sin, cos) = (golden * f64::from(i)).sin_cos();
                let r = (1.0 - z * z).sqrt();
                Point3::new(r * cos, r * sin, z)
            })
            .collect();
        let hull = ConvexHull::from_points(&points).unwrap();
        assert_eq!(hull.triangle_count(), 2 * points.len() - 4);
        assert!(points.iter().all(|p| hull.surface_distance(p) < 1e-9));
        assert!(hull.signed_distance(&Point3::origin()) < -0.99);
    }

    #[test]
    fn coplanar_vertices_are_rejected() {
        let square = [
            Point3::origin(),
            Point3::new(1.0, 0.0, 0.0),
            Point3::new(0.0, 1.0, 0.0),
            Point3::new(1.0, 1.0, 0.0),
        ];
        assert_eq!(
            ConvexHull::from_points(&square).unwrap_err().field(),
            "vertices"
        );
    }

    #[test]
    fn coincident_vertices_are_rejected() {
        assert_eq!(
            ConvexHull::from_points(&[Point3::new(1.0, 2.0, 3.0); 5])
                .unwrap_err()
                .field(),
            "vertices"
        );
    }

    #[test]
    fn non_finite_vertex_is_named() {
        let mut points = unit_cube();
        points[3].y = f64::NAN;
        assert_eq!(
            ConvexHull::from_points(&points).unwrap_err().field(),
            "vertices[3].y"
        );
    }
}
