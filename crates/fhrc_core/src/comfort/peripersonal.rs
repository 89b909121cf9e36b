//! Peripersonal-space comfort (thesis §7.3, Eq. 7.13-7.14): a weighted mean distance from points on
//! the person to the nearest point on the robot, the nearer points weighing more.

use nalgebra::Point3;

/// Distance from `p` to the nearest of `robot` (`INFINITY` for an empty set).
pub fn nearest_distance(p: &Point3<f64>, robot: &[Point3<f64>]) -> f64 {
    robot
        .iter()
        .map(|r| (p - r).norm_squared())
        .fold(f64::INFINITY, f64::min)
        .sqrt()
}

/// Thesis Eq. 7.13 with the weights of Eq. 7.14:
/// `P = 1/|Ph| sum_h w(h) d(h)`, `d(h) = min_r ||h - r||`, `w(h) = 1 - d(h) / sum_h d(h)`.
/// In metres; 0 for an empty set of person points, or when every distance is zero.
///
/// # Complexity
/// O(|Ph| |Pr|).
pub fn peripersonal_comfort(person: &[Point3<f64>], robot: &[Point3<f64>]) -> f64 {
    if robot.is_empty() {
        return 0.0;
    }
    let distances: Vec<f64> = person.iter().map(|p| nearest_distance(p, robot)).collect();
    weighted_mean_distance(&distances)
}

/// Eq. 7.13-7.14 from each person point's distance to the nearest robot point (0 for none, or
/// when every distance is zero).
pub fn weighted_mean_distance(distances: &[f64]) -> f64 {
    let total: f64 = distances.iter().sum();
    if distances.is_empty() || total <= 0.0 {
        return 0.0;
    }
    let weighted: f64 = distances.iter().map(|d| (1.0 - d / total) * d).sum();
    weighted / distances.len() as f64
}

/// The smallest distance between the two sets (Eq. 7.11), `INFINITY` if either is empty.
pub fn minimum_distance(person: &[Point3<f64>], robot: &[Point3<f64>]) -> f64 {
    person
        .iter()
        .map(|p| nearest_distance(p, robot))
        .fold(f64::INFINITY, f64::min)
}

/// `count` points spread evenly by length along the polyline `vertices`, each in the middle of
/// its share (so runs sharing an end never repeat a point). A single vertex repeats itself.
pub fn spread_along(vertices: &[Point3<f64>], count: usize) -> Vec<Point3<f64>> {
    let lengths: Vec<f64> = vertices.windows(2).map(|w| (w[1] - w[0]).norm()).collect();
    let total: f64 = lengths.iter().sum();
    (0..count)
        .filter_map(|k| {
            let at = total * (k as f64 + 0.5) / count as f64;
            point_at(vertices, &lengths, at)
        })
        .collect()
}

fn point_at(vertices: &[Point3<f64>], lengths: &[f64], mut at: f64) -> Option<Point3<f64>> {
    for (i, &length) in lengths.iter().enumerate() {
        if at <= length || i + 1 == lengths.len() {
            let t = if length > 0.0 {
                (at / length).min(1.0)
            } else {
                0.0
            };
            return Some(vertices[i] + (vertices[i + 1] - vertices[i]) * t);
        }
        at -= length;
    }
    vertices.first().copied()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64, z: f64) -> Point3<f64> {
        Point3::new(x, y, z)
    }

    #[test]
    fn two_points_by_hand() {
        // Person points at distances 1 and 3 from the single robot point.
        let person = [p(1.0, 0.0, 0.0), p(0.0, 3.0, 0.0)];
        let robot = [p(0.0, 0.0, 0.0)];
        // w = 1 - 1/4 = 0.75 and 1 - 3/4 = 0.25: (0.75 * 1 + 0.25 * 3) / 2 = 0.75.
        assert!((peripersonal_comfort(&person, &robot) - 0.75).abs() < 1e-12);
        assert!((minimum_distance(&person, &robot) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn three_points_two_robot_points_by_hand() {
        let person = [p(0.0, 0.0, 0.0), p(2.0, 0.0, 0.0), p(5.0, 0.0, 0.0)];
        let robot = [p(1.0, 0.0, 0.0), p(6.0, 0.0, 0.0)];
        // Distances 1, 1, 1: sum 3, weights 2/3 each: (3 * 2/3) / 3 = 2/3.
        assert!((peripersonal_comfort(&person, &robot) - 2.0 / 3.0).abs() < 1e-12);
        let far = [p(0.0, 0.0, 0.0), p(0.0, 2.0, 0.0)];
        let one = [p(0.0, 1.0, 0.0)];
        // Distances 1 and 1, weights 1/2: (0.5 + 0.5) / 2 = 0.5.
        assert!((peripersonal_comfort(&far, &one) - 0.5).abs() < 1e-12);
    }

    #[test]
    fn near_points_weigh_more_than_in_the_plain_mean() {
        let person = [p(0.1, 0.0, 0.0), p(2.0, 0.0, 0.0), p(4.0, 0.0, 0.0)];
        let robot = [p(0.0, 0.0, 0.0)];
        let mean = (0.1 + 2.0 + 4.0) / 3.0;
        assert!(peripersonal_comfort(&person, &robot) < mean);
        assert_eq!(peripersonal_comfort(&[], &robot), 0.0);
        assert_eq!(peripersonal_comfort(&person, &[]), 0.0);
    }

    #[test]
    fn spread_points_lie_on_the_polyline_evenly() {
        let line = [p(0.0, 0.0, 0.0), p(1.0, 0.0, 0.0), p(1.0, 1.0, 0.0)];
        let points = spread_along(&line, 4);
        assert_eq!(points.len(), 4);
        assert!((points[0] - p(0.25, 0.0, 0.0)).norm() < 1e-12);
        assert!((points[3] - p(1.0, 0.75, 0.0)).norm() < 1e-12);
        assert_eq!(spread_along(&line, 0).len(), 0);
    }
}
