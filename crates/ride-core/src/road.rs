//! Road names in the library's vocabulary, shared by the random road and the time domain.

use crate::{Error, Result};
use ride_road::spectrum::RoadClass;

/// The ISO 8608 class named `name` (A–H).
///
/// # Errors
/// [`Error::UnknownName`] (`class`) listing the classes.
pub fn road_class(name: &str) -> Result<RoadClass> {
    RoadClass::parse(name)
        .map_err(|_| Error::unknown("class", name, ["A", "B", "C", "D", "E", "F", "G", "H"]))
}
