//! The (1+1)-CMA-ES of Igel, Suttorp and Hansen (2006, "A computational efficient covariance
//! matrix update and a (1+1)-CMA for evolution strategies", GECCO): the (1+1) evolution strategy
//! whose mutation distribution learns the shape of the landscape from its successful steps, so
//! that it follows narrow ridges that an isotropic mutation keeps stepping off.

use nalgebra::{DMatrix, DVector};
use rand::{Rng, RngExt};
use rand_distr::StandardNormal;

/// Smallest and largest step size.
const SIGMA_RANGE: [f64; 2] = [1e-3, 4.0];

/// The adapted mutation distribution of one climb, in coordinates the caller scales.
#[derive(Debug, Clone)]
pub(crate) struct OnePlusOneCma {
    sigma: f64,
    success_rate: f64,
    path: DVector<f64>,
    covariance: DMatrix<f64>,
    cholesky: DMatrix<f64>,
    damping: f64,
    target_rate: f64,
    rate_learning: f64,
    path_learning: f64,
    covariance_learning: f64,
    rate_threshold: f64,
}

impl OnePlusOneCma {
    /// The distribution `N(0, sigma^2 I)` in `n` dimensions, with the paper's default constants.
    pub(crate) fn new(n: usize, sigma: f64) -> Self {
        let nf = n as f64;
        let target_rate = 2.0 / 11.0;
        Self {
            sigma,
            success_rate: target_rate,
            path: DVector::zeros(n),
            covariance: DMatrix::identity(n, n),
            cholesky: DMatrix::identity(n, n),
            damping: 1.0 + nf / 2.0,
            target_rate,
            rate_learning: 1.0 / 12.0,
            path_learning: 2.0 / (nf + 2.0),
            covariance_learning: 2.0 / (nf * nf + 6.0),
            rate_threshold: 0.44,
        }
    }

    /// A draw `(sigma A z, A z)`: the step, and the unscaled step the update needs.
    pub(crate) fn sample(&self, rng: &mut impl Rng) -> (DVector<f64>, DVector<f64>) {
        let n = self.path.len();
        let z: DVector<f64> = DVector::from_fn(n, |_, _| rng.sample::<f64, _>(StandardNormal));
        let shaped: DVector<f64> = &self.cholesky * z;
        (&shaped * self.sigma, shaped)
    }

    /// Learns from one step: the step size from the smoothed success rate, and on success the
    /// covariance from the evolution path of the successful `shaped` steps.
    pub(crate) fn update(&mut self, success: bool, shaped: &DVector<f64>) {
        let hit = if success { 1.0 } else { 0.0 };
        self.success_rate =
            (1.0 - self.rate_learning) * self.success_rate + self.rate_learning * hit;
        let exponent =
            (self.success_rate - self.target_rate) / (self.damping * (1.0 - self.target_rate));
        self.sigma = (self.sigma * exponent.exp()).clamp(SIGMA_RANGE[0], SIGMA_RANGE[1]);
        if success {
            self.learn_covariance(shaped);
        }
    }

    fn learn_covariance(&mut self, shaped: &DVector<f64>) {
        let (cc, ccov) = (self.path_learning, self.covariance_learning);
        if self.success_rate < self.rate_threshold {
            self.path = &self.path * (1.0 - cc) + shaped * (cc * (2.0 - cc)).sqrt();
            self.covariance =
                &self.covariance * (1.0 - ccov) + (&self.path * self.path.transpose()) * ccov;
        } else {
            self.path *= 1.0 - cc;
            let keep = &self.covariance * (cc * (2.0 - cc));
            self.covariance = &self.covariance * (1.0 - ccov)
                + (&self.path * self.path.transpose() + keep) * ccov;
        }
        if let Some(factor) = self.covariance.clone().cholesky() {
            self.cholesky = factor.l();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    /// A narrow valley: an ellipsoid of condition 10^4 whose axes are turned away from the
    /// coordinate axes (a ridge of the maximised comfort looks like this).
    fn valley(x: &DVector<f64>) -> f64 {
        let n = x.len();
        (0..n)
            .map(|i| {
                let along = if i + 1 < n {
                    x[i] + x[i + 1]
                } else {
                    x[i] - x[0]
                };
                1e4f64.powf(i as f64 / (n - 1) as f64) * along * along
            })
            .sum()
    }

    fn minimise(mut cma: OnePlusOneCma, steps: usize) -> f64 {
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let mut x = DVector::from_element(cma.path.len(), 1.0);
        let mut best = valley(&x);
        for _ in 0..steps {
            let (step, shaped) = cma.sample(&mut rng);
            let y = &x + step;
            let value = valley(&y);
            let success = value < best;
            if success {
                x = y;
                best = value;
            }
            cma.update(success, &shaped);
        }
        best
    }

    #[test]
    fn learning_the_covariance_follows_a_narrow_valley() {
        let n = 8;
        let learned = minimise(OnePlusOneCma::new(n, 0.5), 3000);
        let isotropic = minimise(
            OnePlusOneCma {
                covariance_learning: 0.0,
                ..OnePlusOneCma::new(n, 0.5)
            },
            3000,
        );
        assert!(learned < 1e-4, "learned {learned}");
        assert!(
            learned * 1e4 < isotropic,
            "learned {learned}, isotropic {isotropic}"
        );
    }

    #[test]
    fn the_step_size_shrinks_when_nothing_succeeds_and_grows_when_everything_does() {
        let shaped = DVector::from_element(3, 0.1);
        let mut failing = OnePlusOneCma::new(3, 1.0);
        let mut succeeding = OnePlusOneCma::new(3, 1.0);
        for _ in 0..50 {
            failing.update(false, &shaped);
            succeeding.update(true, &shaped);
        }
        assert!(failing.sigma < 0.5, "{}", failing.sigma);
        assert!(succeeding.sigma > 2.0, "{}", succeeding.sigma);
        assert!(failing.sigma >= SIGMA_RANGE[0] && succeeding.sigma <= SIGMA_RANGE[1]);
    }
}
