//! Every (seed, track) has a stream of its own: no generated track is another seed's, and the
//! tracks of neighbouring seeds, and the two of one seed, are uncorrelated (issue 45: the right
//! track of seed k was the left track of seed k + 1, exactly).
#![allow(clippy::float_cmp)] // the defect was an exact equality, and is tested as one

use proptest::prelude::*;
use ride_road::profile::{generate, generate_pair, generate_track};
use ride_road::spectrum::{Iso8608, RoadClass};

/// The sample correlation of the slopes (first differences) of two profiles. A class road of
/// waviness 2 has a white slope, so over 2 km at 0.05 m (40 000 slopes) the correlation of
/// independent tracks has a standard deviation of about 1/√40 000 = 0.005; the elevations
/// themselves are dominated by their few longest waves and would need far longer roads.
fn slope_correlation(a: &[f64], b: &[f64]) -> f64 {
    let d = |x: &[f64]| -> Vec<f64> { x.windows(2).map(|w| w[1] - w[0]).collect() };
    let (a, b) = (d(a), d(b));
    let mean = |x: &[f64]| x.iter().sum::<f64>() / x.len() as f64;
    let (ma, mb) = (mean(&a), mean(&b));
    let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
    for (x, y) in a.iter().zip(&b) {
        sab += (x - ma) * (y - mb);
        saa += (x - ma) * (x - ma);
        sbb += (y - mb) * (y - mb);
    }
    sab / (saa * sbb).sqrt()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(6))]

    #[test]
    fn neighbouring_seeds_and_the_two_tracks_of_a_seed_are_independent(k in 0_u64..1_000_000) {
        let road = Iso8608::class(RoadClass::C);
        let (length, dx) = (2000.0, 0.05);
        let left = |s| generate(&road, length, dx, s).unwrap();
        let right = |s| generate_track(&road, length, dx, s, 1).unwrap();
        let (l0, r0, l1, r1) = (left(k), right(k), left(k + 1), right(k + 1));
        // the defect: seed k's second stream was seed k + 1's first, sample for sample
        prop_assert!(r0.iter().zip(&l1).any(|(a, b)| a != b));
        for (what, a, b) in [
            ("left k, left k+1", &l0, &l1),
            ("left k, right k", &l0, &r0),
            ("right k, left k+1", &r0, &l1),
            ("right k, right k+1", &r0, &r1),
        ] {
            let rho = slope_correlation(a, b);
            prop_assert!(rho.abs() < 0.05, "{}: slope correlation {}", what, rho);
        }
        // the coherent pair draws its independent part from the same second stream
        let (pl, pr) = generate_pair(&road, length, dx, k, |_| 0.0).unwrap();
        prop_assert_eq!(&pl, &l0);
        prop_assert_eq!(&pr, &r0);
    }
}
