//! Convex hull of a vertex set as outward facet planes with their polygons, for exact point-to-surface
//! distances of convex objects (thesis §3.2 assumes the object's geometric model is given).

use nalgebra::{Point2, Point3, Vector3};

use super::error::{TaskError, require_finite};

/// Most vertices accepted for a convex object (bounds the cost of [`ConvexHull::from_points`]).
pub const MAX_HULL_VERTICES: usize = 256;

/// Relative tolerance (times the bounding-box diagonal) for coplanarity.
const RELATIVE_TOLERANCE: f64 = 1e-9;

/// A convex polyhedron given by its facets: outward unit normal, plane offset and facet polygon.
#[derive(Debug, Clone, PartialEq)]
pub struct ConvexHull {
    faces: Vec<HullFace>,
    tolerance: f64,
}

#[derive(Debug, Clone, PartialEq)]
struct HullFace {
    /// Outward unit normal.
    normal: Vector3<f64>,
    /// `normal . x = offset` on the facet plane.
    offset: f64,
    /// Facet vertices, counter-clockwise seen from outside.
    polygon: Vec<Point3<f64>>,
}

/// The closest point of the hull's surface to a query point.
#[derive(Debug, Clone, Copy, PartialEq)]
struct SurfacePoint {
    distance: f64,
    point: Point3<f64>,
    face: usize,
}

impl ConvexHull {
    /// Computes the hull of `points` (at least 4, not all coplanar, all finite).
    ///
    /// # Complexity
    /// O(n^3) candidate planes through vertex triples; each is tested against the vertices until one
    /// lies on either side (a few tests for most triples, n for facets), so O(n^4) in the worst case
    /// and far less in practice; n is capped at [`MAX_HULL_VERTICES`].
    pub fn from_points(points: &[Point3<f64>]) -> Result<Self, TaskError> {
        check_vertex_set(points)?;
        let scale = bounding_diagonal(points);
        if scale <= 0.0 {
            return Err(bad_vertices("all vertices coincide"));
        }
        let tolerance = RELATIVE_TOLERANCE * scale;
        let planes = facet_planes(points, tolerance);
        if planes.len() < 4 {
            return Err(bad_vertices(
                "the vertices are coplanar: a convex object needs volume",
            ));
        }
        let faces = planes
            .into_iter()
            .map(|(n, d)| face_with_polygon(points, n, d, tolerance))
            .collect();
        Ok(Self { faces, tolerance })
    }

    /// Number of facets.
    pub fn face_count(&self) -> usize {
        self.faces.len()
    }

    /// Unsigned distance from `p` to the hull's surface (exact: minimum over facet polygons).
    pub fn surface_distance(&self, p: &Point3<f64>) -> f64 {
        self.closest_surface_point(p).distance
    }

    /// Signed distance from `p` to the surface: negative inside, positive outside.
    pub fn signed_distance(&self, p: &Point3<f64>) -> f64 {
        let deepest = self
            .faces
            .iter()
            .map(|f| f.height(p))
            .fold(f64::NEG_INFINITY, f64::max);
        if deepest <= 0.0 {
            deepest
        } else {
            self.surface_distance(p)
        }
    }

    /// Outward unit normal of the surface nearest to `p` (the facet normal on or inside, the direction
    /// from the closest surface point outside).
    pub fn outward_normal_at(&self, p: &Point3<f64>) -> Vector3<f64> {
        let closest = self.closest_surface_point(p);
        let offset = p - closest.point;
        let outside = self.faces.iter().any(|f| f.height(p) > self.tolerance);
        if outside && offset.norm() > self.tolerance {
            offset.normalize()
        } else {
            self.nearest_plane_normal(p)
        }
    }

    fn nearest_plane_normal(&self, p: &Point3<f64>) -> Vector3<f64> {
        let highest = self
            .faces
            .iter()
            .max_by(|a, b| a.height(p).total_cmp(&b.height(p)));
        highest.map_or_else(Vector3::z, |face| face.normal)
    }

    fn closest_surface_point(&self, p: &Point3<f64>) -> SurfacePoint {
        let candidates = self.faces.iter().enumerate().map(|(face, f)| {
            let point = f.closest_point(p, self.tolerance);
            SurfacePoint {
                distance: (p - point).norm(),
                point,
                face,
            }
        });
        let fallback = SurfacePoint {
            distance: f64::INFINITY,
            point: *p,
            face: 0,
        };
        candidates.fold(
            fallback,
            |best, c| if c.distance < best.distance { c } else { best },
        )
    }
}

impl HullFace {
    fn height(&self, p: &Point3<f64>) -> f64 {
        self.normal.dot(&p.coords) - self.offset
    }

    /// Closest point of the facet polygon to `p`.
    fn closest_point(&self, p: &Point3<f64>, tolerance: f64) -> Point3<f64> {
        let projected = p - self.height(p) * self.normal;
        if self.polygon_contains(&projected, tolerance) {
            return projected;
        }
        let edges = self.polygon.iter().zip(self.polygon.iter().cycle().skip(1));
        let closest = edges.map(|(a, b)| closest_on_segment(p, a, b));
        closest
            .min_by(|x, y| (p - x).norm_squared().total_cmp(&(p - y).norm_squared()))
            .unwrap_or(projected)
    }

    fn polygon_contains(&self, q: &Point3<f64>, tolerance: f64) -> bool {
        let edges = self.polygon.iter().zip(self.polygon.iter().cycle().skip(1));
        let mut edges = edges.peekable();
        edges.peek().is_some()
            && edges.all(|(a, b)| {
                let edge = b - a;
                self.normal.dot(&edge.cross(&(q - a))) >= -tolerance * edge.norm()
            })
    }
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
    for (i, p) in points.iter().enumerate() {
        for (axis, value) in ["x", "y", "z"].into_iter().zip(p.iter()) {
            require_finite(&format!("vertices[{i}].{axis}"), *value)?;
        }
    }
    Ok(())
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

/// Lower and upper corners of the axis-aligned bounding box of `points` (non-empty).
pub(crate) fn bounding_box(points: &[Point3<f64>]) -> (Point3<f64>, Point3<f64>) {
    let first = points.first().copied().unwrap_or_else(Point3::origin);
    points
        .iter()
        .fold((first, first), |(lo, hi), p| (lo.inf(p), hi.sup(p)))
}

/// Distinct outward support planes through vertex triples, as (unit normal, offset).
fn facet_planes(points: &[Point3<f64>], tolerance: f64) -> Vec<(Vector3<f64>, f64)> {
    let n = points.len();
    let mut planes: Vec<(Vector3<f64>, f64)> = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                let Some(plane) = support_plane(points, [i, j, k], tolerance) else {
                    continue;
                };
                if !planes
                    .iter()
                    .any(|known| same_plane(known, &plane, tolerance))
                {
                    planes.push(plane);
                }
            }
        }
    }
    planes
}

/// The plane through three vertices, oriented outward, if every vertex lies on or below it.
fn support_plane(
    points: &[Point3<f64>],
    [a, b, c]: [usize; 3],
    tolerance: f64,
) -> Option<(Vector3<f64>, f64)> {
    let normal = (points[b] - points[a]).cross(&(points[c] - points[a]));
    let length = normal.norm();
    let scale = tolerance / RELATIVE_TOLERANCE;
    if length <= tolerance * scale {
        return None;
    }
    let normal = normal / length;
    let offset = normal.dot(&points[a].coords);
    let (mut above, mut below) = (false, false);
    for p in points {
        let height = normal.dot(&p.coords) - offset;
        above |= height > tolerance;
        below |= height < -tolerance;
        if above && below {
            return None;
        }
    }
    match (above, below) {
        (false, true) => Some((normal, offset)),
        (true, false) => Some((-normal, -offset)),
        _ => None,
    }
}

fn same_plane(a: &(Vector3<f64>, f64), b: &(Vector3<f64>, f64), tolerance: f64) -> bool {
    a.0.dot(&b.0) > 1.0 - 1e-9 && (a.1 - b.1).abs() <= tolerance
}

fn face_with_polygon(
    points: &[Point3<f64>],
    normal: Vector3<f64>,
    offset: f64,
    tolerance: f64,
) -> HullFace {
    let on_plane: Vec<Point3<f64>> = points
        .iter()
        .filter(|p| (normal.dot(&p.coords) - offset).abs() <= tolerance)
        .copied()
        .collect();
    let u = any_perpendicular(&normal);
    let v = normal.cross(&u);
    let planar: Vec<Point2<f64>> = on_plane
        .iter()
        .map(|p| Point2::new(u.dot(&p.coords), v.dot(&p.coords)))
        .collect();
    let polygon = convex_hull_2d(&planar)
        .into_iter()
        .map(|i| on_plane[i])
        .collect();
    HullFace {
        normal,
        offset,
        polygon,
    }
}

fn any_perpendicular(normal: &Vector3<f64>) -> Vector3<f64> {
    let axis = if normal.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    normal.cross(&axis).normalize()
}

/// Indices of the 2-D convex hull, counter-clockwise (Andrew's monotone chain, O(n log n)).
fn convex_hull_2d(points: &[Point2<f64>]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.sort_by(|&a, &b| {
        points[a]
            .x
            .total_cmp(&points[b].x)
            .then(points[a].y.total_cmp(&points[b].y))
    });
    let turn = |o: usize, a: usize, b: usize| {
        let (o, a, b) = (points[o], points[a], points[b]);
        (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x)
    };
    let mut hull: Vec<usize> = Vec::with_capacity(2 * order.len());
    for pass in [order.clone(), order.into_iter().rev().collect()] {
        let start = hull.len();
        for i in pass {
            while hull.len() >= start + 2
                && turn(hull[hull.len() - 2], hull[hull.len() - 1], i) <= 0.0
            {
                hull.pop();
            }
            hull.push(i);
        }
        hull.pop();
    }
    hull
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
        let mut corners = Vec::new();
        for x in [-0.5, 0.5] {
            for y in [-0.5, 0.5] {
                for z in [-0.5, 0.5] {
                    corners.push(Point3::new(x, y, z));
                }
            }
        }
        corners.push(Point3::new(0.0, 0.0, 0.5)); // coplanar with the top facet
        corners.push(Point3::origin()); // interior
        corners
    }

    #[test]
    fn cube_has_six_facets() {
        assert_eq!(
            ConvexHull::from_points(&unit_cube()).unwrap().face_count(),
            6
        );
    }

    #[test]
    fn inside_distance_is_to_nearest_facet() {
        let hull = ConvexHull::from_points(&unit_cube()).unwrap();
        let p = Point3::new(0.1, 0.2, 0.4);
        assert!((hull.surface_distance(&p) - 0.1).abs() < 1e-12);
        assert!((hull.signed_distance(&p) + 0.1).abs() < 1e-12);
    }

    #[test]
    fn outside_distance_to_a_corner_is_euclidean() {
        let hull = ConvexHull::from_points(&unit_cube()).unwrap();
        let p = Point3::new(1.5, 1.5, 1.5);
        assert!((hull.surface_distance(&p) - 3.0_f64.sqrt()).abs() < 1e-12);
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
        assert_eq!(hull.face_count(), 4);
        let p = Point3::new(0.5, -1.0, -1.0);
        assert!((hull.surface_distance(&p) - 2.0_f64.sqrt()).abs() < 1e-12);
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
    fn non_finite_vertex_is_named() {
        let mut points = unit_cube();
        points[3].y = f64::NAN;
        assert_eq!(
            ConvexHull::from_points(&points).unwrap_err().field(),
            "vertices[3].y"
        );
    }
}
