//! The outputs of SeatedHuman, in ONE table: name (the FMU variable of
//! `modelDescription/SeatedHuman.xml`), SI unit and row of the state-space output vector
//! (the row is the position in the table). `build.rs` includes this file and fails the build
//! when the XML's output variables differ from it in name, unit or order; the linear model
//! addresses its output rows by [`Output`], never by number.
//!
//! Disc forces: compression positive, anterior shear of the upper vertebra positive [N];
//! support forces: force from the support on the body, z up [N]; accelerations of the
//! centres of gravity, absolute [m/s²].

/// One output of the state space.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OutputSpec {
    pub output: Output,
    pub name: &'static str,
    pub unit: &'static str,
}

/// The outputs, by row of the state-space output vector.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Output {
    L3L4Compression,
    L3L4Shear,
    L4L5Compression,
    L4L5Shear,
    L5S1Compression,
    L5S1Shear,
    SeatForceX,
    SeatForceZ,
    FeetForceX,
    FeetForceZ,
    HeadAccelerationX,
    HeadAccelerationZ,
    PelvisAccelerationZ,
    TorsoAccelerationZ,
}

/// Number of outputs.
pub const OUTPUT_COUNT: usize = 14;

/// The output table, in row order.
pub const OUTPUT_TABLE: [OutputSpec; OUTPUT_COUNT] = [
    OutputSpec { output: Output::L3L4Compression, name: "L3L4_Fc", unit: "N" },
    OutputSpec { output: Output::L3L4Shear, name: "L3L4_Fs", unit: "N" },
    OutputSpec { output: Output::L4L5Compression, name: "L4L5_Fc", unit: "N" },
    OutputSpec { output: Output::L4L5Shear, name: "L4L5_Fs", unit: "N" },
    OutputSpec { output: Output::L5S1Compression, name: "L5S1_Fc", unit: "N" },
    OutputSpec { output: Output::L5S1Shear, name: "L5S1_Fs", unit: "N" },
    OutputSpec { output: Output::SeatForceX, name: "seat_Fx", unit: "N" },
    OutputSpec { output: Output::SeatForceZ, name: "seat_Fz", unit: "N" },
    OutputSpec { output: Output::FeetForceX, name: "feet_Fx", unit: "N" },
    OutputSpec { output: Output::FeetForceZ, name: "feet_Fz", unit: "N" },
    OutputSpec { output: Output::HeadAccelerationX, name: "head_ax", unit: "m/s2" },
    OutputSpec { output: Output::HeadAccelerationZ, name: "head_az", unit: "m/s2" },
    OutputSpec { output: Output::PelvisAccelerationZ, name: "pelvis_az", unit: "m/s2" },
    OutputSpec { output: Output::TorsoAccelerationZ, name: "torso_az", unit: "m/s2" },
];

/// (compression, shear) outputs of the discs L3/L4, L4/L5, L5/S1, in the order of the
/// assembly's disc springs.
pub const DISC_OUTPUTS: [(Output, Output); 3] = [
    (Output::L3L4Compression, Output::L3L4Shear),
    (Output::L4L5Compression, Output::L4L5Shear),
    (Output::L5S1Compression, Output::L5S1Shear),
];

impl Output {
    /// Row of this output in the state-space output vector.
    pub const fn row(self) -> usize {
        self as usize
    }

    /// Name and unit of this output.
    pub const fn spec(self) -> &'static OutputSpec {
        &OUTPUT_TABLE[self.row()]
    }
}

/// Names of the outputs in row order.
pub const OUTPUT_NAMES: [&str; OUTPUT_COUNT] = {
    let mut names = [""; OUTPUT_COUNT];
    let mut row = 0;
    while row < OUTPUT_COUNT {
        names[row] = OUTPUT_TABLE[row].name;
        row += 1;
    }
    names
};

/// Every entry of [`OUTPUT_TABLE`] sits at the row of its [`Output`] (checked at compile time).
const _: () = {
    let mut row = 0;
    while row < OUTPUT_COUNT {
        assert!(OUTPUT_TABLE[row].output as usize == row, "OUTPUT_TABLE: an entry is not at the row of its Output");
        row += 1;
    }
};
