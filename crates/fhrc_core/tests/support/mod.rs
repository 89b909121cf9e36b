//! Shared helpers of the integration tests.

pub mod stability_cases;
