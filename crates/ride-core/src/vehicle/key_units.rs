//! The SI unit of each numeric key of a vehicle file, for axis labels, tables and sliders.

/// The SI unit of a numeric key of a vehicle file (`front.damping` → `N·s/m`), from the key's
/// last segment and, where that is ambiguous, its table: the same units as docs/model.md and the
/// fixtures' comments. `None` for a key that is not a physical parameter of a vehicle file.
///
/// A list key (`front.damper.force`) has the unit of each of its points; a `[[point]]` table's
/// `x` and `y` are positions, m.
pub fn key_unit(key: &str) -> Option<&'static str> {
    let mut parts = key.rsplit('.');
    let last = parts.next()?;
    let table = parts.next().unwrap_or("");
    Some(match last {
        "mass" | "hub_mass" => "kg",
        "pitch_inertia" | "roll_inertia" => "kg·m²",
        "pitch_stiffness" | "roll_stiffness" => "N·m/rad",
        "pitch_damping" | "roll_damping" => "N·m·s/rad",
        "stiffness" if table == "roll_bar" => "N·m/rad",
        "stiffness"
        | "tyre_stiffness"
        | "spring_stiffness"
        | "top_mount_stiffness"
        | "mount_stiffness" => "N/m",
        "damping" | "tyre_damping" | "mount_damping" => "N·s/m",
        "force" => "N",
        "velocity" => "m/s",
        "x"
        | "y"
        | "z"
        | "clearance"
        | "deflection"
        | "footprint_length"
        | "mount_half_spacing_x"
        | "mount_half_spacing_y" => "m",
        // the geometry's distances from the centre of gravity to the axles and wheel tracks
        l if table == "geometry" && l.starts_with("cg_to_") => "m",
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::key_unit;
    use crate::vehicle::VehicleDoc;

    #[test]
    fn every_number_of_every_fixture_has_a_unit() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/vehicles");
        let mut seen = 0;
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            let doc = VehicleDoc::read(&path).unwrap();
            for (key, _) in doc.numbers() {
                assert!(key_unit(&key).is_some(), "{}: `{key}` has no unit", path.display());
                seen += 1;
            }
        }
        assert!(seen > 60, "{seen} keys read");
    }

    #[test]
    fn units_follow_the_table_where_the_name_is_shared() {
        // units as the fixtures' comments give them (fixtures/vehicles/full-vehicle.toml)
        assert_eq!(key_unit("roll_bar.stiffness"), Some("N·m/rad"));
        assert_eq!(key_unit("front.spring_stiffness"), Some("N/m"));
        assert_eq!(key_unit("seat.pitch_damping"), Some("N·m·s/rad"));
        assert_eq!(key_unit("suspension.bump_stop.force"), Some("N"));
        assert_eq!(key_unit("suspension.damper.velocity"), Some("m/s"));
        assert_eq!(key_unit("meta.name"), None);
    }
}
