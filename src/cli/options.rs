//! Option types shared by several commands: closed sets as clap value enums (their errors
//! list the choices), and plot file names that must end in `.svg`.

use std::path::PathBuf;

/// ISO 8608 road class (the SeatVehicle road profile): by letter or by its number.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum RoadClass {
    /// A perfectly smooth road (no profile; bumps only).
    #[value(name = "smooth", alias = "0")]
    Smooth = 0,
    /// ISO 8608 class A (very good).
    #[value(name = "A", alias = "1", alias = "a")]
    A = 1,
    /// Class B (good).
    #[value(name = "B", alias = "2", alias = "b")]
    B = 2,
    /// Class C (average).
    #[value(name = "C", alias = "3", alias = "c")]
    C = 3,
    /// Class D (poor).
    #[value(name = "D", alias = "4", alias = "d")]
    D = 4,
    /// Class E (very poor).
    #[value(name = "E", alias = "5", alias = "e")]
    E = 5,
}

impl RoadClass {
    /// The class number of the SeatVehicle parameter `road_class` (0 smooth, 1 A … 5 E).
    pub fn number(self) -> i32 {
        self as i32
    }
}

/// A plot file: the plots are SVG, so the name must end in `.svg` (a `.png` name would
/// otherwise get SVG content under the wrong extension).
pub fn svg_path(name: &str) -> Result<PathBuf, String> {
    let path = PathBuf::from(name);
    match path.extension().and_then(|e| e.to_str()) {
        Some(e) if e.eq_ignore_ascii_case("svg") => Ok(path),
        Some(e) => Err(format!("plots are written as SVG only, not .{e}: give a file name ending in .svg")),
        None => Err("plots are written as SVG: give a file name ending in .svg".into()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plot_names_must_end_in_svg() {
        assert!(svg_path("a/b.SVG").is_ok());
        assert!(svg_path("x.png").unwrap_err().contains(".png"));
        assert!(svg_path("plot").is_err());
    }
}
