//! The four corners of the full vehicle in eq. (10)'s order, and where the geometry puts them:
//! the one place this crate writes the wheel order.

/// The four corners in eq. (10)'s order FL, RL, RR, FR, the order of every four-wheel array
/// (`ride_road::Wheel::ALL`, which a test holds equal): name, whether front, whether left.
/// The one place this crate writes the order.
pub(crate) const CORNERS: [(&str, bool, bool); 4] =
    [("fl", true, true), ("rl", false, true), ("rr", false, false), ("fr", true, false)];

/// The corners in input order: name, longitudinal and lateral position (m, ISO 8855) and
/// axle (0 front, 1 rear), of a car whose axles are `front` ahead of and `rear` behind the
/// centre of gravity and whose wheels are `left` and `right` of it (m, each > 0).
pub(crate) fn positions(
    front: f64,
    rear: f64,
    left: f64,
    right: f64,
) -> [(&'static str, f64, f64, usize); 4] {
    CORNERS.map(|(name, is_front, is_left)| {
        let x = if is_front { front } else { -rear };
        let y = if is_left { left } else { -right };
        (name, x, y, usize::from(!is_front))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_corner_order_is_the_roads_wheel_order() {
        // ride_road::Wheel owns the order of every four-wheel array (eq. 10: FL, RL, RR, FR)
        let wheels = ride_road::Wheel::ALL;
        assert_eq!(CORNERS.map(|c| c.0), wheels.map(|w| w.name()));
        assert_eq!(CORNERS.map(|c| !c.1), wheels.map(|w| w.is_rear()));
        let left = wheels.map(|w| w.side() == ride_road::pattern::Side::Left);
        assert_eq!(CORNERS.map(|c| c.2), left);
    }

    #[test]
    fn the_corners_sit_where_the_geometry_puts_them() {
        // Table 4: a = 0.89 m, b = 1.57 m, half tracks 1.1 m (ISO 8855: x forward, y left)
        let c = positions(0.89, 1.57, 1.1, 1.1);
        assert_eq!(c.map(|c| c.0), ["fl", "rl", "rr", "fr"]);
        assert_eq!(
            c.map(|c| (c.1, c.2, c.3)),
            [(0.89, 1.1, 0), (-1.57, 1.1, 1), (-1.57, -1.1, 1), (0.89, -1.1, 0)]
        );
    }
}
