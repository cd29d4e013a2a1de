//! Option types shared by several commands: closed sets as clap value enums (their errors
//! list the choices), and plot file names that must end in `.svg`. The closed sets of the
//! lower floors (posture, weighting, sex) get their command-line names here, so the physics
//! and the standards carry no clap.

use crate::assessment::iso2631_5::Sex;
use crate::assessment::Weighting;
use crate::models::seated_human::Posture;
use clap::builder::PossibleValue;
use super::CliError;
use std::path::PathBuf;

impl clap::ValueEnum for Posture {
    fn value_variants<'a>() -> &'a [Self] {
        &Posture::ALL
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(match self {
            Posture::Standard => PossibleValue::new("standard").help("Erect torso, arms folded in front of the chest"),
            Posture::BentForward => PossibleValue::new("bent-forward").alias("bent_forward").help("Bent forward, typical for crane operators"),
            Posture::Relaxed => PossibleValue::new("relaxed").help("Relaxed, hands on a steering wheel, typical for truck drivers"),
        })
    }
}

impl clap::ValueEnum for Weighting {
    fn value_variants<'a>() -> &'a [Self] {
        &Weighting::ALL
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        let (name, help) = match self {
            Weighting::Wk => ("Wk", "Vertical (z) seated, health/comfort"),
            Weighting::Wd => ("Wd", "Horizontal (x, y), health/comfort"),
            Weighting::Wf => ("Wf", "Motion sickness (z)"),
            Weighting::Wc => ("Wc", "Seat back, x"),
            Weighting::We => ("We", "Rotational"),
            Weighting::Wj => ("Wj", "Vertical, head of a recumbent person"),
            Weighting::Wb => ("Wb", "Vertical, railway passengers (ISO 2631-4)"),
        };
        Some(PossibleValue::new(name).help(help))
    }
}

impl clap::ValueEnum for Sex {
    fn value_variants<'a>() -> &'a [Self] {
        &[Sex::Male, Sex::Female]
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(PossibleValue::new(match self {
            Sex::Male => "male",
            Sex::Female => "female",
        }))
    }
}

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
pub fn svg_path(name: &str) -> Result<PathBuf, CliError> {
    let path = PathBuf::from(name);
    match path.extension().and_then(|e| e.to_str()) {
        Some(e) if e.eq_ignore_ascii_case("svg") => Ok(path),
        Some(e) => Err(CliError::Usage(format!("plots are written as SVG only, not .{e}: give a file name ending in .svg"))),
        None => Err(CliError::Usage("plots are written as SVG: give a file name ending in .svg".into())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plot_names_must_end_in_svg() {
        assert!(svg_path("a/b.SVG").is_ok());
        assert!(svg_path("x.png").unwrap_err().to_string().contains(".png"));
        assert!(svg_path("plot").is_err());
    }
}
