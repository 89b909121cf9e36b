//! Discretisation of cutting paths and random placement on a board (thesis §3.1: a continuous task
//! "via discretization" into a sequence of operations).

use std::f64::consts::{PI, TAU};

use nalgebra::{Point2, Vector2};
use rand::{Rng, RngExt};

/// A point of a cutting path with its unit cutting direction, on the board's top plane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathSample {
    /// Position on the top plane (x, y), m.
    pub point: Point2<f64>,
    /// Unit cutting direction (x, y).
    pub tangent: Vector2<f64>,
}

/// `count` samples of a circle, counter-clockwise from angle 0, tangent along the motion
/// (thesis Fig. 3.1: cuts "tangential to a desired circle pattern").
pub fn circle_samples(centre: &Point2<f64>, radius: f64, count: usize) -> Vec<PathSample> {
    (0..count)
        .map(|k| {
            let (sin, cos) = (TAU * k as f64 / count as f64).sin_cos();
            PathSample {
                point: centre + radius * Vector2::new(cos, sin),
                tangent: Vector2::new(-sin, cos),
            }
        })
        .collect()
}

/// `count` samples of a closed polyline through `corners`, evenly spaced by arc length at
/// `(k + 1/2) P / count` so no sample falls on a corner where the direction is undefined.
pub fn closed_polyline_samples(corners: &[Point2<f64>], count: usize) -> Vec<PathSample> {
    let segments: Vec<(Point2<f64>, Point2<f64>)> = corners
        .iter()
        .zip(corners.iter().cycle().skip(1))
        .map(|(a, b)| (*a, *b))
        .collect();
    let perimeter: f64 = segments.iter().map(|(a, b)| (b - a).norm()).sum();
    (0..count)
        .map(|k| sample_at_arc_length(&segments, (k as f64 + 0.5) * perimeter / count as f64))
        .collect()
}

/// `count` samples of the open polyline through `points`, evenly spaced by arc length at
/// `(k + 1/2) L / count`, each with the direction of its segment.
pub fn open_polyline_samples(points: &[Point2<f64>], count: usize) -> Vec<PathSample> {
    let segments: Vec<(Point2<f64>, Point2<f64>)> = points
        .windows(2)
        .map(|w| (w[0], w[1]))
        .filter(|(a, b)| (b - a).norm() > 0.0)
        .collect();
    let length: f64 = segments.iter().map(|(a, b)| (b - a).norm()).sum();
    (0..count)
        .map(|k| sample_at_arc_length(&segments, (k as f64 + 0.5) * length / count as f64))
        .collect()
}

fn sample_at_arc_length(segments: &[(Point2<f64>, Point2<f64>)], mut s: f64) -> PathSample {
    let last = segments.len().saturating_sub(1);
    for (i, (a, b)) in segments.iter().enumerate() {
        let length = (b - a).norm();
        if s <= length || i == last {
            let tangent = (b - a) / length;
            return PathSample {
                point: a + tangent * s.min(length),
                tangent,
            };
        }
        s -= length;
    }
    PathSample {
        point: Point2::origin(),
        tangent: Vector2::x(),
    }
}

/// The corners of the axis-aligned rectangle `centre +- half`, counter-clockwise.
pub fn rectangle_corners(centre: &Point2<f64>, half: &Vector2<f64>) -> [Point2<f64>; 4] {
    [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
        .map(|(sx, sy)| centre + Vector2::new(sx * half.x, sy * half.y))
}

/// `count` samples of the straight cut from `a` to `b` at `(k + 1/2) / count` of its length.
pub fn segment_samples(a: &Point2<f64>, b: &Point2<f64>, count: usize) -> Vec<PathSample> {
    let tangent = (b - a).try_normalize(0.0).unwrap_or_else(Vector2::x);
    (0..count)
        .map(|k| PathSample {
            point: a + (b - a) * ((k as f64 + 0.5) / count as f64),
            tangent,
        })
        .collect()
}

/// `count` samples of `y = amplitude sin(2 pi x / wavelength)` for `x` in `[-length/2, length/2]`
/// (offset by `centre`), at `(k + 1/2) / count` of the length, moving towards +x.
pub fn wave_samples(
    centre: &Point2<f64>,
    length: f64,
    amplitude: f64,
    wavelength: f64,
    count: usize,
) -> Vec<PathSample> {
    let wavenumber = TAU / wavelength;
    (0..count)
        .map(|k| {
            let x = -length / 2.0 + length * (k as f64 + 0.5) / count as f64;
            let (sin, cos) = (wavenumber * x).sin_cos();
            let tangent = Vector2::new(1.0, amplitude * wavenumber * cos).normalize();
            PathSample {
                point: centre + Vector2::new(x, amplitude * sin),
                tangent,
            }
        })
        .collect()
}

/// A uniform sample of `[lo, hi)` (`lo` when the interval is empty; never panics).
pub fn uniform(rng: &mut impl Rng, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo).max(0.0) * rng.random::<f64>()
}

/// A uniform point of the rectangle `+- half` about the origin.
pub fn random_point(rng: &mut impl Rng, half: &Vector2<f64>) -> Point2<f64> {
    Point2::new(uniform(rng, -half.x, half.x), uniform(rng, -half.y, half.y))
}

/// A uniform direction angle in `[0, 2 pi)`.
pub fn random_angle(rng: &mut impl Rng) -> f64 {
    uniform(rng, 0.0, TAU)
}

/// The unit vector at `angle`.
pub fn direction(angle: f64) -> Vector2<f64> {
    let (sin, cos) = angle.sin_cos();
    Vector2::new(cos, sin)
}

/// Distance from `p` (inside) along unit `dir` to the boundary of the rectangle `+- half`.
pub fn exit_distance(p: &Point2<f64>, dir: &Vector2<f64>, half: &Vector2<f64>) -> f64 {
    let along = |position: f64, heading: f64, limit: f64| {
        if heading > 0.0 {
            (limit - position) / heading
        } else if heading < 0.0 {
            (-limit - position) / heading
        } else {
            f64::INFINITY
        }
    };
    along(p.x, dir.x, half.x)
        .min(along(p.y, dir.y, half.y))
        .max(0.0)
}

/// The far end of a random-length segment from `start` at `angle`, at least `min_length` long and
/// inside the rectangle `+- half`; `None` if the rectangle leaves no room for it.
pub fn random_segment_end(
    rng: &mut impl Rng,
    start: &Point2<f64>,
    angle: f64,
    min_length: f64,
    half: &Vector2<f64>,
) -> Option<Point2<f64>> {
    let dir = direction(angle);
    let room = exit_distance(start, &dir, half);
    (room >= min_length).then(|| start + dir * uniform(rng, min_length, room))
}

/// Smallest angle between the two arms of a V (and between the V and a straight line), rad.
pub const MIN_V_OPENING: f64 = PI / 6.0;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rectangle_samples_avoid_corners_and_follow_sides() {
        let corners = rectangle_corners(&Point2::origin(), &Vector2::new(0.15, 0.10));
        let samples = closed_polyline_samples(&corners, 20);
        assert_eq!(samples.len(), 20);
        assert!((samples[0].point - Point2::new(-0.125, -0.10)).norm() < 1e-12);
        assert_eq!(
            samples.iter().filter(|s| s.tangent == Vector2::x()).count(),
            6
        );
    }

    #[test]
    fn circle_tangent_is_perpendicular_to_radius() {
        for s in circle_samples(&Point2::new(0.1, 0.0), 0.2, 7) {
            assert!((s.point - Point2::new(0.1, 0.0)).dot(&s.tangent).abs() < 1e-12);
        }
    }

    #[test]
    fn exit_distance_hits_the_nearest_side() {
        let d = exit_distance(
            &Point2::new(0.1, 0.0),
            &Vector2::x(),
            &Vector2::new(0.3, 0.2),
        );
        assert!((d - 0.2).abs() < 1e-12);
    }
}
