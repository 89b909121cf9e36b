//! Conversions between `fhrc_msgs` and `fhrc_core` types. Message input is checked on the way in
//! (finite numbers, unit quaternions, known enums) with errors that name the offending field.
pub mod candidate;
pub mod geometry;
pub mod stability;
pub mod task;
pub mod trajectory;

pub use candidate::*;
pub use geometry::*;
pub use stability::*;
pub use task::*;
pub use trajectory::*;
